"""Generate the Excel workbook of the blind216 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ccb8-routing.xlsx (openpyxl: a title line above a routing table with op codes 10-80,
times in seconds, a Preceding ops column). The Markdown table (cpl3) and the prose text (sfh4)
in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CCB8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Seat boot shell", "Place the boot shell in the boot fixture, cable entry down.", "boot fixture",
     "1 boot shell p7878 (base)", 15, ""),
    (20, "Insert clamp halves", "Lay both clamp halves into the ribs of the shell.", "assembly tweezers",
     "2 clamp halves p7879", 30, "10"),
    (30, "Thread charging cable", "Feed the charging cable through the shell and between the clamp seats.",
     "cable guide", "1 charging cable p7880", 45, "10"),
    (40, "Tighten clamp screws", "Close the clamp halves on the cable jacket and drive in the two screws.",
     "torque driver", "2 M2.5 thread-forming screws p7877", 40, "20; 30"),
    (50, "Press grommet", "Press the rubber grommet into the mouth of the shell.", "grommet press",
     "1 rubber grommet p7881", 25, "40"),
    (60, "Dispense sealant", "Run a bead of sealant around the grommet rim.", "dispensing gun",
     "1 silicone sealant p7882", 55, "50"),
    (70, "Snap end cap", "Slide the cable label onto the cable, then snap the end cap over the grommet until both hooks engage.", "snap fixture",
     "1 end cap p7883; 1 cable label p7884", 20, "60"),
    (80, "Pull test", "Pull the cable against the boot with 200 N on the force tester and check for slip.",
     "force tester", "", 60, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: charging cable boot CCB8"])
    ws.append([])
    for row in CCB8_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 70, 18, 36, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ccb8-routing.xlsx")
