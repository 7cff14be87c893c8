"""Generate the Excel workbook of the blind400 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hbl3-routing.xlsx (openpyxl, one sheet, a title row and a step table, times in seconds,
no predecessor column: the steps run in document order).
The Markdown table (tpc5) and the numbered plain-text instruction (fpc9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HBL3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)"),
    (1, "Mount lever body", "Clamp the lever body in the lever fixture, bore facing the operator.", "lever fixture",
     "1 lever body p12030 (base)", 15),
    (2, "Fit primary cup", "Roll the primary cup onto the master piston.", "seal pick",
     "1 master piston p12031; 1 primary cup p12032", 35),
    (3, "Insert master piston", "Press the master piston and its return spring into the bore.", "piston press",
     "1 return spring p12033", 20),
    (4, "Install reservoir cap", "Lay the diaphragm in the reservoir and fit the cap with its two screws.",
     "torque driver", "1 reservoir diaphragm p12034; 1 reservoir cap p12035; 2 M3 cap screws p12036", 40),
    (5, "Mount lever blade", "Set the lever blade in the body and drive the pivot pin through.", "pin punch",
     "1 lever blade p12037; 1 pivot pin p12038", 30),
    (6, "Connect hose", "Fit the banjo bolt with a crush washer on each side of the hose eye.", "torque wrench",
     "1 banjo bolt p12024; 2 crush washers p12025", 45),
    (7, "Fill and bleed", "Fill the system with mineral oil and bleed it until no bubbles come out.", "bleed kit",
     "", 90),
    (8, "Function test", "Pull the lever on the tester and check the bite point and the free stroke.", "lever tester",
     "", 60),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "HBL3"
    ws.append(["Routing: hydraulic lever assembly HBL3"])
    ws.append([])
    for row in HBL3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hbl3-routing.xlsx")
