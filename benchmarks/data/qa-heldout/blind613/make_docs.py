"""Generate the Word and Excel documents of the blind613 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/crs5-assembly.docx (python-docx: heading, a note paragraph and numbered paragraphs with
Tool / Part / After fields, no times) and docs/dar6-routing.xlsx (openpyxl: merged title row, one
8-step table with op codes 10-80, times in seconds, predecessors by op code, plus a Notes sheet
without steps). The Markdown table (blp26-routing.md) and the prose plain text (rlp7-assembly.txt)
in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CRS5_PARAS = [
    "Clamp rest frame: clamp the rest frame in the assembly nest, window up. "
    "Tool: assembly nest. Part: 1 rest frame p15567 (base).",
    "Insert bristle ring: push the bristle ring into the frame window until it seats all round. "
    "Tool: ring press. Part: 1 bristle ring p15568. After: 1.",
    "Fit windage screws: screw the two windage screws into the frame bosses. "
    "Tool: hex driver. Part: 2 windage screws p15569. After: 1.",
    "Snap retaining cap: snap the retaining cap over the bristle ring. "
    "Tool: snap fixture. Part: 1 retaining cap p15577. After: 2.",
    "Mount bracket: bolt the frame to the mounting bracket with the two M4 screws. "
    "Tool: torque driver. Part: 1 mounting bracket p15575, 2 M4 button head screws p15560. After: 3, 4.",
    "Visual inspection: check the bristles for gaps under the inspection lamp. "
    "Tool: inspection lamp. After: 5.",
]

DAR6_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
DAR6_ROWS = [
    (10, "Load rest body", "Place the rest body in the assembly nest, mounting face down.",
     "assembly nest", "1 rest body p15570 (base)", 15, None),
    (20, "Press launcher shaft", "Press the launcher shaft through the two body bearings.",
     "arbor press", "1 launcher shaft p15571", 35, "10"),
    (30, "Wind torsion spring", "Slide the torsion spring over the shaft end and hook its leg into the body slot.",
     "spring hook", "1 torsion spring p15572", 40, "20"),
    (40, "Mount launcher arm", "Slide the launcher arm onto the shaft flat and tighten it.",
     "hex driver", "1 launcher arm p15573", 30, "20"),
    (50, "Stick felt pad", "Peel the backing off the felt pad and press it onto the arm cradle.",
     "pad roller", "1 felt pad p15574", 20, "40"),
    (60, "Fit mounting bracket", "Bolt the mounting bracket to the rest body with two M4 screws.",
     "torque driver", "1 mounting bracket p15575; 2 M4 button head screws p15560", 45, "10"),
    (70, "Crimp activation cord", "Thread the activation cord through the shaft clamp and crimp it.",
     "crimping pliers", "1 activation cord p15576", 50, "30; 50; 60"),
    (80, "Drop test", "Cock the launcher and release it ten times; the arm must drop clear every time.",
     "drop test rig", None, 60, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Containment arrow rest CRS5 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the bristle rings by the rim only.")
    for text in CRS5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind613"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: drop-away arrow rest DAR6"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(list(DAR6_HEADER))
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in DAR6_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 24, 72, 18, 56, 10, 14)):
        ws.column_dimensions[col].width = width
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Revision A. Cords are cut to length at the kitting bench."
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "crs5-assembly.docx")
    make_xlsx(DOCS / "dar6-routing.xlsx")
