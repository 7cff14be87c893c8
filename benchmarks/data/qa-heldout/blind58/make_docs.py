"""Generate the Excel workbook of the blind58 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/agx6-routing.xlsx (openpyxl, title lines, then a step table with op codes 10-70,
times in seconds, a Preceding ops column). The Markdown table (kcd3) and the numbered plain
text (jbk2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

AGX6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Place guard shell", "Place the guard shell in the guard nest, collar up.", "guard nest",
     "1 guard shell p5911 (base)", 15, ""),
    (20, "Rivet clamp band", "Rivet the clamp band to the guard collar.", "rivet press",
     "1 clamp band p5912; 2 rivets p5913", 35, "10"),
    (30, "Fit locking lever", "Insert the locking lever into the eye of the clamp band.", "assembly tweezers",
     "1 locking lever p5914", 25, "20"),
    (40, "Insert coding spring", "Hook the coding spring into the collar groove.", "spring hook",
     "1 coding spring p5915", 20, "10"),
    (50, "Tighten clamp screw", "Put the clamp screw through band and lever and tighten the hex nut.", "torque driver",
     "1 clamp screw p5916; 1 hex nut p5917", 30, "30; 40"),
    (60, "Apply warning label", "Stick the warning label on the outer face of the guard.", "label applicator",
     "1 warning label p5918", 10, "50"),
    (70, "Clamping test", "Mount the guard on a test collar and measure the clamping force.", "force gauge",
     "", 40, "60"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "AGX6"
    ws.append(["Routing sheet: angle grinder guard AGX6"])
    ws.append(["Guard for 125 mm angle grinders, tool-free clamp. Rev. 2."])
    ws.append([])
    for row in AGX6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "agx6-routing.xlsx")
