"""Generate the Word and Excel documents of the blind94 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/crl3-routing.xlsx (openpyxl: two title lines above a step table with op codes 10-80,
times in seconds as numbers, a Predecessors column) and docs/mfk6-assembly.docx (python-docx:
a heading, a note paragraph and eight numbered work-instruction paragraphs, no times, no
predecessors, so document order). The Markdown table (ppx8) and the numbered plain text (vxm2)
in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CRL3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Place lid shell", "Place the lid shell upside down in the lid nest.", "lid nest",
     "1 lid shell p8320 (base)", 15, ""),
    (20, "Insert seal ring", "Press the PTFE O-ring into the groove of the lid shell.", "O-ring cone",
     "1 PTFE O-ring p8301", 30, "10"),
    (30, "Press thread insert", "Press the brass thread insert into the centre bore of the lid.", "arbor press",
     "1 brass thread insert p8321", 45, "10"),
    (40, "Fit lid knob", "Screw the lid knob into the thread insert until it stops.", "knob wrench",
     "1 lid knob p8322", 25, "30"),
    (50, "Snap retaining clips", "Snap the four retaining clips into the rim of the lid.", "clip pliers",
     "4 retaining clips p8323", 60, "20"),
    (60, "Screw cover plate", "Fit the cover plate and drive in the three screws.", "torque screwdriver",
     "1 cover plate p8325; 3 M2.5 screws p8324", 50, "40; 50"),
    (70, "Apply rating label", "Stick the rating label with the maximum speed on the cover plate.", "label printer",
     "1 rating label p8326", 20, "60"),
    (80, "Leak test", "Close the lid on a test rotor and check the pressure decay.", "leak tester", "", 90, "70"),
]

MFK6_PARAS = [
    "Mount knob hub: clamp the aluminium knob hub in the hub fixture. Tool: hub fixture. "
    "Part: 1 knob hub p8340 (base).",
    "Press bearing bushing: press the bronze bushing into the hub bore. Tool: arbor press. "
    "Part: 1 bronze bushing p8341.",
    "Insert focus shaft: push the focus shaft through the bushing from the gear side. Tool: shaft guide. "
    "Part: 1 focus shaft p8342.",
    "Grease shaft: apply silicone grease along the shaft where it runs in the bushing. Tool: grease dispenser. "
    "Part: 1 silicone grease p8302.",
    "Stack friction washers: lay the three friction washers onto the shaft end. Tool: ESD tweezers. "
    "Part: 3 friction washers p8343.",
    "Fit tension nut: screw the tension nut onto the shaft end against the washers. Tool: pin spanner. "
    "Part: 1 tension nut p8345.",
    "Pull on rubber grip: stretch the rubber grip ring over the knob rim. Tool: grip expander. "
    "Part: 1 rubber grip ring p8344.",
    "Torque check: turn the knob with the torque gauge and read the turning torque. Tool: torque gauge.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Centrifuge rotor lid CRL3"])
    ws.append(["Bio-containment lid for a fixed-angle rotor. Routing sheet, revision A."])
    ws.append([])
    for row in CRL3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Microscope focus knob MFK6 — assembly instruction", level=1)
    doc.add_paragraph("Note: work on the ESD mat and wear gloves.")
    for text in MFK6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind94"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "crl3-routing.xlsx")
    make_docx(DOCS / "mfk6-assembly.docx")
