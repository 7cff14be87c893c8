"""Generate the Word and Excel documents of the blind462 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ebs44-assembly.docx (python-docx: heading, note, numbered paragraphs, no times) and
docs/fch38-routing.xlsx (openpyxl: title row, header, op codes 10-80, cycle time in seconds).
The Markdown table (bsw27) and the numbered plain text (flh61) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

EBS44_PARAS = [
    "Mount enclosure: clamp the switch enclosure in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 switch enclosure p13052 (base).",
    "Place sensor board: lay the capacitive sensor board on the enclosure standoffs. Tool: ESD tweezers. "
    "Part: 1 sensor board p13053. After: 1.",
    "Fit cable gland: screw the cable gland into the enclosure end wall. Tool: gland wrench. "
    "Part: 1 cable gland p13044. After: 1.",
    "Connect pigtail: solder the three pigtail wires to the board pads. Tool: soldering iron. "
    "Part: 3 pigtail wires p13054. After: 2, 3.",
    "Pot electronics: fill the enclosure with potting compound until the board is covered. Tool: dispensing gun. "
    "Part: 1 potting compound p13055. After: 4.",
    "Mark serial: laser-mark the serial number on the enclosure side wall. Tool: laser marker. After: 4.",
    "Screw lid: fit the enclosure lid and tighten the two screws. Tool: torque driver. "
    "Part: 1 enclosure lid p13057, 2 M3 stainless screws p13045. After: 5, 6.",
    "Function test: dip the sensor face in water and check that the pump output switches. Tool: switch tester. "
    "After: 7.",
]

FCH38_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Cycle time/s", "Preceding ops"),
    (10, "Clamp float cage", "Clamp the float cage in the weld nest.", "weld nest", "1 float cage p13058 (base)", 20, None),
    (20, "Press guide rod", "Press the stainless guide rod into the cage floor.", "arbor press", "1 guide rod p13059", 35, "10"),
    (30, "Bond magnet", "Bond the ring magnet into the foam float with adhesive.", "dispensing gun",
     "1 ring magnet p13049; 1 foam float p13048", 50, "10"),
    (40, "Thread float", "Slide the float over the guide rod.", "float gauge", None, 25, "20; 30"),
    (50, "Weld cage cap", "Place the cage cap and weld it to the cage rim.", "ultrasonic welder", "1 cage cap p13056", 45, "40"),
    (60, "Snap strainer grid", "Snap the strainer grid onto the cage inlet.", "snap fixture", "1 strainer grid p13051", 15, "10"),
    (70, "Drive mounting screws", "Drive the two mounting screws into the cage lugs.", "torque driver",
     "2 M3 stainless screws p13045", 30, "50; 60"),
    (80, "Float travel check", "Move the float through its full stroke and check it runs free on the rod.", "float gauge",
     None, 40, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Electronic bilge pump switch EBS44 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the sensor board with ESD protection.")
    for text in EBS44_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind462"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Caged float housing FCH38"
    for r, row in enumerate(FCH38_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    wb.properties.creator = "blind462"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ebs44-assembly.docx")
    make_xlsx(DOCS / "fch38-routing.xlsx")
