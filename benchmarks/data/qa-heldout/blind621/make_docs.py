"""Generate the Excel and Word documents of the blind621 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/kpr7-routing.xlsx (openpyxl, a title row, a blank row, then a routing sheet with op codes
10-80, times in seconds, preceding ops) and docs/scp6-assembly.docx (python-docx, heading and a step
table, times in minutes). The Markdown table (tfl4) and the numbered text (sfl3) are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KPR7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load coupler body", "Place the coupler body in the coupler nest, probe side up.", "coupler nest",
     "1 coupler body p15710 (base)", 15, ""),
    (20, "Insert probe stem", "Press the probe stem into the coupler body.", "probe press",
     "1 probe stem p15711", 30, "10"),
    (30, "Fit probe O-rings", "Roll the three O-rings onto the probe stem.", "O-ring pick",
     "3 EPDM O-rings p15700", 40, "20"),
    (40, "Set check valve", "Drop the check ball into the gas port and set the check spring on it.", "ball setter",
     "1 check ball p15712; 1 check spring p15713", 25, "10"),
    (50, "Screw beer outlet", "Screw the beer outlet fitting with its shank washer into the side port.", "torque wrench",
     "1 beer outlet fitting p15716; 1 shank washer p15701", 35, "40"),
    (60, "Mount coupler handle", "Fit the coupler handle on the cam and press in its pin.", "pin press",
     "1 coupler handle p15714", 45, "30; 50"),
    (70, "Fit relief valve", "Screw the pressure relief valve into the top of the body.", "torque wrench",
     "1 pressure relief valve p15715", 20, "60"),
    (80, "Leak test", "Engage the coupler on a test spear and hold 3 bar for the leak check.", "leak test bench",
     "", 90, "70"),
]

SCP6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp sankey body", "Clamp the sankey coupler body in the coupler nest.", "coupler nest",
     "1 sankey coupler body p15709 (base)", "0.5", ""),
    ("2", "Press probe stem", "Press the probe stem, with both O-rings on it, into the body.", "probe press",
     "1 probe stem p15711; 2 EPDM O-rings p15700", "1", "1"),
    ("3", "Set check valve", "Set the check ball and the check spring into the gas inlet.", "ball setter",
     "1 check ball p15712; 1 check spring p15713", "0.5", "1"),
    ("4", "Lock probe collar", "Turn the probe collar down and lock it against the body.", "collar wrench",
     "", "1.5", "2; 3"),
    ("5", "Leak test", "Engage on a test spear and check for gas and beer leaks at 3 bar.", "leak test bench",
     "", "2", "4"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "KPR7"
    ws.append(["Routing sheet: keg coupler probe KPR7"])
    ws.append([])
    for row in KPR7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Sankey coupler probe SCP6 — assembly instruction", level=1)
    doc.add_paragraph("Note: the probe stem and the check valve parts are the same as on the KPR7 line.")
    table = doc.add_table(rows=0, cols=len(SCP6_ROWS[0]))
    table.style = "Table Grid"
    for row in SCP6_ROWS:
        cells = table.add_row().cells
        for cell, text in zip(cells, row):
            cell.text = text
    doc.core_properties.author = "blind621"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "kpr7-routing.xlsx")
    make_docx(DOCS / "scp6-assembly.docx")
