"""Generate the Excel and Word documents of the blind608 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tth2-routing.xlsx (openpyxl: a title row, a note row, then a step table with op codes
10-80, times in seconds, preceding ops) and docs/cdb9-assembly.docx (python-docx: heading, a note,
numbered "List Number" paragraphs with Tool/Part/After fields and no times).
The Markdown table (edm4) and the prose instruction (gth6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TTH2_HEADER = ["Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"]
TTH2_ROWS = [
    [10, "Load lower shell", "Place the lower housing shell in the housing nest.", "housing nest",
     "1 lower housing shell p15487 (base)", 15, ""],
    [20, "Solder sensor board", "Solder the hall sensor board to the cable leads.", "soldering iron",
     "1 hall sensor board p15488", 60, "10"],
    [30, "Fit cable gland", "Push the cable gland into the shell exit and route the cable through it.",
     "gland pliers", "1 cable gland p15493", 25, "20"],
    [40, "Insert magnet", "Press the magnet into the pocket of the thumb lever.", "magnet inserter",
     "1 magnet p15491", 20, "10"],
    [50, "Hook torsion spring", "Set the torsion spring on the lever pivot and hook its leg behind the stop.",
     "spring hook", "1 torsion spring p15490", 35, "40"],
    [60, "Mount thumb lever", "Place the thumb lever with its spring on the pivot boss above the sensor.",
     "lever fixture", "1 thumb lever p15489", 30, "30, 50"],
    [70, "Screw housing cover", "Fit the housing cover and drive in the four screws.", "torque driver",
     "1 housing cover p15492; 4 M3 screws p15480", 45, "60"],
    [80, "Signal test", "Sweep the lever end to end and record the hall output voltage.", "throttle tester",
     "", 55, "70"],
]

CDB9_PARAS = [
    "Clamp bracket arm: clamp the bracket arm in the mount fixture, stem side up. Tool: mount fixture. "
    "Part: 1 bracket arm p15498 (base).",
    "Fit rubber shims: lay the two rubber shims into the stem saddle of the arm. Tool: shim roller. "
    "Part: 2 rubber shims p15482. After: 1.",
    "Mount quick-release plate: set the quick-release plate on the arm head and drive in the two screws. "
    "Tool: torque driver. Part: 1 quick-release plate p15499, 2 M3 screws p15480. After: 1.",
    "Grease plate rails: brush a thin film of grease on both rails of the quick-release plate. "
    "Tool: grease brush. After: 3.",
    "Tighten stem bolts: set the bracket on the stem top cap and tighten the two stem bolts. "
    "Tool: torque wrench. After: 2, 4.",
    "Release test: click a dummy display into the plate and out again five times. Tool: release gauge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "TTH2"
    ws.append(["Routing sheet: e-bike thumb throttle housing TTH2"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append(["Line T1, revision C. ESD-protected area."])
    ws.append([])
    ws.append(TTH2_HEADER)
    for c in ws[4]:
        c.font = Font(bold=True)
    for row in TTH2_ROWS:
        ws.append(row)
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("E-bike stem display bracket CDB9 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the quick-release plate for burrs before use.")
    for text in CDB9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind608"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tth2-routing.xlsx")
    make_docx(DOCS / "cdb9-assembly.docx")
