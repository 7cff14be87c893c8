"""Generate the Excel and PDF documents of the blind463 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/shf6-work-instruction.pdf (fpdf2, heading and a ruled step table, times in seconds,
a Predecessors column) and docs/lab2-routing.xlsx (openpyxl, title row, op codes 10-60, no times).
The Markdown table (ltf3) and the numbered plain-text instruction (wab5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SHF6_ROWS = [
    ("No.", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    ("1", "Clamp shader frame", "Clamp the shader frame casting in the frame fixture", "frame fixture",
     "1 shader frame casting p13069 (base)", "25", ""),
    ("2", "Fit binding post", "Put the binding post through the frame and tighten the post nut", "nut driver",
     "1 binding post p13061; 1 post nut p13070", "35", "1"),
    ("3", "Mount coil pair", "Seat the two shader coils on the yoke and fix them with the coil screws", "hex driver",
     "2 shader coils p13071; 2 coil screws p13064", "110", "1"),
    ("4", "Set contact screw", "Turn the contact screw into the binding post", "thumb wrench",
     "1 contact screw p13065", "30", "2"),
    ("5", "Wire coils", "Solder the coil leads to the post lug and the ground lug", "soldering iron", "", "80", "3; 4"),
    ("6", "Solder capacitor", "Solder the capacitor across the coil terminals", "soldering iron",
     "1 capacitor p13066", "45", "5"),
    ("7", "Hang armature bar", "Screw the armature bar springs to the spring deck", "hex driver",
     "1 armature bar p13067; 2 spring screws p13068", "55", "6"),
    ("8", "Run-in test", "Run the frame on the power supply and listen for an even stroke", "power supply",
     "", "90", "7"),
]

LAB2_ROWS = [
    ("Op", "Operation", "Description", "Tool(s)", "Parts", "Predecessors"),
    (10, "Clamp bar", "Clamp the aluminium bar in the bar vise.", "bar vise", "1 aluminium bar p13077 (base)", ""),
    (20, "Fit front spring", "Screw the front spring to the bar with the two spring screws.", "hex driver",
     "1 front spring p13074; 2 spring screws p13068", "10"),
    (30, "Fit back spring", "Screw the back spring to the bar over the spring washer.", "hex driver",
     "1 back spring p13075; 1 spring washer p13079", "10"),
    (40, "Rivet contact point", "Set the silver contact rivet in the front spring.", "riveting tool",
     "1 silver contact rivet p13076", "20"),
    (50, "Fit O-ring", "Roll the rubber O-ring over the needle nipple.", "O-ring tool", "1 rubber O-ring p13078",
     "30; 40"),
    (60, "Check alignment", "Check both springs for straightness on the alignment gauge.", "alignment gauge", "", "50"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: shader tattoo machine frame SHF6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(10, 36, 88, 28, 68, 16, 22), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SHF6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet — lightweight armature bar LAB2"
    ws.append([])
    for row in LAB2_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEF", (6, 20, 55, 16, 42, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "shf6-work-instruction.pdf")
    make_xlsx(DOCS / "lab2-routing.xlsx")
