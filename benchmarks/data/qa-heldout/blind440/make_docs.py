"""Generate the Excel and Word documents of the blind440 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/wsc2-routing.xlsx (openpyxl: a title row, a note row and a step table with op codes
10-70, standard times in minutes, predecessor codes) and docs/psx4-assembly.docx (python-docx: a
heading, a note paragraph and a step table without times, with predecessors).
The Markdown table (flp3) and the numbered plain-text instruction (crm9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WSC2_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops")
WSC2_ROWS = [
    (10, "Load cleat body", "Place the moulded cleat body in the cleat nest, sole side down.", "cleat nest",
     "1 cleat body p12686 (base)", 0.25, ""),
    (20, "Insert rubber pads", "Press the two rubber walking pads into the heel pockets.", "pad press",
     "2 rubber walking pads p12687", 0.5, "10"),
    (30, "Place wear plate", "Lay the steel wear plate over the cleat nose.", "plate locator",
     "1 steel wear plate p12688", 0.75, "10"),
    (40, "Rivet wear plate", "Set the two rivets through the wear plate and close them.", "rivet press",
     "2 rivets p12689", 1, "30"),
    (50, "Insert cleat washers", "Drop a cleat washer into each of the three bolt holes.", "assembly tweezers",
     "3 cleat washers p12690", 0.5, "20, 40"),
    (60, "Pre-fit cleat bolts", "Thread the three M5 cleat bolts through the washers, two turns each.",
     "hex driver", "3 M5 cleat bolts p12691", 1.25, "50"),
    (70, "Final inspection", "Check pad seating and rivet heads with the go/no-go gauge.", "cleat gauge",
     "", 0.5, "60"),
]

PSX4_HEADER = ("No.", "Operation", "Description", "Tool", "Parts", "Predecessors")
PSX4_ROWS = [
    ("1", "Clamp spindle", "Clamp the chromoly spindle in the spindle vise by its crank thread.", "spindle vise",
     "1 chromoly spindle p12681 (base)", ""),
    ("2", "Press needle bearing", "Press the needle bearing onto the inboard journal.", "arbor press",
     "1 needle bearing p12696", "1"),
    ("3", "Fit dust seal", "Push the lip seal over the needle bearing until it is flush.", "seal driver",
     "1 dust seal p12697", "2"),
    ("4", "Press outboard bearing", "Press the cartridge bearing onto the outboard journal.", "arbor press",
     "1 cartridge bearing p12682", "1"),
    ("5", "Tighten retaining nut", "Run the lock nut onto the outboard thread and torque it.", "torque wrench",
     "1 lock nut p12684", "3, 4"),
    ("6", "Laser-mark spindle", "Laser-mark the L/R side code on the spindle flat.", "laser marker", "", "5"),
    ("7", "Measure end play", "Measure the axial end play of the bearings with the dial indicator.",
     "dial indicator", "", "6"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "WSC2"
    ws.append(["Routing sheet: shoe cleat WSC2"])
    ws.append(["Note: one cleat per cycle; the pair is packed at the end of the line."])
    ws.append([])
    ws.append(list(WSC2_HEADER))
    for row in WSC2_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 30, 15, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Pedal axle assembly PSX4 — work instruction", level=1)
    doc.add_paragraph("Note: standard times for this sub-assembly are still being measured.")
    table = doc.add_table(rows=1, cols=len(PSX4_HEADER))
    table.style = "Table Grid"
    for cell, text in zip(table.rows[0].cells, PSX4_HEADER):
        cell.text = text
    for row in PSX4_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind440"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "wsc2-routing.xlsx")
    make_docx(DOCS / "psx4-assembly.docx")
