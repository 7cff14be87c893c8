"""Generate the Excel and Word documents of the blind481 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/tbk3-routing.xlsx (openpyxl: a merged title row, op codes 10-70, times as numbers in a
"Time (s)" column, predecessors by op code, a second "Notes" sheet without a step table) and
docs/tbd5-assembly.docx (python-docx: a heading, a note line and Word-numbered paragraphs without
times and without predecessors, so the steps follow document order).
The Markdown table (ftx4) and the numbered plain-text instruction (ftb6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TBK3_ROWS = [
    (10, "Load insulating base", "Snap the insulating base onto the DIN rail section in the rail holder",
     "rail holder", "1 insulating base p13373 (base)", 15, None),
    (20, "Insert busbar", "Press the copper busbar into the base channel",
     "arbor press", "1 copper busbar p13374", 30, "10"),
    (30, "Fit fuse clips", "Push the four fuse clips into their pockets",
     "clip inserter", "4 fuse clips p13375", 40, "10"),
    (40, "Mount screw clamps", "Set the screw clamps on the busbar and tighten them",
     "torque driver", "6 screw clamps p13377", 60, "20"),
    (50, "Insert string fuses", "Snap the two string fuses into the fuse clips",
     "fuse inserter", "2 string fuses p13378", 20, "30"),
    (60, "Continuity test", "Probe every clamp to busbar path and each fuse path",
     "continuity tester", "", 45, "40; 50"),
    (70, "Clip marker strip", "Clip the printed marker strip over the clamp row",
     "marker applicator", "1 marker strip p13376", 10, "60"),
]

TBD5_PARAS = [
    "Load terminal housing: place the terminal housing in the assembly nest, screw openings up. "
    "Tool: assembly nest. Part: 1 terminal housing p13379 (base).",
    "Insert phase busbars: press the three phase busbars into the housing slots L1, L2 and L3. "
    "Tool: arbor press. Part: 3 copper busbars p13374.",
    "Fit screw clamps: set a screw clamp on each busbar end and tighten it. "
    "Tool: torque driver. Part: 4 screw clamps p13377.",
    "Insulation test: apply 2.5 kV between neighbouring phases and check for breakdown. "
    "Tool: insulation tester.",
    "Clip marker strip: clip the marker strip over the clamp row. "
    "Tool: marker applicator. Part: 1 marker strip p13376.",
    "Final visual check: check the clamps, busbars and marking under the magnifier lamp. "
    "Tool: magnifier lamp.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "PV string terminal block TBK3 (rev. 2)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(["Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"])
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in TBK3_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 24, 62, 20, 34, 10, 14)):
        ws.column_dimensions[col].width = width
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Combiner line 2: keep the fuse clips in the ESD bin until use."
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("AC output terminal block TBD5 — assembly instruction", level=1)
    doc.add_paragraph("Note: the insulation test station must be interlocked before step 4.")
    for text in TBD5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind481"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tbk3-routing.xlsx")
    make_docx(DOCS / "tbd5-assembly.docx")
