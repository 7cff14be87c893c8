"""Generate the Word and Excel documents of the blind173 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/spv2-routing.xlsx (openpyxl, a title row and a step table with op codes 10-70,
times in seconds) and docs/fpc6-work-instruction.docx (python-docx, heading, a note and numbered
paragraphs, no times). The Markdown table (iaj4) and the numbered text (hrl8) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SPV2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Mount valve body", "Put the valve body in the valve fixture, drain port down.", "valve fixture",
     "1 valve body p8788 (base)", 20, ""),
    (20, "Insert diaphragm", "Lay the diaphragm on the valve seat and press it flat.", "seal press",
     "1 diaphragm p8789", 35, "10"),
    (30, "Fit solenoid coil", "Set the solenoid coil on the armature tube and drive in the two screws.",
     "torque driver", "1 solenoid coil p8790; 2 M3 screws p8787", 40, "20"),
    (40, "Press in O-rings", "Press the two O-rings into the inlet and outlet grooves.", "seal press",
     "2 O-rings p8791", 25, "10"),
    (50, "Connect drain elbow", "Screw the drain elbow onto the outlet and tighten it.", "open-end spanner",
     "1 drain elbow p8792", 30, "30; 40"),
    (60, "Crimp cable connector", "Crimp the cable connector onto the coil leads.", "crimping pliers",
     "1 cable connector p8793", 45, "50"),
    (70, "Leak test", "Pressurise the valve with water and watch the drain port for drips.", "leak tester",
     "", 60, "60"),
]

FPC6_PARAS = [
    "Mount pedal base: clamp the pedal base in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 pedal base p8798 (base).",
    "Fit return springs: hook both compression springs into the pedal base. Tool: spring hook. "
    "Part: 2 compression springs p8796. After: 1.",
    "Install potentiometer: press the potentiometer into its holder under the pedal axle. Tool: ESD tweezers. "
    "Part: 1 potentiometer p8799. After: 1.",
    "Solder cable connector: solder the cable connector leads to the potentiometer tabs. Tool: soldering iron. "
    "Part: 1 cable connector p8793. After: 3.",
    "Close pedal cover: put the pedal cover on and drive in the four screws. Tool: torque driver. "
    "Part: 1 pedal cover p8784, 4 M3 screws p8787. After: 2, 4.",
    "Switch test: press the pedal through its travel and check the output with a multimeter. Tool: multimeter. "
    "After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Spittoon valve SPV2"
    ws["A2"] = "Note: flush the test rig before the first valve of a shift."
    for r, row in enumerate(SPV2_ROWS, start=4):
        for c, val in enumerate(row, start=1):
            if val != "":
                ws.cell(row=r, column=c, value=val)
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Foot control FPC6 — work instruction", level=1)
    doc.add_paragraph("Note: ground yourself at the ESD mat before handling the potentiometer.")
    for text in FPC6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind173"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "spv2-routing.xlsx")
    make_docx(DOCS / "fpc6-work-instruction.docx")
