"""Generate the Excel and Word documents of the blind375 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rma2-routing.xlsx (openpyxl, title rows and a step table with op codes, times in seconds)
and docs/cgt3-assembly.docx (python-docx, heading and numbered paragraphs, no times).
The Markdown table (cta4) and the prose text (sgt7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RMA2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Seat shaft adapter", "Place the motor shaft adapter in the cam fixture.", "cam fixture",
     "1 shaft adapter p11608 (base)", 15, ""),
    (20, "Press eccentric cam", "Press the eccentric cam onto the shaft adapter.", "arbor press",
     "1 eccentric cam p11609", 35, "10"),
    (30, "Press cam bearing", "Press the cam bearing over the cam pin.", "arbor press",
     "1 cam bearing p11610", 40, "20"),
    (40, "Insert needle slider", "Slide the needle slider into the guide slot of the frame.", "slider tweezers",
     "1 needle slider p11612", 30, "10"),
    (50, "Couple slider to cam", "Link the slider to the cam bearing with the drive pin.", "pin pusher",
     "1 drive pin p11614", 25, "30; 40"),
    (60, "Fit grommet", "Roll the rubber grommet over the slider tip.", "grommet pliers",
     "1 rubber grommet p11606", 15, "50"),
    (70, "Stroke check", "Turn the shaft by hand and read the needle stroke on the dial indicator.", "dial indicator",
     "", 45, "60"),
]

CGT3_PARAS = [
    "Seat grip shell: place the aluminium grip shell in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 grip shell p11618 (base).",
    "Press cartridge adapter: press the cartridge adapter into the front of the shell. Tool: adapter press. "
    "Part: 1 cartridge adapter p11619. After: 1.",
    "Fit back stem: screw the back stem into the rear of the shell. Tool: strap wrench. "
    "Part: 1 back stem p11616. After: 1.",
    "Lock set screws: drive in the two set screws that hold adapter and stem. Tool: torque screwdriver. "
    "Part: 2 M3 set screws p11611. After: 2, 3.",
    "Pull on grip cover: stretch the silicone grip cover over the shell. Tool: cover spreader. "
    "Part: 1 silicone grip cover p11613. After: 4.",
    "Cartridge fit test: click a test cartridge into the adapter and check that it locks without play. "
    "Tool: test cartridge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Rotary tattoo machine armature RMA2"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append([])
    for row in RMA2_ROWS:
        ws.append(list(row))
    for c in ws[3]:
        c.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 32, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Cartridge grip tube CGT3 — assembly instruction", level=1)
    doc.add_paragraph("Note: check that the cartridge adapter lot matches the traveller.")
    for text in CGT3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind375"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "rma2-routing.xlsx")
    make_docx(DOCS / "cgt3-assembly.docx")
