"""Generate the Excel and Word documents of the blind327 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cmc3-routing.xlsx (openpyxl: a title row, a blank row, then a step table with op
codes 10-90, times in seconds as numbers, preceding ops) and docs/acl6-work-instruction.docx
(python-docx: heading, a note paragraph, and a step table with times in minutes).
The Markdown table (clv8) and the numbered plain-text steps (rmc9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CMC3_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
CMC3_ROWS = [
    (10, "Clamp cylinder body", "Clamp the master cylinder body in the soft-jaw vice.", "soft-jaw vice",
     "1 master cylinder body p10808 (base)", 20, ""),
    (20, "Lubricate bore", "Brush assembly paste thinly over the cylinder bore.", "bore brush", "", 15, "10"),
    (30, "Fit cup seal", "Roll the primary cup seal onto the piston over the seal cone.", "seal cone",
     "1 primary cup seal p10809; 1 piston p10810", 50, "10"),
    (40, "Insert piston", "Drop the return spring into the bore and push the piston in after it.", "piston pusher",
     "1 return spring p10811", 35, "20; 30"),
    (50, "Fit circlip", "Hold the piston down and snap the circlip into its groove.", "circlip pliers",
     "1 circlip p10812", 25, "40"),
    (60, "Fit dust boot", "Pull the dust boot over the piston end and into the body lip.", "boot pick",
     "1 dust boot p10806", 15, "50"),
    (70, "Install banjo bolt", "Fit the banjo bolt with a copper washer each side and tighten it.", "torque wrench",
     "1 banjo bolt p10813; 2 copper washers p10814", 40, "60"),
    (80, "Vacuum leak test", "Pull a vacuum on the outlet and watch the gauge for decay.", "vacuum leak tester",
     "", 90, "70"),
    (90, "Fit reservoir cap", "Fill the reservoir and screw on the reservoir cap.", "cap key",
     "1 reservoir cap p10815", 20, "80"),
]

ACL6_HEADER = ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "Predecessors")
ACL6_ROWS = [
    ("1", "Clamp lever blade", "Clamp the adjustable lever blade in the lever fixture.", "lever fixture",
     "1 adjustable lever blade p10807 (base)", "0.5", ""),
    ("2", "Press pivot bushing", "Press the pivot bushing into the blade eye.", "bushing press",
     "1 pivot bushing p10802", "1", "1"),
    ("3", "Fit span adjuster", "Insert the span adjuster dial with its detent spring into the blade.",
     "needle-nose pliers", "1 span adjuster dial p10819", "1.5", "1"),
    ("4", "Mount blade on perch", "Set the blade into the lever perch and tap the pivot bolt through.",
     "soft-face mallet", "1 lever perch p10800; 1 pivot bolt p10803", "1", "2; 3"),
    ("5", "Tighten pivot nut", "Run the M6 lock nut onto the pivot bolt and tighten it to torque.", "torque wrench",
     "1 M6 lock nut p10804", "0.5", "4"),
    ("6", "Span adjustment check", "Turn the dial through all positions and check the lever gap at each detent.",
     "span gauge", "", "2", "5"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "CMC3"
    ws.append(["Clutch master cylinder CMC3 — routing sheet"])
    ws.append([])
    ws.append(list(CMC3_HEADER))
    for row in CMC3_ROWS:
        ws.append([None if v == "" else v for v in row])
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Adjustable clutch lever ACL6 — work instruction", level=1)
    doc.add_paragraph("Note: check the span adjuster dial for burrs before assembly.")
    table = doc.add_table(rows=1, cols=len(ACL6_HEADER))
    table.style = "Table Grid"
    for cell, text in zip(table.rows[0].cells, ACL6_HEADER):
        cell.text = text
    for row in ACL6_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind327"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cmc3-routing.xlsx")
    make_docx(DOCS / "acl6-work-instruction.docx")
