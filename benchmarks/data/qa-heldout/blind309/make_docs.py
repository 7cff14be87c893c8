"""Generate the Word and Excel documents of the blind309 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/awp9-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/ulv3-routing.xlsx (openpyxl, a title line and a step
table with op codes 10-60, times in seconds). The Markdown table (tpp6) and the numbered
plain-text instruction (trv2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

AWP9_PARAS = [
    "Set pump housing: place the pump housing in the pump fixture. Tool: pump fixture. "
    "Part: 1 pump housing p10513 (base).",
    "Press wobble plate: press the wobble plate onto the motor shaft inside the housing. Tool: bearing press. "
    "Part: 1 wobble plate p10514.",
    "Insert pistons: insert the three pistons into the cylinder bores. Tool: piston insertion tool. "
    "Part: 3 pistons p10515.",
    "Fit valve plate: lay the valve plate over the cylinder bores with the reed valves facing up. "
    "Tool: alignment pins. Part: 1 valve plate p10516.",
    "Mount cylinder head: set the cylinder head on the valve plate and tighten the six screws crosswise. "
    "Tool: torque wrench. Part: 1 cylinder head p10517, 6 M6 socket screws p10505.",
    "Check shaft rotation: turn the shaft by hand and check that it runs freely. Tool: hand crank.",
    "Leak test: pressurise the pump with air under water and check for bubbles. Tool: air leak tester.",
]

ULV3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp valve body", "Clamp the unloader valve body in the valve vise", "valve vise",
     "1 unloader valve body p10508 (base)", 20, None),
    (20, "Insert piston", "Push the unloader piston with its two O-rings into the body bore", "piston insertion tool",
     "1 unloader piston p10509; 2 Viton O-rings p10504", 35, "10"),
    (30, "Fit check ball", "Drop the check ball into the outlet port", "ball tweezers",
     "1 check ball p10510", 25, "10"),
    (40, "Install control spring", "Set the control spring on the piston and screw on the adjusting cap",
     "spring compressor", "1 control spring p10511; 1 adjusting cap p10512", 45, "20; 30"),
    (50, "Adjust bypass pressure", "Turn the adjusting cap until the gauge shows the bypass pressure",
     "adjusting key", None, 60, "40"),
    (60, "Leak test", "Pressurise the valve on the test bench and check for leaks at the piston",
     "pressure test bench", None, 90, "50"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Axial wobble plate pump AWP9 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the cylinder bores covered until the pistons go in.")
    for text in AWP9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind309"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "ULV3"
    ws.append(["Routing sheet: unloader valve ULV3"])
    ws.append([])
    for row in ULV3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 22, 48, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "awp9-assembly.docx")
    make_xlsx(DOCS / "ulv3-routing.xlsx")
