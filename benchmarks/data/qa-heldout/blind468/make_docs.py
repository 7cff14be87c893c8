"""Generate the Word and Excel documents of the blind468 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fnc2-assembly.docx (python-docx, heading, a note and Word-numbered paragraphs, no times) and
docs/lva6-routing.xlsx (openpyxl, a title row and a step table with op codes 10-70, times in minutes).
The Markdown table (fjc3) and the prose text (cfn9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FNC2_PARAS = [
    "Clamp cartridge housing: clamp the cartridge housing in the needle fixture. Tool: needle fixture. "
    "Part: 1 cartridge housing p13149 (base).",
    "Insert packing seal: push the PTFE packing seal into the front bore of the housing. Tool: seal press. "
    "Part: 1 PTFE packing seal p13150. After: 1.",
    "Insert needle spring: drop the needle spring into the rear bore of the housing. Tool: spring tweezers. "
    "Part: 1 needle spring p13151. After: 1.",
    "Slide fluid needle: slide the fluid needle through the spring and the packing seal until the tip shows. "
    "Tool: needle guide sleeve. Part: 1 fluid needle p13152. After: 2, 3.",
    "Screw packing nut: screw the packing nut onto the housing front and tighten it. Tool: packing nut wrench. "
    "Part: 1 packing nut p13153. After: 4.",
    "Fit adjustment knob: turn the adjustment knob onto the rear thread until it stops on the spring. "
    "Tool: knob spanner. Part: 1 adjustment knob p13154. After: 4.",
    "Leak test: pressurise the cartridge with 3 bar and check the packing seal for leaks. Tool: leak tester. "
    "After: 5, 6.",
]

LVA6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Preceding ops"),
    (10, "Load cap body", "Put the LVLP cap body in the cap nest, face down.", "cap nest",
     "1 LVLP cap body p13145 (base)", 0.5, None),
    (20, "Press distribution ring", "Press the air distribution ring onto the rear of the cap body.", "arbor press",
     "1 air distribution ring p13146", 0.75, "10"),
    (30, "Insert mesh screen", "Drop the fine mesh screen into the distribution ring.", "screen tweezers",
     "1 mesh screen p13147", 0.5, "20"),
    (40, "Fit O-ring", "Roll the Viton O-ring into the rear groove of the cap body.", "O-ring pick",
     "1 Viton O-ring p13143", 0.25, "10"),
    (50, "Drive locking screws", "Drive the three locking screws through the ring into the cap body.",
     "torque screwdriver", "3 M2 locking screws p13148", 1.5, "30; 40"),
    (60, "Laser mark rim", "Laser mark the cap size and the lot number on the rim.", "laser marker", None, 0.5, "50"),
    (70, "Flow test", "Blow air through the cap on the test bench and check the spray pattern.",
     "airflow test bench", None, 2, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Fluid needle cartridge FNC2 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the needle tip with the protective cap on.")
    for text in FNC2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind468"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "LVA6"
    ws.append(["Routing sheet: LVLP air cap LVA6"])
    ws.append([])
    for row in LVA6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 20, 32, 11, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fnc2-assembly.docx")
    make_xlsx(DOCS / "lva6-routing.xlsx")
