"""Generate the Excel workbook of the blind257 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/kpd7-routing.xlsx (openpyxl, one sheet with a title row and a step table, times in seconds).
The Markdown table (lcy4) and the numbered plain text (ecy2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KPD7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load front bezel", "Lay the front bezel face down in the keypad nest", "keypad nest",
     "1 front bezel p4868 (base)", 15, ""),
    (20, "Insert key mat", "Press the silicone key mat into the bezel openings", "mat press",
     "1 silicone key mat p4869", 30, "10"),
    (30, "Place backlight film", "Lay the backlight film over the key mat", "ESD tweezers",
     "1 backlight film p4870", 25, "20"),
    (40, "Fit NFC antenna", "Stick the NFC antenna coil into the bezel recess", "ESD tweezers",
     "1 NFC antenna p4871", 35, "10"),
    (50, "Mount keypad PCB", "Place the keypad PCB on the bosses and drive in the four screws", "torque driver",
     "1 keypad PCB p4872; 4 M2 screws p4867", 60, "30; 40"),
    (60, "Apply rear gasket", "Lay the rear gasket into the groove of the bezel", "gasket applicator",
     "1 rear gasket p4873", 40, "50"),
    (70, "Snap back cover", "Snap the back cover onto the bezel", "snap fixture",
     "1 back cover p4874", 20, "60"),
    (80, "Keypad test", "Press every key and read a test card on the NFC field", "keypad tester", "", 50, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: smart keypad KPD7"])
    ws.append([])
    for row in KPD7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "kpd7-routing.xlsx")
