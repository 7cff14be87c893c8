"""Generate the Excel document of the blind266 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/nzh4-routing.xlsx (openpyxl, a title row and a step table, times in seconds, After column).
The Markdown table (hex3) and the numbered text (bwx2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

NZH4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Clamp heater block", "Clamp the aluminium heater block in the bench vise", "bench vise",
     "1 heater block p5748 (base)", 15, ""),
    (2, "Screw in heat break", "Thread the heat break into the top of the heater block", "torque wrench",
     "1 heat break p5749", 40, "1"),
    (3, "Insert heater cartridge", "Push the heater cartridge into its bore and tighten the clamp screw",
     "hex key 1.5 mm", "1 heater cartridge p5750; 1 M2 clamp screw p5751", 30, "1"),
    (4, "Fit thermistor", "Slide the thermistor into the sensor bore and secure it with the set screw",
     "hex key 1.5 mm", "1 thermistor p5752; 1 M3 set screw p5743", 35, "1"),
    (5, "Tighten nozzle", "Screw the brass nozzle into the block against the heat break", "torque wrench",
     "1 brass nozzle p5753", 50, "2"),
    (6, "Press heatsink", "Press the heatsink over the upper end of the heat break", "arbor press",
     "1 heatsink p5754", 45, "2"),
    (7, "Insert PTFE liner", "Cut the PTFE liner to length and push it down through the heatsink", "tube cutter",
     "1 PTFE liner p5756", 20, "6"),
    (8, "Fit silicone sock", "Pull the silicone sock over the heater block", "",
     "1 silicone sock p5755", 10, "3; 4; 5"),
    (9, "Heat-up test", "Heat to 250 C and compare the thermistor reading with the reference probe",
     "PID test controller", "", 120, "7; 8"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "NZH4"
    ws.append(["Routing sheet: all-metal hotend NZH4"])
    ws.append([])
    for row in NZH4_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "nzh4-routing.xlsx")
