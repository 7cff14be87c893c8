"""Generate the Excel workbook of the blind401 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/qcf8-routing.xlsx (openpyxl, a title line above a routing table, op codes 10-80, times in seconds).
The Markdown table (hrw2) and the numbered plain-text instruction (htr4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

QCF8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load coupling body", "Place the brass coupling body in the coupling fixture", "coupling fixture",
     "1 coupling body p12050 (base)", 12, ""),
    (20, "Press valve seal", "Press the valve seal into the seat of the body", "seal press",
     "1 valve seal p12051", 18, "10"),
    (30, "Fit valve stem", "Put the valve stem and its return spring into the body", "assembly tweezers",
     "1 valve stem p12052; 1 return spring p12053", 25, "20"),
    (40, "Insert locking balls", "Drop one locking ball into each of the six body holes", "ball feeder",
     "6 locking balls p12054", 30, "10"),
    (50, "Slide locking sleeve", "Slide the sleeve spring and the locking sleeve over the body", "coupling fixture",
     "1 locking sleeve p12055; 1 sleeve spring p12056", 20, "30; 40"),
    (60, "Snap retaining ring", "Snap the retaining ring into the body groove behind the sleeve", "circlip pliers",
     "1 retaining ring p12057", 15, "50"),
    (70, "Fit O-ring", "Roll the O-ring onto the hose tail", "O-ring cone", "1 O-ring p12047", 10, "60"),
    (80, "Pressure test", "Connect to the rig and hold 8 bar for the test cycle", "pressure test rig", "", 40, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Push-fit hose coupling QCF8 — routing sheet"])
    ws.append([])
    for row in QCF8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "qcf8-routing.xlsx")
