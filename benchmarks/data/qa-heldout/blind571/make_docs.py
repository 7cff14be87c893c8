"""Generate the Excel and PDF documents of the blind571 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rb22-routing.xlsx (openpyxl: a title row, a note row, then a routing table with
operation codes 10-90, times in seconds as numbers and a Preceding ops column) and
docs/sbd3-work-instruction.pdf (fpdf2: a title line and a ruled step table with an After
column, no times). The Markdown table (mb40) and the numbered text (hbd7) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RB22_HEADER = ("Op", "Operation", "Description", "Tools", "Parts", "Time (s)", "Preceding ops")
RB22_ROWS = [
    (10, "Clamp base housing", "Clamp the base housing in the relay base nest.", "relay base nest",
     "1 base housing p14867 (base)", 25, None),
    (20, "Press terminal block", "Press the terminal block into the housing pocket.", "arbor press",
     "1 terminal block p14861", 50, "10"),
    (30, "Insert relay module", "Insert the relay module into the housing guides.", "ESD tweezers",
     "1 relay module p14868", 40, "10"),
    (40, "Solder relay pins", "Solder the relay pins to the terminal block tabs.", "soldering station",
     None, 75, "20, 30"),
    (50, "Drive terminal screws", "Drive the six terminal screws into the terminal block.", "torque screwdriver",
     "6 terminal screws p14862", 80, "40"),
    (60, "Fit light guide", "Push the LED light guide into the housing window above the relay.", "ESD tweezers",
     "1 LED light guide p14869", 20, "30"),
    (70, "Snap relay cover", "Snap the relay cover over the relay and the terminal block.", "snap fixture",
     "1 relay cover p14870", 30, "50, 60"),
    (80, "Apply rating label", "Stick the rating label on the relay cover.", "label applicator",
     "1 rating label p14866", 15, "70"),
    (90, "Relay function test", "Switch the relay through the test adapter and check both contacts.", "relay tester",
     None, 150, "80"),
]

SBD3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "After"),
    ("1", "Load door slide", "Place the door slide in the slide fixture, rail side up", "slide fixture",
     "1 door slide p14876 (base)", ""),
    ("2", "Insert detent ball", "Drop the detent ball into the pocket at the rail end", "pick tool",
     "1 detent ball p14877", "1"),
    ("3", "Fit latch spring", "Set the latch spring on top of the detent ball", "spring hook",
     "1 latch spring p14874", "2"),
    ("4", "Crimp battery contacts", "Crimp the two battery contacts onto the inside of the slide", "crimping pliers",
     "2 battery contacts p14878", "1"),
    ("5", "Attach pull tab", "Hot-stake the pull tab onto the slide grip", "heat staking tool",
     "1 pull tab p14879", "3; 4"),
    ("6", "Slide check", "Run the door along the test frame rail and check that the detent clicks in", "test frame",
     "", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "RB22"
    ws.append(["Routing sheet - relay detector base RB22"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append(["Note: handle the relay module at the ESD-protected bench only."])
    ws.append([])
    ws.append(list(RB22_HEADER))
    for c in ws[4]:
        c.font = Font(bold=True)
    for row in RB22_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 62, 22, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind571"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: sliding battery door SBD3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 96, 34, 60, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SBD3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "rb22-routing.xlsx")
    make_pdf(DOCS / "sbd3-work-instruction.pdf")
