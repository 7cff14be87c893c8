"""Generate the Excel workbook of the blind118 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/vmn6-routing.xlsx (openpyxl: a title row, a note row, then one step table with op codes
10-80, times in seconds, predecessors in an After column). The Markdown table (pft9) and the numbered
plain-text document (qev3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

VMN6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (10, "Load manifold base", "Place the anodised aluminium manifold base in the manifold fixture",
     "manifold fixture", "1 manifold base p1760 (base)", 35, ""),
    (20, "Press end plugs", "Press the two end plugs into the supply gallery bores",
     "arbor press", "2 end plugs p1761", 48, "10"),
    (30, "Lay valve gaskets", "Lay a valve gasket on each of the four valve stations",
     "gasket locating pins", "4 valve gaskets p1762", 60, "10"),
    (40, "Mount solenoid valves", "Set a solenoid valve on each gasket and fasten it with two M3 screws",
     "torque driver", "4 solenoid valves p1763; 8 M3 screws p1764", 140, "30"),
    (50, "Install push-in fittings", "Screw a push-in fitting into each of the eight work ports",
     "socket wrench", "8 push-in fittings p1765", 96, "20"),
    (60, "Mount silencers", "Screw the two silencers into the exhaust ports",
     "socket wrench", "2 silencers p1766", 30, "20"),
    (70, "Connect multipole plug", "Plug the multipole connector onto the valve coil pins and latch it",
     "connector pliers", "1 multipole connector p1767", 75, "40"),
    (80, "Leak test", "Pressurise the supply port to 8 bar and check every station for leakage",
     "leak tester", "", 120, "50, 60, 70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Valve manifold VMN6 - routing sheet"
    ws["A2"] = "4-station manifold, 24 V DC coils. Rev B."
    for i, row in enumerate(VMN6_ROWS, start=4):
        for j, value in enumerate(row, start=1):
            ws.cell(row=i, column=j, value=value)
    for col, width in zip("ABCDEFG", (6, 26, 70, 22, 44, 9, 12)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "vmn6-routing.xlsx")
