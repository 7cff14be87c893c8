"""Generate the Excel workbook of the blind658 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/acp7-routing.xlsx (openpyxl): one sheet with a title row, a note row and a routing
table with op codes 10-80, times in seconds and a "Preceding ops" column.
The Markdown table (bmt4) and the prose text (wtm3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ACP7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load cap shell", "Place the antenna cap shell in the nest, bore upward.", "cap nest",
     "1 cap shell p16330 (base)", 15, None),
    (20, "Insert antenna whip", "Push the antenna whip into the shell bore.", "whip insertion tool",
     "1 antenna whip p16331", 35, "10"),
    (30, "Solder feed wire", "Solder the feed wire to the foot of the whip.", "soldering iron",
     "1 feed wire p16332", 60, "20"),
    (40, "Press seal ring", "Press the O-ring seal into the groove of the shell.", "arbor press",
     "1 O-ring seal p16333", 25, "10"),
    (50, "Fit end cap", "Put the end cap on and drive in the two screws.", "torque screwdriver",
     "1 end cap p16334; 2 M3 screws p16323", 40, "30; 40"),
    (60, "Fill cable exit", "Fill the cable exit with potting compound and let it gel.", "dispensing gun",
     "1 potting compound p16335", 45, "50"),
    (70, "Apply ID label", "Print the ID label and stick it on the cap.", "label printer",
     "1 ID label p16336", 10, "60"),
    (80, "RF check", "Measure the return loss of the antenna at the feed wire.", "network analyser",
     None, 90, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "ACP7"
    ws.append(["Routing sheet: antenna cap ACP7"])
    ws.append(["Note: handle the whip by its foot only."])
    ws.append([])
    for row in ACP7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "acp7-routing.xlsx")
