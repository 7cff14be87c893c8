"""Generate the Word and Excel documents of the blind504 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mrd2-assembly.docx (python-docx: a heading and numbered paragraphs, no times) and
docs/srh4-routing.xlsx (openpyxl: a title row above a routing table with op codes 10-80, times in seconds).
The Markdown table (crd7) and the numbered plain-text instruction (src6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MRD2_PARAS = [
    "Mount gear housing: clamp the gear housing on the assembly stand. Tool: assembly stand. "
    "Part: 1 gear housing p13749 (base).",
    "Fit gear motor: set the gear motor on the housing flange and tighten the four hex bolts. Tool: torque wrench. "
    "Part: 1 gear motor p13750, 4 M6 hex bolts p13740. After: 1.",
    "Mount reel drum: lift the reel drum onto the housing spindle. Tool: chain hoist. "
    "Part: 1 reel drum p13751. After: 1.",
    "Wire motor leads: crimp ring terminals on the three motor leads and connect them to the terminal strip. "
    "Tool: crimping tool. Part: 3 ring terminals p13742. After: 2.",
    "Fit slip clutch: slide the slip clutch between the motor shaft and the drum hub and set the slip torque. "
    "Tool: torque wrench. Part: 1 slip clutch p13752. After: 2, 3.",
    "Check rotation direction: jog the motor and confirm that the drum winds the cable in. Tool: jog controller. "
    "After: 4, 5.",
    "Load test: run the reel with the rated cable load in both directions. Tool: load test rig. After: 6.",
]

SRH4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Clamp housing body", "Clamp the cast housing body in the housing fixture.", "housing fixture",
     "1 housing body p13753 (base)", 30, ""),
    (20, "Press rotor bearings", "Press both sealed ball bearings into the housing bores.", "bearing press",
     "2 sealed ball bearings p13741", 75, "10"),
    (30, "Insert ring rotor", "Insert the slip ring rotor through the bearings.", "rotor guide sleeve",
     "1 slip ring rotor p13754", 60, "20"),
    (40, "Mount brush holder", "Screw the brush holder to the housing wall with four cap screws.", "torque wrench",
     "1 brush holder p13755; 4 M4 cap screws p13757", 90, "10"),
    (50, "Adjust brush contact", "Set the brushes onto the rings and adjust the contact pressure.", "spring gauge",
     "", 120, "30; 40"),
    (60, "Fit shaft seal", "Press the radial shaft seal into the drive-end bore.", "seal press",
     "1 radial shaft seal p13743", 40, "30"),
    (70, "Close housing lid", "Put the housing lid on and tighten its four cap screws.", "torque wrench",
     "1 housing lid p13756; 4 M4 cap screws p13757", 55, "50; 60"),
    (80, "Insulation test", "Test the insulation resistance between the rings and the housing at 500 V.",
     "insulation tester", "", 150, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Motor-driven cable reel MRD2 — assembly instruction", level=1)
    doc.add_paragraph("Note: lock out the supply before working on the motor leads.")
    for text in MRD2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind504"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Slip ring housing SRH4 — routing sheet"])
    ws.append([])
    for row in SRH4_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 42, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "mrd2-assembly.docx")
    make_xlsx(DOCS / "srh4-routing.xlsx")
