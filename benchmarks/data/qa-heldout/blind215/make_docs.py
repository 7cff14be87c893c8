"""Generate the Excel workbook of the blind215 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tbq3-routing.xlsx (openpyxl: a title row, then a step table with op codes,
times in minutes and a Preceding ops column). The Markdown table (dab4) and the numbered
plain-text instruction (fcd2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TBQ3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Load base plate", "Put the moulded base plate in the nest fixture, terminals up.", "nest fixture",
     "1 base plate p7786 (base)", 0.5, None),
    (20, "Press terminal block", "Press the terminal block onto its pegs until it clicks.", "arbor press",
     "1 terminal block p7787", 1, "10"),
    (30, "Set mounting inserts", "Heat-set the two brass inserts into the wall-mount bosses.", "insert tool",
     "2 brass inserts p7788", 0.75, "10"),
    (40, "Route wiring harness", "Lay the wiring harness through the comb and plug it into the terminal block.",
     "harness comb", "1 wiring harness p7789", 2, "20"),
    (50, "Fit foam gasket", "Stick the foam gasket around the rim of the base plate.", "gasket roller",
     "1 foam gasket p7792", 0.5, "30"),
    (60, "Screw PCB carrier", "Place the PCB carrier over the harness and drive in the three screws.",
     "torque driver", "1 PCB carrier p7793; 3 M3 screws p7794", 1.5, "40, 50"),
    (70, "Apply ID label", "Print the ID label and stick it on the back of the plate.", "label printer",
     "1 ID label p7791", 0.25, "60"),
    (80, "Continuity test", "Check every terminal against the harness plug with the continuity tester.",
     "continuity tester", None, 1, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Work instruction: thermostat base plate TBQ3"])
    ws.append([])
    for row in TBQ3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 70, 18, 40, 16, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tbq3-routing.xlsx")
