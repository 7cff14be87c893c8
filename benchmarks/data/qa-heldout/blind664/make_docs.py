"""Generate the Excel and Word documents of the blind664 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hcb7-routing.xlsx (openpyxl: a title row, a note row, one step table with op codes
10-70, times in seconds, a Preceding ops column) and docs/cih3-assembly.docx (python-docx: a
heading and numbered work-instruction paragraphs with After fields, no times).
The Markdown table (aih5) and the prose plain-text instruction (shc4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HCB7_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
HCB7_ROWS = [
    (10, "Load bracket body", "Place the ABS bracket body in the bracket fixture, hinge post up.",
     "bracket fixture", "1 bracket body p16430 (base)", 15, None),
    (20, "Insert suction cups", "Push the two suction cups into the holes of the bracket back.",
     "arbor press", "2 suction cups p16431", 35, 10),
    (30, "Fit rubber liner", "Lay the rubber liner into the clamp jaw seat and roll it flat.",
     "liner roller", "1 rubber liner p16432", 20, 20),
    (40, "Press clamp spring", "Press the clamp spring onto the hinge post.",
     "spring pliers", "1 clamp spring p16433", 40, 10),
    (50, "Screw clamp jaw", "Set the clamp jaw on the hinge and drive in the screws.",
     "torque driver", "1 clamp jaw p16434; 2 self-tapping screws p16427", 50, "30; 40"),
    (60, "Apply warning label", "Stick the unplug-before-service label on the bracket back.",
     "label applicator", "1 warning label p16435", 10, 50),
    (70, "Grip test", "Close the jaw on a test heater tube and pull it with the gauge.",
     "push-pull gauge", "", 45, 60),
]

CIH3_PARAS = [
    "Load volute housing: place the volute housing in the housing nest. Tool: housing nest. "
    "Part: 1 volute housing p16436 (base).",
    "Press shaft bushing: press the ceramic bushing into the volute bore. Tool: arbor press. "
    "Part: 1 ceramic bushing p16421. After: 1.",
    "Fit volute O-ring: roll the O-ring into the groove on the volute rim. Tool: O-ring cone. "
    "Part: 1 volute O-ring p16437. After: 1.",
    "Mount impeller: put the ceramic shaft through the bushing and slide the impeller rotor onto it. "
    "Tool: impeller gauge. Part: 1 ceramic shaft p16422, 1 impeller rotor p16424. After: 2.",
    "Close volute cover: set the cover on the O-ring and tighten the cover screws crosswise. "
    "Tool: torque driver. Part: 1 volute cover p16438, 4 self-tapping screws p16427. After: 3, 4.",
    "Leak test: pressurise the closed housing with air and check that the pressure holds. "
    "Tool: leak tester. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "HCB7 routing"
    ws.append(["Routing sheet: heater clamp bracket HCB7"])
    ws.append(["Bracket line, bench 2. Check suction cups for cracks before use."])
    ws.append([])
    ws.append(list(HCB7_HEADER))
    for row in HCB7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 64, 20, 46, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Canister impeller housing CIH3 — assembly instruction", level=1)
    doc.add_paragraph("Note: wet the O-ring with clean water only, never with grease.")
    for text in CIH3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind664"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "hcb7-routing.xlsx")
    make_docx(DOCS / "cih3-assembly.docx")
