"""Generate the Word and Excel documents of the blind628 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/iau3-assembly.docx (python-docx: heading, a note and numbered paragraphs, no times)
and docs/iau6-routing.xlsx (openpyxl: a title row, a note row and a routing table with op codes
10-80, times in seconds). The Markdown table (gkc4) and the numbered plain text (gkc9) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

IAU3_PARAS = [
    "Place auger housing: set the auger housing in the assembly fixture, open end up. Tool: assembly fixture. "
    "Part: 1 auger housing p15835 (base).",
    "Press shaft seal: press the shaft seal into the housing bore until it is flush. Tool: arbor press. "
    "Part: 1 shaft seal p15831. After: 1.",
    "Insert auger rod: slide the auger rod through the shaft seal into the housing. Tool: rod guide. "
    "Part: 1 auger rod p15836. After: 2.",
    "Fit ice breaker plate: set the ice breaker plate into the housing outlet and fix it with the two screws. "
    "Tool: torque driver. Part: 1 ice breaker plate p15837, 2 M4 screws p15833. After: 1.",
    "Mount drive gear: press the drive gear onto the square end of the auger rod. Tool: arbor press. "
    "Part: 1 drive gear p15838. After: 3.",
    "Grease gear teeth: apply a bead of food-grade grease around the gear teeth. Tool: grease dispenser. After: 5.",
    "Close housing: put the housing lid on and snap it shut over the gear. Tool: assembly fixture. "
    "Part: 1 housing lid p15839. After: 4, 6.",
    "Rotation check: turn the gear with the torque gauge and check the breakaway torque. Tool: torque gauge. After: 7.",
]

IAU6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Mount auger", "Clamp the auger in the V-block fixture, flight end down", "V-block fixture",
     "1 ice auger p15828 (base)", 30, None),
    (20, "Press drive coupling", "Press the drive coupling onto the square end of the auger", "arbor press",
     "1 drive coupling p15829", 45, "10"),
    (30, "Install shaft seal", "Slide the shaft seal over the coupling until it sits on the shoulder", "seal installer",
     "1 shaft seal p15831", 35, "20"),
    (40, "Press bearings", "Press the two shaft bearings onto the auger journals", "arbor press",
     "2 shaft bearings p15830", 60, "10"),
    (50, "Grease bearings", "Apply food-grade grease to both bearings", "grease dispenser", None, 25, "40"),
    (60, "Mount crusher blades", "Fix the three crusher blades to the auger tip with four screws", "torque driver",
     "3 crusher blades p15832; 4 M4 screws p15833", 90, "10"),
    (70, "Fit end cap", "Push the end cap over the tip bearing", "arbor press", "1 end cap p15834", 20, "30; 50; 60"),
    (80, "Spin test", "Spin the auger at 60 rpm and check the runout", "runout gauge", None, 120, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Ice bucket auger IAU3 — assembly instruction", level=1)
    doc.add_paragraph("Note: food contact parts, wear clean nitrile gloves.")
    for text in IAU3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind628"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: ice maker auger IAU6"
    ws["A2"] = "Stainless auger for the crushed-ice dispenser. Revision 2."
    for r, row in enumerate(IAU6_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "iau3-assembly.docx")
    make_xlsx(DOCS / "iau6-routing.xlsx")
