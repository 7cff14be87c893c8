"""Generate the Word and Excel documents of the blind692 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rsd2-assembly.docx (python-docx: heading, a note, numbered work-instruction paragraphs,
no times) and docs/jpx9-routing.xlsx (openpyxl: title row, a blank row, one op table with op codes
10-70, times in minutes, a Preceding ops column). The Markdown table (sdl4) and the numbered plain
text (jpl7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RSD2_PARAS = [
    "Clamp saddle body: clamp the saddle body in the saddle fixture, slot facing up. Tool: saddle fixture. "
    "Part: 1 saddle body p16891 (base).",
    "Press roller axle: press the roller axle through the saddle cheeks. Tool: arbor press. "
    "Part: 1 roller axle p16892. After: 1.",
    "Fit string roller: slide the string roller onto the axle and centre it. Tool: roller tweezers. "
    "Part: 1 string roller p16893. After: 2.",
    "Insert intonation screw: slip the saddle spring on and drive the intonation screw into the body. "
    "Tool: hex driver. Part: 1 intonation screw p16881, 1 saddle spring p16884. After: 1.",
    "Set height screws: thread both height grub screws into the saddle feet. Tool: 1.5 mm hex key. "
    "Part: 2 height grub screws p16882. After: 1.",
    "Lock the roller: tighten the roller lock screw against the axle. Tool: hex driver. "
    "Part: 1 roller lock screw p16899. After: 3, 4, 5.",
    "Spin test: spin the roller by hand and check that it runs free without wobble. Tool: dial indicator. "
    "After: 6.",
]

JPX9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Preceding ops"),
    (10, "Press jack cup", "Press the recessed jack cup into the football plate", "arbor press",
     "1 football plate p16894 (base); 1 jack cup p16895", 1, ""),
    (20, "Mount stereo jack", "Fit the stereo jack into the cup and tighten the jack nut", "jack wrench",
     "1 stereo output jack p16896; 1 jack nut p16887", 0.5, "10"),
    (30, "Strip lead wires", "Strip and tin the ends of the three lead wires", "wire stripper",
     "3 hookup wires p16889", 1.5, "10"),
    (40, "Solder jack leads", "Solder the leads to the tip, ring and sleeve lugs", "soldering iron",
     "", 2, "20; 30"),
    (50, "Clip strain relief", "Clip the strain relief over the soldered leads", "crimping pliers",
     "1 strain relief clip p16897", 0.5, "40"),
    (60, "Continuity test", "Check tip, ring and sleeve continuity and isolation", "multimeter", "", 1, "50"),
    (70, "Bag plate", "Bag the plate with its two plate screws and seal the bag", "bag sealer",
     "2 plate screws p16890; 1 protective bag p16898", 0.5, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Locking roller saddle RSD2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the rollers free of grease.")
    for text in RSD2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind692"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: football jack plate JPX9"
    ws.append([])
    for row in JPX9_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "rsd2-assembly.docx")
    make_xlsx(DOCS / "jpx9-routing.xlsx")
