"""Generate the Word and Excel documents of the blind334 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tlk2-assembly.docx (python-docx: heading, a note and numbered paragraphs, no times, no
predecessors, so the steps follow document order) and docs/msc4-routing.xlsx (openpyxl: a title row and a
routing table with op codes 10-80, times in seconds and a "Preceding ops" column).
The Markdown table (psl3) and the numbered plain-text instruction (lss5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TLK2_PARAS = [
    "Mount lid shell: set the lid shell in the lid fixture, dome down. Tool: lid fixture. "
    "Part: 1 lid shell p10926 (base).",
    "Press viewing window: press the clear viewing window into the shell opening until it is flush. "
    "Tool: window press. Part: 1 viewing window p10927.",
    "Fit lid O-ring: roll the lid O-ring into the groove of the shell. Tool: O-ring pick. "
    "Part: 1 lid O-ring p10921.",
    "Snap bayonet lugs: snap the four bayonet lugs onto the shell rim. Tool: snap pliers. "
    "Part: 4 bayonet lugs p10928.",
    "Clip turning handle: tap the turning handle onto the top of the lid until both clips engage. "
    "Tool: rubber mallet. Part: 1 turning handle p10929.",
    "Leak check: put the lid on the test pot, twist it shut and watch the window for bubbles. "
    "Tool: leak test bench.",
]

MSC4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load gland plate", "Place the gland plate in the seal fixture, bore up.", "seal fixture",
     "1 gland plate p10930 (base)", 20, None),
    (20, "Press stationary seat", "Press the ceramic seat with its rubber cup into the gland bore.", "seal press",
     "1 ceramic seat p10931; 1 seat cup p10932", 35, "10"),
    (30, "Fit sleeve O-ring", "Roll the O-ring into the groove of the shaft sleeve.", "sleeve mandrel",
     "1 sleeve O-ring p10933", 25, "10"),
    (40, "Mount rotating head", "Slide the carbon seal head and the seal spring onto the sleeve.", "sleeve mandrel",
     "1 carbon seal head p10934; 1 seal spring p10935", 45, "30"),
    (50, "Join sleeve and gland", "Push the sleeve unit through the gland until the seal faces touch.", "seal press",
     None, 40, "20; 40"),
    (60, "Fit collar screws", "Drive the two screws that hold the sleeve collar to the gland.", "torque driver",
     "2 stainless screws p10925", 30, "50"),
    (70, "Set centering clips", "Hook the two centering clips between collar and gland.", "snap pliers",
     "2 centering clips p10936", 15, "60"),
    (80, "Air decay test", "Pressurise the cartridge with air and watch the pressure decay.", "seal test rig",
     None, 90, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Twist-lock strainer lid TLK2 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the lid shell for moulding flash before you start.")
    for text in TLK2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind334"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Mechanical shaft seal MSC4"
    for r, row in enumerate(MSC4_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            if value is not None:
                ws.cell(row=r, column=c, value=value)
    wb.properties.creator = "blind334"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tlk2-assembly.docx")
    make_xlsx(DOCS / "msc4-routing.xlsx")
