"""Generate the Word and Excel documents of the blind528 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cph2-assembly.docx (python-docx: heading, a Note paragraph, numbered paragraphs with
Tool / Part / After, no times) and docs/cpc1-routing.xlsx (openpyxl: a title row, a header row and
one row per operation, op codes 10-70, times in seconds). The Markdown table (mcm4) and the numbered
plain-text instruction (msr9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CPH2_PARAS = [
    "Clamp cylinder body: clamp the master cylinder body in the perch fixture. Tool: perch fixture. "
    "Part: 1 master cylinder body p14154 (base).",
    "Insert piston assembly: push the piston with its cup seals into the cylinder bore. Tool: piston installer. "
    "Part: 1 piston assembly p14155. After: 1.",
    "Set circlip: snap the circlip into the bore groove so it holds the piston. Tool: circlip pliers. "
    "Part: 1 circlip p14156. After: 2.",
    "Press pivot bushing: press the pivot bushing into the lever bore of the perch. Tool: arbor press. "
    "Part: 1 pivot bushing p14148. After: 1.",
    "Mount lever blade: set the clutch lever in the perch and drive the pivot bolt through. Tool: pin punch. "
    "Part: 1 clutch lever p14149, 1 pivot bolt p14150. After: 3, 4.",
    "Fit bar clamp: fit the clamp cap over the bar and tighten the two clamp screws crosswise. Tool: torque wrench. "
    "Part: 1 clamp cap p14153, 2 M6 clamp screws p14145. After: 5.",
    "Fill and bleed: fill the reservoir with mineral oil, pull the air out at the bleed port, then close the "
    "reservoir cap with its screws. Tool: vacuum bleeder. Part: 1 reservoir cap p14157, 2 cap screws p14158. After: 6.",
]

CPC1_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load perch body", "Place the perch body in the perch fixture.", "perch fixture",
     "1 perch body p14147 (base)", 15, ""),
    (20, "Press pivot bushing", "Press the pivot bushing into the lever bore.", "arbor press",
     "1 pivot bushing p14148", 30, "10"),
    (30, "Fit clutch lever", "Set the clutch lever in the perch and push the pivot bolt through.", "pin punch",
     "1 clutch lever p14149; 1 pivot bolt p14150", 45, "20"),
    (40, "Screw in cable adjuster", "Screw the cable adjuster barrel into the perch boss.", "adjuster spanner",
     "1 cable adjuster p14151", 25, "10"),
    (50, "Fit clutch switch", "Clip the clutch switch into the perch slot and plug in its lead.", "connector pliers",
     "1 clutch switch p14152", 35, "30; 40"),
    (60, "Mount clamp cap", "Fit the clamp cap over the bar and tighten the two clamp screws crosswise.", "torque wrench",
     "1 clamp cap p14153; 2 M6 clamp screws p14145", 50, "50"),
    (70, "Check lever free play", "Measure the free play at the lever tip.", "feeler gauge", "", 30, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Hydraulic clutch perch CPH2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep mineral oil off the painted perch surfaces.")
    for text in CPH2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind528"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: cable clutch perch CPC1"])
    for row in CPC1_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "cph2-assembly.docx")
    make_xlsx(DOCS / "cpc1-routing.xlsx")
