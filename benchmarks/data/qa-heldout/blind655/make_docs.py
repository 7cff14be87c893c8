"""Generate the Word and Excel documents of the blind655 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hbf6-assembly.docx (python-docx: heading, a note, numbered work-instruction
paragraphs with After references, no times) and docs/alr2-routing.xlsx (openpyxl: title lines
above a step table with op codes, times in seconds, no predecessor column: document order).
The Markdown routing (hbk4) and the numbered plain-text instruction (rlx9) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HBF6_PARAS = [
    "Clamp carbon shell: lay the carbon highback shell in the highback nest and close the clamp. "
    "Tool: highback nest. Part: 1 carbon highback shell p16270 (base).",
    "Press heel bushings: press both heel bushings into the heel-loop holes. Tool: bushing press. "
    "Part: 2 heel bushings p16262. After: 1.",
    "Mount rotation disc: fit the rotation disc to the upper shell and drive in the two screws. "
    "Tool: hex driver. Part: 1 rotation disc p16271, 2 M6 screws p16260. After: 1.",
    "Fit lean lock lever: set the lean lock lever on the rotation disc and drive the spring pin through its hinge. "
    "Tool: pin punch. Part: 1 lean lock lever p16272, 1 spring pin p16273. After: 3.",
    "Thread heel cable: run the heel cable from the lever down through both bushings and crimp its ferrule. "
    "Tool: cable crimper. Part: 1 heel cable p16274. After: 2, 4.",
    "Apply calf pad: roll the calf pad onto the inside of the shell. Tool: press roller. "
    "Part: 1 calf pad p16266. After: 5.",
    "Flex test: cycle the highback in the flex tester and check that the lean lock holds. "
    "Tool: flex tester. After: 6.",
]

ALR2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)"),
    (10, "Load ladder strip", "Place the long ladder strip in the ladder jig, teeth up.", "ladder jig",
     "1 long ladder strip p16278 (base)", 20),
    (20, "Rivet ladder cap", "Set the ladder cap on the strip tip and close the two rivets.", "rivet press",
     "1 ladder cap p16276; 2 rivets p16267", 30),
    (30, "Press on grip tab", "Press the rubber grip tab over the capped tip.", "arbor press",
     "1 rubber grip tab p16279", 40),
    (40, "Fasten strap connector", "Screw the strap connector to the flat end of the strip.", "hex driver",
     "1 strap connector p16277; 1 M6 screw p16260", 45),
    (50, "Apply size label", "Stick the size label on the smooth side of the strip.", "label applicator",
     "1 size label p16268", 25),
    (60, "Pull test", "Clamp the ladder and pull it to the test load.", "pull tester", "", 60),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Carbon splitboard highback HBF6 — assembly instruction", level=1)
    doc.add_paragraph("Note: carbon dust — wear gloves when handling the shell edges.")
    for text in HBF6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind655"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: ankle ratchet ladder ALR2"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Line 3, strap cell. Steps run in the order listed."
    for i, row in enumerate(ALR2_ROWS, start=4):
        for j, value in enumerate(row, start=1):
            cell = ws.cell(row=i, column=j, value=value)
            if i == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEF", (6, 24, 56, 18, 40, 10)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hbf6-assembly.docx")
    make_xlsx(DOCS / "alr2-routing.xlsx")
