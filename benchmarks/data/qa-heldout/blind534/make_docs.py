"""Generate the Excel and PDF documents of the blind534 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lps6-routing.xlsx (openpyxl: a title row, a note row, a blank row and a step table with op codes
10-80, Time (s), Preceding ops) and docs/cbp2-work-instruction.pdf (fpdf2: a title, a note line and numbered
work-instruction lines with Tool/Part/After fields, no times). The Markdown table (drs8) and the prose text
(flp9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LPS6_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
LPS6_ROWS = [
    (10, "Load swivel housing", "Set the swivel housing in the housing nest, bore up.", "housing nest",
     "1 swivel housing p14247 (base)", 15, ""),
    (20, "Press bearing cup", "Press the bearing cup into the housing bore until it bottoms.", "swivel press",
     "1 bearing cup p14248", 40, "10"),
    (30, "Insert thrust bearing", "Drop the thrust bearing into the bearing cup, cage side down.", "bearing pick",
     "1 thrust bearing p14249", 25, "20"),
    (40, "Fit mounting plate", "Put the mounting plate on the housing lugs and line up the bolt holes.", "alignment pins",
     "1 mounting plate p14250", 30, "10"),
    (50, "Grease thrust bearing", "Work grease into the thrust bearing until the cage is covered.", "grease gun", "", 20,
     "30"),
    (60, "Insert king bolt", "Push the king bolt down through the mounting plate, the bearing and the housing.",
     "bolt guide", "1 king bolt p14251", 35, "40; 50"),
    (70, "Tighten lock nut", "Run the lock nut onto the king bolt and tighten it to 40 Nm.", "torque wrench",
     "1 M10 lock nut p14245", 30, "60"),
    (80, "Check swivel torque", "Measure the torque needed to start the swivel; it must be below 2 Nm.",
     "swivel tester", "", 45, "70"),
]

CBP2_TITLE = "Work instruction: caster brake pad CBP2"
CBP2_NOTE = "Note: keep the bonding face free of grease and fingerprints."
CBP2_LINES = [
    "1. Clamp pad carrier: clamp the steel pad carrier in the pad fixture, bonding face up. Tool: pad fixture. "
    "Part: 1 pad carrier p14252 (base).",
    "2. Apply adhesive: brush a thin coat of heat-cure adhesive over the bonding face. Tool: glue brush. After: 1.",
    "3. Cut friction lining: cut the rubber friction lining to the outline of the carrier. Tool: lining cutter. "
    "Part: 1 rubber friction lining p14254. After: 1.",
    "4. Press lining: lay the lining on the glued face and press it flat. Tool: bonding press. After: 2, 3.",
    "5. Cure bond: keep the pad closed in the heated bonding press until the adhesive has set. Tool: bonding press. "
    "After: 4.",
    "6. Fit wear pin: press the wear indicator pin into the hole at the edge of the carrier. Tool: pin punch. "
    "Part: 1 wear indicator pin p14255. After: 1.",
    "7. Hook return springs: hook the two return springs into the eyes of the carrier. Tool: spring hook. "
    "Part: 2 return springs p14256. After: 5, 6.",
    "8. Hardness check: measure the hardness of the lining at three points. Tool: durometer. After: 7.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Low-profile swivel head LPS6 — assembly routing"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Line 4, released for series build."
    ws.append([])
    ws.append(list(LPS6_HEADER))
    for c in ws[4]:
        c.font = Font(bold=True)
    for row in LPS6_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 64, 18, 34, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind534"
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(format="A4")
    pdf.set_creator("blind534")
    pdf.set_auto_page_break(True, margin=15)
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, CBP2_TITLE, new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 10)
    pdf.cell(0, 7, CBP2_NOTE, new_x="LMARGIN", new_y="NEXT")
    pdf.ln(2)
    for line in CBP2_LINES:
        pdf.multi_cell(0, 5.5, line, new_x="LMARGIN", new_y="NEXT")
        pdf.ln(1.5)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "lps6-routing.xlsx")
    make_pdf(DOCS / "cbp2-work-instruction.pdf")
