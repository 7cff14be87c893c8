"""Generate the Excel document of the blind111 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/wfp3-work-plan.xlsx (openpyxl: a title row, a product line and a step table, times in minutes).
The Markdown table (sbv4), the CSV routing sheet (tph8) and the numbered plain text (lhk2) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

WFP3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    (1, "Clamp pump body", "Clamp the pump body in the pump fixture", "pump fixture",
     "1 pump body p9861 (base)", 0.5, ""),
    (2, "Insert piston", "Grease the two piston O-rings and press the piston into the cylinder", "piston press",
     "1 piston p9862; 2 piston O-rings p9863", 1.5, "1"),
    (3, "Fit check valves", "Push the inlet and outlet check valves into their ports", "valve pliers",
     "2 check valves p9864", 1, "1"),
    (4, "Screw in filter cartridge", "Screw the ceramic filter cartridge into the pump body", "torque driver",
     "1 ceramic filter cartridge p9865", 2, "3"),
    (5, "Attach pump handle", "Set the pump handle on the piston rod and press in the handle pin", "pin press",
     "1 pump handle p9866; 1 handle pin p9867", 1, "2"),
    (6, "Connect hoses", "Push the intake and outlet hoses on the barbs and clamp them", "hose clamp pliers",
     "2 silicone hoses p9868", 1.5, "4; 5"),
    (7, "Fit carry strap", "Fix the carry strap to the body eyelet with the split ring", "ring pliers",
     "1 carry strap p9869; 1 split ring p9830", 0.5, "6"),
    (8, "Flow test", "Pump clean water for one minute and measure the flow rate", "flow test bench", "", 3, "7"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "WFP3"
    ws.append(["Water filter pump WFP3"])
    ws.append(["Backpacking water filter pump, revision 2"])
    ws.append([])
    for row in WFP3_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind111"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "wfp3-work-plan.xlsx")
