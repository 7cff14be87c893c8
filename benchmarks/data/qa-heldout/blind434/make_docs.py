"""Generate the Excel and Word documents of the blind434 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ahp9-routing.xlsx (openpyxl: title row, note row, blank row, then a step table with
op codes 10-80, Time (s) and Predecessors by op code) and docs/nrv3-assembly.docx (python-docx:
heading, a note paragraph, numbered work-instruction paragraphs, no times).
The Markdown table (tpa7) and the numbered plain-text list (lvc2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

AHP9_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors")
AHP9_ROWS = [
    (10, "Mount pump housing", "Fix the pump housing on the assembly fixture, motor flange up.",
     "assembly fixture", "1 pump housing p12587 (base)", 25, ""),
    (20, "Bolt on air motor", "Set the air motor on the housing flange and tighten the four socket screws.",
     "torque wrench", "1 air motor p12588; 4 socket screws p12589", 90, "10"),
    (30, "Install air valve", "Screw the air control valve into the motor inlet.",
     "torque wrench", "1 air control valve p12590", 40, "20"),
    (40, "Insert plunger", "Fit the U-cup seal on the plunger and push it into the high-pressure bore.",
     "seal pick", "1 plunger p12591; 1 U-cup seal p12581", 55, "10"),
    (50, "Drop check ball", "Drop the steel check ball into the outlet port.",
     "magnetic pick-up", "1 steel ball p12583", 30, "40"),
    (60, "Connect linkage", "Couple the motor crank to the plunger with the linkage pin.",
     "pin punch", "1 linkage pin p12592", 45, "30, 50"),
    (70, "Fill reservoir", "Fill the reservoir with hydraulic oil up to the mark.",
     "oil filling station", "", 60, "60"),
    (80, "Function test", "Run the pump on 7 bar shop air and check the output pressure.",
     "air test bench", "", 120, "70"),
]

NRV3_PARAS = [
    "Clamp valve body: clamp the release valve body in the valve fixture. Tool: valve fixture. "
    "Part: 1 release valve body p12597 (base).",
    "Drop seat ball: drop the steel ball onto the valve seat. Tool: magnetic pick-up. "
    "Part: 1 steel ball p12583. After: 1.",
    "Fit screw O-ring: roll the O-ring onto the shank of the release screw. Tool: O-ring cone. "
    "Part: 1 release screw p12598, 1 O-ring p12584. After: 1.",
    "Drive release screw: turn the release screw into the body over the ball and torque it closed. "
    "Tool: torque wrench. After: 2, 3.",
    "Fit handle adapter: press the handle adapter onto the screw head. Tool: arbor press. "
    "Part: 1 handle adapter p12599. After: 4.",
    "Function check: open and close the screw on the leak test rig and check that the ram lowers. "
    "Tool: leak test rig. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Air-hydraulic jack pump AHP9 — routing sheet"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append(["Note: run the air motor only with the reservoir filled."])
    ws.append([])
    ws.append(list(AHP9_HEADER))
    for c in ws[4]:
        c.font = Font(bold=True)
    for row in AHP9_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 20, 44, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind434"
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Screw-type release valve NRV3 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the seat area free of swarf.")
    for text in NRV3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind434"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ahp9-routing.xlsx")
    make_docx(DOCS / "nrv3-assembly.docx")
