"""Generate the PDF and Excel documents of the blind547 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fsb4-work-instruction.pdf (fpdf2: heading, a Note line, a ruled step table, times in seconds)
and docs/tfb3_routing.xlsx (openpyxl: sheet TFB3, title row, blank row, op-code table, times in minutes).
The Markdown table (sap9) and the numbered plain-text document (rsb5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FSB4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    ("1", "Place box shell", "Set the skeg box shell in the hull jig", "hull jig",
     "1 skeg box shell p14470 (base)", "25", ""),
    ("2", "Sand bond flange", "Scuff the bond flange all round with 120 grit", "orbital sander", "", "60", "1"),
    ("3", "Press pivot pin", "Press the skeg pivot pin through the shell walls", "arbor press",
     "1 skeg pivot pin p14471", "35", "1"),
    ("4", "Hang skeg blade", "Hang the skeg blade on the pivot pin", "soft mallet", "1 skeg blade p14472", "40", "3"),
    ("5", "Fit cable gland", "Screw the cable gland into the shell head", "gland spanner",
     "1 cable gland p14473", "50", "4"),
    ("6", "Bond box to hull", "Bed the shell in epoxy on the hull cut-out and clamp it", "epoxy dispenser",
     "1 epoxy cartridge p14474", "90", "2; 5"),
    ("7", "Fit cover plate", "Put the cover plate on and drive in the four screws", "hex key",
     "1 cover plate p14475; 4 M5 screws p14465", "45", "6"),
    ("8", "Blade drop test", "Pull the control cable and check that the blade drops and retracts", "spring scale",
     "", "30", "7"),
]

TFB3_ROWS = [
    ("Op.", "Operation", "Description", "Tools", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Cut slide tube", "Cut the aluminium slide tube to length and deburr it", "tube cutter",
     "1 slide tube p14476 (base)", 0.5, None),
    (20, "Insert glide liner", "Push the glide liner into the slide tube", "soft mallet",
     "1 glide liner p14477", 1, "10"),
    (30, "Rivet foot plate", "Rivet the foot plate onto the tube end", "rivet gun",
     "1 foot plate p14464; 2 pop rivets p14466", 1.5, "20"),
    (40, "Set lock button", "Set the spring lock button into the tube hole", "spring hook",
     "1 lock button p14478", 0.5, "20"),
    (50, "Attach cable clevis", "Fix the cable clevis to the tube end with the screw", "hex key",
     "1 cable clevis p14467; 1 M5 screw p14465", 1, "30, 40"),
    (60, "Slide test", "Slide the pedal along the track and check every lock position", "track gauge", None, 2, "50"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: recessed skeg box FSB4", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 10)
    pdf.cell(0, 8, "Note: mix the epoxy only after step 5 is signed off.", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 38, 82, 32, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in FSB4_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "TFB3"
    ws.append(["Routing sheet — telescoping rudder pedal TFB3"])
    ws.append([])
    for row in TFB3_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind547"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "fsb4-work-instruction.pdf")
    make_xlsx(DOCS / "tfb3_routing.xlsx")
