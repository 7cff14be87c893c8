"""Generate the Excel document of the blind76 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fcc3-cartridge.xlsx (openpyxl, a title row, a blank row and a step table, times in minutes).
The Markdown table (tmv4), the CSV routing sheet (shd8) and the numbered text (tfv2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FCC3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Place cartridge housing", "Set the cartridge housing in the holder", "cartridge holder",
     "1 cartridge housing p7131 (base)", 0.5, None),
    (2, "Insert spindle", "Push the brass spindle with its O-ring up through the housing", "spindle press",
     "1 spindle p7132; 1 spindle O-ring p7133", 1, "1"),
    (3, "Stack ceramic discs", "Stack the moving and the fixed ceramic disc on the spindle drive", "element tweezers",
     "2 ceramic discs p7134", 1.5, "2"),
    (4, "Fit base seal", "Press the rubber base seal into the bottom groove", "O-ring pick",
     "1 base seal p7135", 0.5, "1"),
    (5, "Close cartridge base", "Snap the cartridge base on over the discs and the seal", "snap fixture",
     "1 cartridge base p7136", 0.5, "3; 4"),
    (6, "Torque test", "Turn the spindle through its stroke and measure the turning torque", "torque gauge",
     None, 2, "5"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "FCC3"
    ws.append(["Faucet ceramic cartridge FCC3"])
    ws.append([])
    for row in FCC3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "fcc3-cartridge.xlsx")
