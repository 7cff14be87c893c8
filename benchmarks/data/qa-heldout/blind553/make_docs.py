"""Generate the Excel and PDF documents of the blind553 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/jpc6-routing.xlsx (openpyxl, a title row, a note row and a step table with op codes
10-80, times in seconds) and docs/spm9-work-instruction.pdf (fpdf2, heading and a ruled step table,
times in minutes). The Markdown table (ojk3) and the prose text (hbm2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

JPC6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Place jack plate", "Lay the chrome jack plate face down in the plate nest.", "plate nest",
     "1 jack plate p14566 (base)", 15, ""),
    (20, "Fit jack socket", "Put the mono jack socket through the plate hole and tighten its nut.", "12 mm nut driver",
     "1 mono jack socket p14561; 1 jack nut p14564", 40, "10"),
    (30, "Solder output cable", "Solder the shielded output cable to the jack lugs.", "soldering iron",
     "1 shielded output cable p14567", 75, "20"),
    (40, "Apply foam gasket", "Stick the foam gasket around the rim on the back of the plate.", "gasket roller",
     "1 foam gasket p14568", 20, "10"),
    (50, "Set mounting screws", "Start the two mounting screws in the plate holes.", "PH1 screwdriver",
     "2 mounting screws p14569", 25, "30; 40"),
    (60, "Tie cable", "Fix the output cable to the socket body with a cable tie.", "cable tie gun",
     "1 cable tie p14570", 20, "50"),
    (70, "Continuity test", "Check tip and sleeve continuity through the output cable.", "continuity tester",
     "", 45, "60"),
    (80, "Bag and label", "Put the plate in a poly bag and stick the part label on it.", "label printer",
     "1 poly bag p14571", 30, "70"),
]

SPM9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Fix pickguard", "Lay the pickguard face down on the guard fixture", "guard fixture",
     "1 pickguard p14576 (base)", "0.5", ""),
    ("2", "Place single-coil pickup", "Drop the single-coil pickup into the guard cut-out", "pickup cradle",
     "1 single-coil pickup p14577", "0.5", "1"),
    ("3", "Fit rubber tubes", "Put the two rubber height tubes on the screw bosses", "spring tweezers",
     "2 rubber tubes p14578", "1", "1"),
    ("4", "Drive mounting screws", "Drive both mounting screws through the guard and tubes into the pickup flange",
     "PH1 screwdriver", "2 mounting screws p14569", "1.5", "2; 3"),
    ("5", "Solder hookup wire", "Solder the hookup wire to the hot eyelet of the pickup", "soldering iron",
     "1 hookup wire p14579", "2", "4"),
    ("6", "Coil resistance test", "Measure the coil resistance between the hookup wire and ground", "multimeter",
     "", "1", "5"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: jack plate JPC6"])
    ws.append(["Note: check the plate finish for scratches before loading it."])
    ws.append([])
    for row in JPC6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: single-coil pickup mount SPM9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 42, 84, 32, 52, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in SPM9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "jpc6-routing.xlsx")
    make_pdf(DOCS / "spm9-work-instruction.pdf")
