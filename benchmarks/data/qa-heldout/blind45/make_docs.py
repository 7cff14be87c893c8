"""Generate the Excel workbook of the blind45 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/spa7-routing.xlsx (openpyxl, a title row above a step table with op codes 10-80,
times in seconds, preceding ops). The Markdown table (tbu3) and the numbered text (dpv9) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SPA7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load actuator body", "Place the actuator body in the fixture nest.", "assembly fixture",
     "1 actuator body p5021 (base)", 20, None),
    (20, "Grease body bore", "Grease the bore of the actuator body.", "grease gun", None, 25, "10"),
    (30, "Insert parking spring", "Compress the parking spring and set it into the body.", "spring compressor",
     "1 parking spring p5022", 70, "20"),
    (40, "Fit spring piston", "Push the spring piston with its O-ring onto the parking spring.", "piston press",
     "1 spring piston p5023; 1 O-ring 40x3 p5007", 45, "30"),
    (50, "Assemble release mechanism", "Screw the release nut and the release bolt into the end cap.",
     "torque wrench", "1 end cap p5024; 1 release nut p5025; 1 release bolt p5026", 60, "10"),
    (60, "Close end cap", "Bolt the end cap onto the body with four bolts.", "torque wrench",
     "4 M12 hex bolts p5005", 50, "40; 50"),
    (70, "Fit dust boot", "Pull the dust boot over the push rod end.", "boot pliers", "1 dust boot p5027", 30, "60"),
    (80, "Leak test", "Pressurise the spring chamber and check the pressure drop.", "leak test rig", None, 90, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "SPA7"
    ws.append(["Spring brake actuator SPA7 — routing sheet"])
    ws.append([])
    for row in SPA7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "spa7-routing.xlsx")
