"""Generate the Word and Excel documents of the blind207 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tsh2-assembly.docx (python-docx: heading, a note, six paragraphs in Word's list
numbering with Tool / Part / Time / After fields, times in seconds and minutes) and
docs/csx8-routing.xlsx (openpyxl: merged title row, one step table with op codes 10-70,
Time (s) as numbers, Predecessors by op code).
The Markdown table (rdc7) and the prose text (cgd5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TSH2_PARAS = [
    "Mount shifter housing: clamp the shifter housing in the housing fixture. Tool: housing fixture. "
    "Part: 1 shifter housing p9192 (base). Time: 20 s.",
    "Press pivot bushing: press the pivot bushing into the housing bore. Tool: bushing press. "
    "Part: 1 pivot bushing p9185. Time: 35 s. After: 1.",
    "Insert ratchet spool: slide the ratchet spool over the pivot bushing. Tool: spool setting tool. "
    "Part: 1 ratchet spool p9193. Time: 40 s. After: 2.",
    "Fit indexing pawl: set the indexing pawl and the pawl spring into the pawl pocket. Tool: spring hook. "
    "Part: 1 indexing pawl p9194, 1 pawl spring p9195. Time: 1.5 min. After: 1.",
    "Fit circlip: snap the circlip into the pivot groove above the spool. Tool: circlip pliers. "
    "Part: 1 circlip p9196. Time: 25 s. After: 3, 4.",
    "Shift test: cycle the trigger through all twelve positions and count the clicks. Tool: shift test rig. "
    "Time: 2 min. After: 5.",
]

CSX8_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors")
CSX8_ROWS = [
    (10, "Load spider", "Place the spider body on the spline fixture, drive side up.", "spline fixture",
     "1 spider body p9187 (base)", 25, None),
    (20, "Fit chainring", "Set the chainring on the spider arms with the tooth marking facing out.", "chainring jig",
     "1 chainring p9188", 35, "10"),
    (30, "Tighten chainring bolts", "Dab threadlocker on the five chainring bolts and torque them to 8 Nm in a star pattern.",
     "torque wrench", "5 chainring bolts p9189; 1 threadlocker p9198", 120, "20"),
    (40, "Press dust seal", "Press the dust seal into the centre bore of the spider.", "seal press",
     "1 dust seal p9191", 30, "10"),
    (50, "Screw on lockring", "Thread the spider lockring onto the spider and tighten it.", "lockring tool",
     "1 spider lockring p9190", 45, "30; 40"),
    (60, "Runout check", "Spin the spider on the truing stand and read the chainring runout.", "dial indicator",
     None, 60, "50"),
    (70, "Laser mark", "Laser-mark the serial number on the spider arm.", "laser marker", None, 20, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Trigger shifter TSH2 - assembly instruction", level=1)
    doc.add_paragraph("Note: grease the pivot bore lightly before step 2.")
    for text in TSH2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind207"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Crank spider CSX8"
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(list(CSX8_HEADER))
    for row in CSX8_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 70, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tsh2-assembly.docx")
    make_xlsx(DOCS / "csx8-routing.xlsx")
