"""Generate the Excel and Word documents of the blind560 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/acm9-routing.xlsx (openpyxl: a title and a note above a step table with op codes 10-90,
times in seconds, a Preceding ops column) and docs/flc3-assembly.docx (python-docx: a heading and
Word-numbered paragraphs, no times and no predecessors, so the steps follow document order).
The Markdown table (sos4) and the numbered plain-text document (bsw2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ACM9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp console shell", "Clamp the lower console shell in the console fixture.", "console fixture",
     "1 lower console shell p14688 (base)", 25, ""),
    (20, "Snap in joystick", "Press the joystick module into the front opening until the latches click.",
     "hand press", "1 joystick module p14689", 40, "10"),
    (30, "Insert control PCB", "Slide the control board into the rail guides of the shell.", "ESD tweezers",
     "1 control PCB p14690", 45, "10"),
    (40, "Plug joystick harness", "Plug the joystick harness into the board header.", "connector pliers",
     "1 joystick harness p14691", 30, "20; 30"),
    (50, "Fit emergency stop button", "Push the emergency stop button through the panel hole and tighten its ring nut.",
     "ring nut wrench", "1 emergency stop button p14692", 55, "10"),
    (60, "Bundle harness", "Bundle the harness and the stop button leads with three cable ties.", "cable tie gun",
     "3 cable ties p14693", 40, "40; 50"),
    (70, "Close upper shell", "Put the upper console shell on and drive in the six screws.", "torque screwdriver",
     "1 upper console shell p14694; 6 M4 self-tapping screws p14687", 80, "60"),
    (80, "Apply keypad overlay", "Peel the liner and roll the keypad overlay onto the upper shell.", "overlay roller",
     "1 keypad overlay p14695", 35, "70"),
    (90, "Function test", "Connect the console tester and run every key and the joystick through its range.",
     "console tester", "", 150, "80"),
]

FLC3_PARAS = [
    "Clamp console base: clamp the console base in the console fixture, armrest side down. Tool: console fixture. "
    "Part: 1 console base p14697 (base).",
    "Insert lever modules: push the four fingertip lever modules into their slots until they latch. Tool: hand press. "
    "Part: 4 fingertip lever modules p14698.",
    "Mount control board: set the control PCB on the standoffs and drive in the four screws. Tool: torque screwdriver. "
    "Part: 1 control PCB p14690, 4 M4 self-tapping screws p14687.",
    "Plug lever cables: plug each lever module cable into its socket on the board. Tool: connector pliers.",
    "Tie cables: bundle the lever cables with two cable ties. Tool: cable tie gun. Part: 2 cable ties p14693.",
    "Bond armrest pad: glue the armrest pad onto the console lid. Tool: adhesive dispenser. "
    "Part: 1 armrest pad p14699.",
    "Lever function check: move each lever through its full travel and read its signal on the tester. "
    "Tool: console tester.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet — armrest control console ACM9"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Note: ESD area, wear a wrist strap."
    for r, row in enumerate(ACM9_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value if value != "" else None)
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 26, 70, 20, 58, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Fingertip lever console FLC3 — assembly instruction", level=1)
    for text in FLC3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind560"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "acm9-routing.xlsx")
    make_docx(DOCS / "flc3-assembly.docx")
