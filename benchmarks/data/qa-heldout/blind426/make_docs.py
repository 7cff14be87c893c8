"""Generate the Excel workbook of the blind426 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/nzt6-routing.xlsx (openpyxl): a title row, a header row, nine operations with op codes
10-90, times in seconds as numbers, predecessors by op code, and a Total row under the table.
The Markdown table (ips2) and the numbered plain-text instruction (ash8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

NZT6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load turret base", "Place the turret base in the turret nest, outlet ports up.", "turret nest",
     "1 turret base p12447 (base)", 15, ""),
    (20, "Fit detent spring", "Drop the detent spring into the base bore and set the detent ball on it.",
     "spring hook", "1 detent spring p12448; 1 detent ball p12449", 30, "10"),
    (30, "Insert pattern disc", "Lay the pattern disc on the base so that the detent ball engages a notch.",
     "disc locator", "1 pattern disc p12450", 25, "20"),
    (40, "Fit inlet O-ring", "Roll the O-ring onto the inlet stem groove.", "O-ring cone",
     "1 O-ring p12459", 20, "10"),
    (50, "Press inlet stem", "Press the inlet stem into the base from below until it bottoms.", "arbor press",
     "1 inlet stem p12451", 35, "40"),
    (60, "Snap selector dial", "Snap the selector dial over the pattern disc until it clicks.", "dial fixture",
     "1 selector dial p12452", 20, "30; 50"),
    (70, "Drive retaining screw", "Drive the retaining screw through the dial into the inlet stem.",
     "torque driver", "1 retaining screw p12453", 30, "60"),
    (80, "Blow out ports", "Blow compressed air through every outlet port to clear chips and dust.", "air gun",
     "", 10, "70"),
    (90, "Leak test", "Pressurise the turret at 4 bar and check every spray pattern for leaks.", "leak tester",
     "", 60, "80"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: multi-pattern nozzle turret NZT6"])
    ws["A1"].font = Font(bold=True, size=13)
    for row in NZT6_ROWS:
        ws.append(list(row))
    for cell in ws[2]:
        cell.font = Font(bold=True)
    ws.append(["Total", None, None, None, None, sum(r[5] for r in NZT6_ROWS[1:]), None])
    for col, width in zip("ABCDEFG", (6, 22, 62, 16, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind426"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "nzt6-routing.xlsx")
