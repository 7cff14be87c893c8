"""Generate the Excel and Word documents of the blind174 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/psv3-routing.xlsx (openpyxl: a title row, then a step table with op codes 10-80, times in
seconds, a Predecessors column) and docs/stb2-work-instruction.docx (python-docx: heading, a note,
numbered paragraphs with After fields, no times).
The Markdown table (chf6) and the numbered text (tah5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PSV3_ROWS = [
    ("Op", "Operation", "Description", "Tools", "Parts", "Time (s)", "Predecessors"),
    (10, "Load valve body", "Clamp the brass valve body in the valve fixture, outlet port up", "valve fixture",
     "1 brass valve body p8888 (base)", 30, ""),
    (20, "Insert ball and seats", "Press both ball seats into the body and set the valve ball between them",
     "seat press", "1 valve ball p8889; 2 ball seats p8890", 45, "10"),
    (30, "Fit stem O-rings", "Roll the two O-rings onto the valve stem", "O-ring tool",
     "2 EPDM O-rings p8880; 1 valve stem p8891", 40, "10"),
    (40, "Install stem", "Insert the stem into the body, engage the ball slot and tighten the gland nut",
     "torque wrench", "", 55, "20, 30"),
    (50, "Screw in check valve", "Screw the check valve insert into the outlet port", "torque wrench",
     "1 check valve insert p8892", 60, "10"),
    (60, "Mount lever handle", "Put the lever handle on the stem and fix it with two screws", "Torx screwdriver",
     "1 lever handle p8893; 2 M5 screws p8881", 35, "40"),
    (70, "Tape outlet thread", "Wrap the outlet thread with PTFE tape", "tape dispenser",
     "1 PTFE thread tape p8882", 20, "50"),
    (80, "Leak test", "Test the valve at 6 bar in the open and the closed position", "pressure test rig",
     "", 90, "60, 70"),
]

STB2_PARAS = [
    "Prepare housing: set the sensor terminal box housing in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 terminal box housing p8898 (base).",
    "Screw in cable glands: screw both cable glands into the housing entries. Tool: open-end wrench. "
    "Part: 2 cable glands p8899. After: 1.",
    "Fasten housing to bracket: fasten the housing to the collector bracket. Tool: Torx screwdriver. "
    "Part: 2 M5 screws p8881. After: 1.",
    "Connect sensor leads: lead the sensor cable through a gland and clamp the leads in the terminal block. "
    "Tool: terminal screwdriver. After: 2.",
    "Insert lid O-ring: press the O-ring into the lid groove. Tool: O-ring tool. Part: 1 EPDM O-ring p8880. After: 1.",
    "Close lid: put the lid on and tighten the lid screws crosswise. Tool: Torx screwdriver. "
    "Part: 4 M5 screws p8881. After: 3, 4, 5.",
    "Insulation test: test the insulation between the terminals and the housing. Tool: insulation tester. After: 6.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "PSV3"
    ws["A1"] = "Pump station valve PSV3"
    ws["A1"].font = Font(bold=True, size=13)
    for r, row in enumerate(PSV3_ROWS, start=3):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value if value != "" else None)
            if r == 3:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 70, 20, 44, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Sensor terminal box STB2 — work instruction", level=1)
    doc.add_paragraph("Note: keep the controller supply switched off while wiring.")
    for text in STB2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind174"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "psv3-routing.xlsx")
    make_docx(DOCS / "stb2-work-instruction.docx")
