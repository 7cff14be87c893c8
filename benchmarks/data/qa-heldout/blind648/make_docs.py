"""Generate the Word and Excel documents of the blind648 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/dcm5-assembly.docx (python-docx, heading, a note line and numbered paragraphs, no times) and
docs/dim8-routing.xlsx (openpyxl, title row and a routing table with op codes 10-80, times in seconds).
The Markdown table (tfr3) and the numbered plain-text document (trr6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

DCM5_PARAS = [
    "Place mount bracket: set the steel mount bracket in the mounting fixture. Tool: mounting fixture. "
    "Part: 1 mount bracket p16150 (base).",
    "Bond cushion pad: glue the elastomer cushion onto the top face of the bracket. Tool: adhesive dispenser. "
    "Part: 1 elastomer cushion p16151. After: 1.",
    "Press threaded stud: press the M8 threaded stud through the bracket hole from below. Tool: arbor press. "
    "Part: 1 M8 threaded stud p16152. After: 1.",
    "Fit washer and nut: slide the flat washer over the stud and torque the M8 lock nut down onto it. "
    "Tool: torque wrench. Part: 1 flat washer p16153, 1 M8 lock nut p16154. After: 3.",
    "Trim adhesive flash: cut away the adhesive squeezed out around the cushion edge. Tool: trimming knife. "
    "After: 2, 4.",
    "Compression check: press the cushion down by 3 mm and read the reaction force. Tool: force gauge. After: 5.",
]

DIM8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load base plate", "Put the base plate in the mounting fixture, pocket up.", "mounting fixture",
     "1 base plate p16155 (base)", 20, ""),
    (20, "Press rubber bushings", "Press a rubber bushing into each of the two plate eyes.", "bushing press",
     "2 rubber bushings p16156", 45, "10"),
    (30, "Seat elastomer cushion", "Set the elastomer cushion into the plate pocket.", "cushion locator",
     "1 elastomer cushion p16151", 30, "10"),
    (40, "Insert shoulder bolts", "Push a shoulder bolt through each rubber bushing.", "bolt feeder",
     "2 shoulder bolts p16157", 40, "20"),
    (50, "Snap cover cap", "Snap the cover cap over the cushion and the bolt heads.", "snap fixture",
     "1 cover cap p16158", 25, "30; 40"),
    (60, "Tighten lock nuts", "Run an M8 lock nut onto each shoulder bolt and torque it to 12 N·m.", "torque wrench",
     "2 M8 lock nuts p16154", 55, "50"),
    (70, "Apply part label", "Print the part label and stick it on the base plate.", "label printer",
     "1 part label p16159", 15, "60"),
    (80, "Load test", "Load the mount to 500 N and read the deflection.", "force gauge", "", 60, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Deck cushion mount DCM5 — assembly instruction", level=1)
    doc.add_paragraph("Note: let the adhesive flash off for the time on the can before trimming.")
    for text in DCM5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind648"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "DIM8"
    ws["A1"] = "Routing sheet: deck isolator mount DIM8"
    ws["A1"].font = Font(bold=True, size=13)
    for r, row in enumerate(DIM8_ROWS, start=2):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value if value != "" else None)
            if r == 2:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 58, 18, 30, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "dcm5-assembly.docx")
    make_xlsx(DOCS / "dim8-routing.xlsx")
