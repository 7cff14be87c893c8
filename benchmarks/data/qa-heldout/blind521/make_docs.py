"""Generate the Excel and Word documents of the blind521 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/edh52-routing.xlsx (openpyxl, title rows and a step table, times in seconds) and
docs/wcb19-assembly.docx (python-docx, heading and numbered paragraphs, no times).
The Markdown table (qcb71) and the numbered plain-text instruction (rdh38) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

EDH52_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Load head housing", "Put the head housing into the nest fixture, bristle side up", "nest fixture",
     "1 head housing p14020 (base)", 10, ""),
    (2, "Insert drive shaft", "Push the drive shaft into the housing bore", "shaft press",
     "1 drive shaft p14021", 25, "1"),
    (3, "Press shaft seal", "Press the shaft seal into the bore behind the shaft collar", "arbor press",
     "1 shaft seal p14022", 20, "2"),
    (4, "Fit bristle carrier", "Place the bristle carrier on the carrier pivot", "carrier jig",
     "1 bristle carrier p14023", 30, "1"),
    (5, "Snap carrier springs", "Snap both carrier springs between carrier and housing", "spring pliers",
     "2 carrier springs p14024", 35, "4"),
    (6, "Weld end cap", "Weld the end cap onto the housing", "ultrasonic welder",
     "1 end cap p14025", 40, "3; 5"),
    (7, "Fit colour ring", "Press the colour ring over the end cap", "arbor press",
     "1 colour ring p14026", 15, "6"),
    (8, "Leak test", "Pressurise the head and check the seal for leaks", "leak tester", "", 60, "7"),
]

WCB19_PARAS = [
    "Clamp charger housing: clamp the charger housing in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 charger housing p14037 (base).",
    "Insert USB-C socket: seat the USB-C socket in the housing opening. Tool: ESD tweezers. "
    "Part: 1 USB-C socket p14038. After: 1.",
    "Fit charging coil: lay the charging coil on the coil post. Tool: coil placer. "
    "Part: 1 charging coil p14031. After: 1.",
    "Solder connections: solder the socket pins and the coil leads to the housing harness. "
    "Tool: soldering iron. After: 2, 3.",
    "Screw top plate: put the top plate on and drive in the two screws. Tool: torque driver. "
    "Part: 1 top plate p14039, 2 M2 screws p14035. After: 4.",
    "Hipot test: test the insulation between socket and coil. Tool: hipot tester. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: sonic toothbrush drive head EDH52"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Replaceable drive head, revision C"
    for i, row in enumerate(EDH52_ROWS, start=4):
        for j, val in enumerate(row, start=1):
            c = ws.cell(row=i, column=j, value=val)
            if i == 4:
                c.font = Font(bold=True)
    for col, w in zip("ABCDEFG", (6, 22, 58, 18, 30, 9, 8)):
        ws.column_dimensions[col].width = w
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Travel charger base WCB19 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear an ESD wrist strap at this station.")
    for text in WCB19_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind521"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "edh52-routing.xlsx")
    make_docx(DOCS / "wcb19-assembly.docx")
