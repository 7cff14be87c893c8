"""Generate the Excel and Word documents of the blind527 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cfk7-routing.xlsx (openpyxl, a title row, op codes 10-80, `Time (s)` numbers, `Preceding ops`)
and docs/rfk3-assembly.docx (python-docx, heading and numbered paragraphs, no times, no After: document order).
The Markdown table (ksc6) and the numbered plain text (spc5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CFK7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load knob hub", "Put the knob hub in the hub fixture", "hub fixture", "1 knob hub p14128 (base)", 15, ""),
    (20, "Grease hub bore", "Apply focus grease inside the hub bore", "grease dispenser", "1 focus grease p14133", 25, "10"),
    (30, "Insert tension spring", "Drop the tension spring into the greased hub bore", "spring tweezers",
     "1 tension spring p14132", 20, "20"),
    (40, "Press grip ring", "Press the knurled grip ring onto the hub rim", "arbor press", "1 knurled grip ring p14129", 30, "10"),
    (50, "Stack friction washers", "Stack the two friction washers over the tension spring", "washer guide",
     "2 friction washers p14130", 35, "30"),
    (60, "Tighten set screw", "Drive the set screw into the side of the hub", "hex key 1.5 mm", "1 M3 set screw p14125", 40,
     "40; 50"),
    (70, "Snap end cap", "Snap the end cap into the hub face", "snap fixture", "1 end cap p14131", 15, "60"),
    (80, "Torque check", "Turn the knob on the torque tester and record the running torque", "torque tester", "", 50, "70"),
]

RFK3_PARAS = [
    "Seat ratchet wheel: place the ratchet wheel in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 ratchet wheel p14134 (base).",
    "Grease ratchet teeth: spread focus grease over the ratchet teeth. Tool: grease dispenser. "
    "Part: 1 focus grease p14133.",
    "Fit pawl: set the pawl on its pin beside the wheel. Tool: pawl tweezers. Part: 1 pawl p14135.",
    "Hook pawl spring: hook the pawl spring between the pawl and the spring post. Tool: spring hook. "
    "Part: 1 pawl spring p14136.",
    "Mount knob shell: slide the knob shell over the ratchet wheel and tighten the two set screws. "
    "Tool: hex key 1.5 mm. Part: 1 knob shell p14137, 2 M3 set screws p14125.",
    "Click count check: turn the knob one full turn and count the ratchet clicks. Tool: click counter.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "CFK7"
    ws.append(["Routing sheet: coarse focus knob CFK7"])
    ws.merge_cells(start_row=1, start_column=1, end_row=1, end_column=7)
    ws.append([])
    for row in CFK7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Ratchet focus knob RFK3 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the ratchet parts free of dust.")
    for text in RFK3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind527"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cfk7-routing.xlsx")
    make_docx(DOCS / "rfk3-assembly.docx")
