"""Generate the Excel document of the blind203 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sgb7-work-instruction.xlsx (openpyxl, a title line and a step table, times in minutes,
numbers kept as numbers). The Markdown table (gvs6), the CSV routing sheet (cgs3) and the numbered
plain-text instruction (drh8, no times, no After: document order) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SGB7_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Clamp gear body", "Clamp the safety gear body in the vice fixture", "vice fixture",
     "1 safety gear body p9370 (base)", 0.5, None),
    (2, "Insert clamping wedge", "Slide the clamping wedge into the body guide", "wedge jig",
     "1 clamping wedge p9371", 1, "1"),
    (3, "Stack disc springs", "Stack the six disc springs on the spring bolt and set it in the body", "spring compressor",
     "6 disc springs p9372; 1 spring bolt p9373", 1.5, "1"),
    (4, "Hook return spring", "Hook the wedge return spring between wedge and body", "spring hook",
     "1 return spring p9374", 0.5, "2"),
    (5, "Bolt cover plate", "Fit the cover plate and tighten the four M8 bolts", "torque wrench",
     "1 cover plate p9375; 4 M8 hex bolts p9345", 2, "3; 4"),
    (6, "Set release gap", "Adjust the gap between wedge and rail to 3 mm", "feeler gauge", None, 1.5, "5"),
    (7, "Mount safety switch", "Mount the safety switch on the body bracket and drive in both screws", "torque driver",
     "1 safety switch p9376; 2 M4 screws p9377", 1, "6"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Work instruction: safety gear block SGB7"
    ws.append([])
    for row in SGB7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "sgb7-work-instruction.xlsx")
