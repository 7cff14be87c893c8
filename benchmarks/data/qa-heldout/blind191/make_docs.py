"""Generate the Word and Excel documents of the blind191 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/csu5-assembly.docx (python-docx, heading, a note and Word-numbered paragraphs, no times)
and docs/pph9-routing.xlsx (openpyxl, a title line and a routing table with op codes 10-80, times in s).
The Markdown table (gfj3) and the numbered plain text (swu6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CSU5_PARAS = [
    "Mount sensor base: clamp the sensor base in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 sensor base p7160 (base).",
    "Insert spring plungers: press the three spring plungers into the base pockets. Tool: arbor press. "
    "Part: 3 spring plungers p7161. After: 1.",
    "Place switch board: lay the switch board on the base standoffs. Tool: ESD tweezers. "
    "Part: 1 switch board p7162. After: 1.",
    "Solder cable: solder the M8 connector cable to the switch board pads. Tool: soldering iron. "
    "Part: 1 M8 connector cable p7163. After: 3.",
    "Fit breakaway plate: set the breakaway plate on the spring plungers and tighten the three shoulder screws. "
    "Tool: torque driver. Part: 1 breakaway plate p7164, 3 shoulder screws p7165. After: 2, 4.",
    "Adjust trigger force: turn the adjusting ring until the plate trips at the set force. Tool: force gauge. "
    "After: 5.",
    "Trip test: tilt the breakaway plate until the switch opens and check the output signal. "
    "Tool: signal tester. After: 6.",
]

PPH9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load housing", "Place the piston housing in the housing nest, bore up.", "housing nest",
     "1 piston housing p7150 (base)", 15, ""),
    (20, "Fit piston seal", "Stretch the piston seal over the seal cone onto the piston.", "seal cone",
     "1 piston p7151; 1 piston seal p7152", 35, "10"),
    (30, "Insert piston rod", "Screw the piston rod into the piston and push the assembly into the bore.",
     "arbor press", "1 piston rod p7153", 40, "20"),
    (40, "Press rod bushing", "Press the rod guide bushing into the end cap.", "arbor press",
     "1 end cap p7154; 1 rod bushing p7155", 30, "10"),
    (50, "Fit O-rings", "Place the two O-rings in the end cap grooves.", "O-ring pick",
     "2 O-rings p7156", 20, "40"),
    (60, "Mount end cap", "Slide the end cap over the piston rod and tighten the four socket screws.",
     "torque driver", "4 M4 socket screws p7145", 45, "30; 50"),
    (70, "Screw in air fittings", "Screw the two push-in air fittings into the ports.", "open-end wrench",
     "2 push-in air fittings p7157", 25, "60"),
    (80, "Leak test", "Pressurise both chambers to 6 bar and check the pressure decay.", "leak tester",
     "", 90, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Collision sensor unit CSU5 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear an ESD wrist strap at this station.")
    for text in CSU5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind191"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: pneumatic piston housing PPH9"])
    ws.append([])
    for row in PPH9_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "csu5-assembly.docx")
    make_xlsx(DOCS / "pph9-routing.xlsx")
