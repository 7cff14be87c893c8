"""Generate the Excel document of the blind57 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/srg5-routing.xlsx (openpyxl: title rows above an op-code routing table, times in seconds as numbers).
The Markdown table (sdc3) and the numbered plain-text instruction (spt7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SRG5_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load regulator body", "Place the regulator body in the body nest.", "body nest",
     "1 regulator body p5821 (base)", 15, ""),
    (20, "Insert diaphragm", "Lay the silicone diaphragm over the vacuum chamber.", "diaphragm tool",
     "1 silicone diaphragm p5822", 35, "10"),
    (30, "Fit bonnet", "Set the bonnet over the diaphragm and drive in the four screws.", "torque driver",
     "1 bonnet p5823; 4 M2 screws p5809", 50, "20"),
    (40, "Press vacuum gauge", "Press the vacuum gauge into the front port.", "arbor press",
     "1 vacuum gauge p5824", 30, "10"),
    (50, "Install control knob", "Push the control knob onto the adjuster stem and lock it with the set screw.",
     "hex key", "1 control knob p5825; 1 set screw p5826", 40, "30"),
    (60, "Fit overflow filter", "Insert the hydrophobic overflow filter into the inlet port.", "push tool",
     "1 overflow filter p5827", 25, "40"),
    (70, "Attach hose barb", "Wrap the hose barb thread with PTFE tape and screw it into the outlet.", "torque driver",
     "1 hose barb p5828; 1 PTFE tape p5829", 30, "50; 60"),
    (80, "Leak test", "Apply vacuum and check the leak rate on the tester.", "leak tester", "", 120, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Suction regulator SRG5 - routing sheet"
    ws["A2"] = "Wall-mount vacuum regulator, 0-200 mmHg. Rev C."
    for i, row in enumerate(SRG5_ROWS, start=4):
        for j, cell in enumerate(row, start=1):
            ws.cell(row=i, column=j, value=cell)
    wb.properties.creator = "blind57"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "srg5-routing.xlsx")
