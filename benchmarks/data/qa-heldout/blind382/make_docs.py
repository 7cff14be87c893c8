"""Generate the Word and Excel documents of the blind382 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/wbr5-routing.xlsx (openpyxl: a title line, a note line and a step table with op codes
10-80, times in seconds, a Predecessors column) and docs/wpd6-instruction.docx (python-docx: a heading,
a note and numbered work-instruction paragraphs with After:, no times).
The Markdown table (bkr4) and the prose text (wst2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WBR5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Set wobble arm", "Lay the wobble arm in the pivot fixture, eye up.", "pivot fixture",
     "1 wobble arm p11726 (base)", 25, ""),
    (20, "Press pivot bushing", "Press the pivot bushing into the arm eye until flush.", "bearing press",
     "1 pivot bushing p11727", 35, "10"),
    (30, "Insert pivot bolt", "Drive the pivot bolt through the bushing.", "rubber mallet",
     "1 pivot bolt p11728", 20, "20"),
    (40, "Mount rollers on axle", "Slide the two rubber rollers onto the roller axle.", "axle jig",
     "1 roller axle p11731; 2 rubber rollers p11729", 60, "10"),
    (50, "Grease axle", "Grease the axle through its nipple until grease shows at both rollers.", "grease gun",
     "", 15, "40"),
    (60, "Fit axle to arm", "Set the axle into the arm ends and tighten a lock nut on each end.", "torque wrench",
     "2 M10 lock nuts p11720", 40, "30, 50"),
    (70, "Fit end caps", "Tap the two end caps over the lock nuts.", "rubber mallet",
     "2 end caps p11732", 30, "60"),
    (80, "Rock test", "Swing the arm through its full travel on the test stand and check the rollers turn freely.",
     "test stand", "", 45, "70"),
]

WPD6_PARAS = [
    "Clamp base plate: clamp the pedestal base plate flat in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 base plate p11738 (base).",
    "Bolt post to base plate: stand the pedestal post on the base plate and tighten its four flange bolts "
    "with a washer under each. Tool: torque wrench. Part: 1 pedestal post p11739, 4 flat washers p11725. After: 1.",
    "Fit U-bolts: push the four U-bolts through the slots of the base plate. Tool: rubber mallet. "
    "Part: 4 U-bolts p11730. After: 1.",
    "Mount winch: bolt the winch to the top flange of the post. Tool: socket wrench. Part: 1 winch p11736. After: 2.",
    "Wind strap: wind the winch strap evenly onto the drum. Tool: strap guide. After: 4.",
    "Clamp to tongue: tighten the U-bolt nuts around the trailer tongue. Tool: torque wrench. After: 3, 5.",
    "Load test: pull on the strap with the load tester and check that the post does not flex. "
    "Tool: load tester. After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl
    from openpyxl.styles import Font

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Wobble roller WBR5 — routing sheet"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Note: use the marine grease from the blue cartridges only."
    for r, row in enumerate(WBR5_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value if value != "" else None)
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 70, 18, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Winch pedestal WPD6 — assembly instruction", level=1)
    doc.add_paragraph("Note: the pedestal is heavy; lift the post with two people.")
    for text in WPD6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind382"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "wbr5-routing.xlsx")
    make_docx(DOCS / "wpd6-instruction.docx")
