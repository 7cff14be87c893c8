"""Generate the Excel document of the blind524 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bsx2-routing.xlsx (openpyxl: a title row, a note row, then a step table with times in
seconds and no predecessor column, so the steps follow document order).
The Markdown table (tmx4) and the numbered plain text (ltn6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BSX2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)"),
    (10, "Clamp saddle blank", "Clamp the brass saddle blank in the saddle vise", "saddle vise",
     "1 saddle blank p14091 (base)", 15),
    (20, "File string slot", "File the string slot to the marked depth", "slot file", "", 50),
    (30, "Insert intonation screw", "Put the spring on the intonation screw and thread the screw through the saddle",
     "hex key", "1 intonation screw p14092; 1 intonation spring p14093", 30),
    (40, "Fit height screws", "Turn the two height screws into the saddle feet", "hex key",
     "2 height screws p14094", 25),
    (50, "Press roller", "Press the roller axle through the saddle ears with the roller between them", "arbor press",
     "1 saddle roller p14095; 1 roller axle p14096", 40),
    (60, "Polish saddle", "Polish the top face and the roller on the buffing wheel", "buffing wheel", "", 35),
    (70, "Check saddle height", "Measure the saddle height at the roller with the height gauge", "height gauge", "", 20),
    (80, "Bag saddle", "Put the saddle in a poly bag and seal it", "bag sealer", "1 poly bag p14097", 10),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Roller saddle BSX2 — routing sheet"])
    ws.append(["Stainless roller, brass body. Rev. 2"])
    ws.append([])
    for row in BSX2_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEF", (6, 24, 60, 18, 48, 10)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bsx2-routing.xlsx")
