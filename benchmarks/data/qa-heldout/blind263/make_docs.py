"""Generate the Excel routing of the blind263 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lrh6-routing.xlsx (openpyxl, one sheet, title row, header row, op codes 10-80, times in seconds).
The Markdown table (slk4) and the numbered text (rsl7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LRH6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load base ring", "Put the cast base ring on the assembly nest.", "assembly nest",
     "1 base ring p5289 (base)", 20, ""),
    (20, "Fit LED module", "Fasten the LED module on the carrier plate with two screws.", "torque driver",
     "1 LED module p5290; 2 M4 screws p5283", 55, "10"),
    (30, "Seat reflector", "Set the reflector cone over the LED module and align it.", "reflector gauge",
     "1 reflector cone p5291", 35, "20"),
    (40, "Mount driver", "Clip the LED driver into the base ring.", "clip pliers",
     "1 LED driver p5285", 45, "10"),
    (50, "Connect wiring", "Plug the driver lead into the LED module.", "connector pliers",
     "1 driver lead p5292", 30, "30; 40"),
    (60, "Fit globe", "Roll the silicone gasket onto the ring and lower the polycarbonate globe onto it.",
     "gasket roller", "1 polycarbonate globe p5293; 1 silicone gasket p5287", 60, "50"),
    (70, "Tighten clamp ring", "Close the clamp ring around the globe foot and tighten the clamp screw.",
     "torque driver", "1 clamp ring p5294", 25, "60"),
    (80, "Light test", "Switch the head on and measure the luminous flux.", "photometer", "", 90, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing LRH6 - post-top lantern head"])
    ws.append([])
    for row in LRH6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "lrh6-routing.xlsx")
