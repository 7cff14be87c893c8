"""Generate the Word and Excel documents of the blind208 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bvv4-assembly.docx (python-docx: heading, a note, numbered paragraphs with Time and After, seconds and minutes)
and docs/bsd5-routing.xlsx (openpyxl: title rows and a step table, op codes 10-80, times in seconds).
The Markdown table (tsd3) and the prose text (rsk6, no times, document order) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BVV4_PARAS = [
    "Clamp valve body: clamp the vent valve body in the assembly fixture, thread down. Tool: assembly fixture. "
    "Part: 1 valve body p9293 (base). Time: 20 s.",
    "Insert membrane: lay the ePTFE membrane flat on the seat ring. Tool: membrane tweezers. "
    "Part: 1 ePTFE membrane p9294. Time: 30 s. After: 1.",
    "Fit O-ring: roll the O-ring into the outer groove of the valve body. Tool: O-ring tool. "
    "Part: 1 O-ring p9295. Time: 25 s. After: 1.",
    "Weld membrane: weld the membrane edge to the seat ring. Tool: ultrasonic welder. Time: 1.5 min. After: 2.",
    "Snap protective cap: press the protective cap over the membrane until it clicks. Tool: snap fixture. "
    "Part: 1 protective cap p9296. Time: 15 s. After: 3, 4.",
    "Tighten lock nut: screw the lock nut onto the valve thread and tighten it. Tool: torque driver. "
    "Part: 1 lock nut p9297. Time: 40 s. After: 5.",
    "Leak test: check air flow and leak rate of the finished valve. Tool: leak tester. Time: 2 min. After: 6.",
]

BSD5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load base housing", "Place the disconnect base housing in the housing nest.", "housing nest",
     "1 base housing p9287 (base)", 20, ""),
    (20, "Press contact blades", "Press the two copper contact blades into the base.", "contact press",
     "2 contact blades p9288", 35, "10"),
    (30, "Fit fuse link", "Set the fuse link across the blades and tighten its two screws.", "torque driver",
     "1 fuse link p9289; 2 M6 socket screws p9286", 50, "20"),
    (40, "Mount interlock switch", "Snap the interlock switch into its pocket in the base.", "snap fixture",
     "1 interlock switch p9290", 25, "10"),
    (50, "Solder interlock leads", "Solder the interlock switch leads to the pin header.", "soldering iron",
     "", 40, "40"),
    (60, "Snap top cover", "Snap the top cover onto the base until both latches click.", "snap fixture",
     "1 top cover p9291", 30, "30; 50"),
    (70, "Fit pull handle", "Slide the pull handle into the cover guides and seat it.", "soft-face mallet",
     "1 pull handle p9292", 20, "60"),
    (80, "Hipot test", "Apply the test voltage between contacts and housing and check the insulation.",
     "hipot tester", "", 70, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Battery pack vent valve BVV4 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the membranes in their bag until step 2; do not touch the membrane face.")
    for text in BVV4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind208"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: battery service disconnect BSD5"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Manual service disconnect for the 48 V battery rack. Revision 3."
    for r, row in enumerate(BSD5_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value)
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "bvv4-assembly.docx")
    make_xlsx(DOCS / "bsd5-routing.xlsx")
