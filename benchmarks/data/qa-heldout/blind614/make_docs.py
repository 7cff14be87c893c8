"""Generate the Word and Excel documents of the blind614 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/scr6-routing.xlsx (openpyxl: title row, note row, blank row, one step table with
op codes 10-80, Time (s), Preceding ops) and docs/sra3-assembly.docx (python-docx: heading, a
note paragraph, Word-numbered paragraphs `Operation: ... Tool: ... Part: ... After: ...`, no times).
The Markdown table (hpn4) and the prose text (slp5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SCR6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load main arm", "Lay the main arm in the arm fixture, eye facing up.", "arm fixture",
     "1 main arm p15586 (base)", 15, ""),
    (20, "Press pivot bushing", "Press the bronze bushing into the eye of the main arm.", "arbor press",
     "1 bronze bushing p15581", 40, "10"),
    (30, "Join forearm", "Set the forearm on the main arm eye and drive the pivot pin through both.", "pin punch",
     "1 forearm p15587; 1 pivot pin p15588", 50, "20"),
    (40, "Fit retaining ring", "Snap the retaining ring onto the end of the pivot pin.", "circlip pliers",
     "1 retaining ring p15585", 25, "30"),
    (50, "Bolt shoe bracket", "Bolt the shoe bracket to the free end of the main arm.", "torque wrench",
     "1 shoe bracket p15589; 2 M8 hex bolts p15590", 45, "20"),
    (60, "Grease pivot", "Grease the pivot joint through the bushing.", "grease gun",
     "1 lithium grease cartridge p15584", 20, "40; 50"),
    (70, "Set arm length", "Turn the adjusting screw until the arm length matches the gauge.", "arm length gauge",
     "", 35, "60"),
    (80, "Swing test", "Swing the arm through its full travel and check for binding.", "swing test rig",
     "", 60, "70"),
]

SRA3_PARAS = [
    "Mount rail body: clamp the slide rail body in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 slide rail body p15591 (base).",
    "Insert slider: push the slider block into the rail from the open end. Tool: rubber mallet. "
    "Part: 1 slider block p15592. After: 1.",
    "Press end caps: press both end caps onto the rail ends. Tool: arbor press. "
    "Part: 2 end caps p15593. After: 2.",
    "Mount closer arm: fit the closer arm on the slider pivot and tighten the two bolts. Tool: torque wrench. "
    "Part: 1 closer arm p15594, 2 M8 hex bolts p15590. After: 2.",
    "Fix hold-open stop: screw the hold-open stop into the rail at the marked position. Tool: hex key. "
    "Part: 1 hold-open stop p15595. After: 3, 4.",
    "Clip rail cover: clip the rail cover over the body. Tool: rubber mallet. "
    "Part: 1 rail cover p15596. After: 5.",
    "Function check: run the arm along the full rail and check that the hold-open engages. "
    "Tool: swing test rig. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: scissor closer arm SCR6"
    ws["A2"] = "Note: check the arm finish before loading."
    for r, row in enumerate(SCR6_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Slide-rail closer arm SRA3 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the rail.")
    for text in SRA3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind614"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "scr6-routing.xlsx")
    make_docx(DOCS / "sra3-assembly.docx")
