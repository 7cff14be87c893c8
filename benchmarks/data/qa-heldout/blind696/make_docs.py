"""Generate the Excel document of the blind696 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pcl4-routing.xlsx (openpyxl: a title row, a note row, one step table with op codes 10-80,
times in seconds, a Preceding ops column). The Markdown table (ssw6) and the numbered plain-text
instruction (swk9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PCL4_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
PCL4_ROWS = [
    (10, "Load clip blank", "Place the stamped steel clip blank in the forming die.", "forming die",
     "1 steel clip blank p16946 (base)", 12, None),
    (20, "Form spring tabs", "Bend the two spring tabs of the clip up to the stop.", "bending press",
     None, 18, 10),
    (30, "Deburr edges", "Deburr the cut edges of the clip so it cannot scratch the plate.", "deburring tool",
     None, 25, 10),
    (40, "Apply damping pad", "Stick the foam damping pad on the underside of the clip.", "pad applicator",
     "1 foam damping pad p16947", 20, 30),
    (50, "Press locating pin", "Press the locating pin into the hole between the tabs.", "arbor press",
     "1 locating pin p16948", 15, "20; 40"),
    (60, "Fit clamp screw", "Thread the M2 screw into the clip and set it finger tight.", "torque driver",
     "1 M2 screw p16945", 22, 50),
    (70, "Gauge tab height", "Check the spring tab height with the go/no-go gauge.", "go/no-go gauge",
     None, 30, 60),
    (80, "Bag and label", "Put the clip in an ESD bag and stick the lot label on it.", "label printer",
     "1 ESD bag p16949; 1 lot label p16950", 10, 70),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "PCL4 routing"
    ws.append(["Routing sheet: switch plate clip PCL4"])
    ws.append(["Cell 2, clip line. Gloves on for the deburring step."])
    ws.append([])
    ws.append(list(PCL4_HEADER))
    for row in PCL4_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 64, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "pcl4-routing.xlsx")
