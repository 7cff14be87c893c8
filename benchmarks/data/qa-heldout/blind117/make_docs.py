"""Generate the Excel workbook of the blind117 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/vam7-routing.xlsx (openpyxl, a title line above a step table with op codes 10-90,
times in seconds, Preceding ops column). The Markdown table (frh4) and the numbered plain-text
instruction (dtm5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

VAM7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Place base plate", "Put the cast base plate in the base fixture.", "base fixture",
     "1 base plate p1720 (base)", 15, ""),
    (20, "Press pivot bushings", "Press both pivot bushings into the knuckle bores.", "arbor press",
     "2 pivot bushings p1721", 40, "10"),
    (30, "Fit ratchet disc", "Set the ratchet disc on the knuckle, teeth up.", "ratchet jig",
     "1 ratchet disc p1722", 30, "10"),
    (40, "Insert pivot bolt", "Pass the pivot bolt through the knuckle and run on the lock nut.", "torque driver",
     "1 pivot bolt p1723; 1 nyloc lock nut p1724", 45, "20; 30"),
    (50, "Mount upper arm", "Hang the upper arm on the pivot bolt and swing it upright.", "arm fixture",
     "1 upper arm p1725", 25, "40"),
    (60, "Fit cable grommet", "Push the cable grommet into the slot in the base plate.", "grommet pliers",
     "1 cable grommet p1726", 20, "10"),
    (70, "Screw ferrule adapter", "Put the ferrule adapter on the arm top and drive in the four screws.",
     "torque driver", "1 ferrule adapter p1727; 4 M4 stainless screws p1716", 55, "50; 60"),
    (80, "Apply sealant", "Run a bead of marine sealant round the base plate foot.", "sealant gun",
     "1 marine sealant p1730", 35, "70"),
    (90, "Final inspection", "Check the arm locks in every ratchet position and the thread takes the antenna.",
     "go/no-go gauge", "", 30, "80"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "VHF antenna mount VAM7"
    ws["A2"] = "Ratchet mount, 1in-14 UNS thread. Issue 3."
    for i, row in enumerate(VAM7_ROWS):
        for j, cell in enumerate(row):
            ws.cell(row=4 + i, column=1 + j, value=cell)
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "vam7-routing.xlsx")
