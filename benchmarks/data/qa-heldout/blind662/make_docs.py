"""Generate the Excel workbook of the blind662 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rtc8-routing.xlsx (openpyxl: a title line, then a step table with an After column,
times in seconds). The Markdown table (hbd4) and the numbered plain text (rtc3) in docs/ are
written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RTC8_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Load clip body", "Set the clip body in the clip nest", "clip nest", "1 clip body p16387 (base)", 15, None),
    (2, "Insert tube grip", "Push the rubber tube grip into the clip jaw", "micro tweezers",
     "1 tube grip p16388", 30, "1"),
    (3, "Press retaining pin", "Press the retaining pin across the jaw", "pin press", "1 retaining pin p16389", 25, "2"),
    (4, "Fit leaf springs", "Slide both leaf springs under the clip latch seat", "spring loader",
     "2 leaf springs p16390", 45, "1"),
    (5, "Dose adhesive", "Dose two adhesive dots on the latch seat", "glue dispenser", "2 adhesive dots p16385", 20, "4"),
    (6, "Close latch", "Snap the latch over the springs and the pin", "snap fixture", "1 latch p16391", 35, "3; 5"),
    (7, "Laser mark", "Laser mark the lot number on the side of the clip", "laser marker", None, 50, "6"),
    (8, "Pull test", "Clamp a test tube in the clip and pull it with the force gauge", "force gauge", None, 60, "7"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "RTC8"
    ws.append(["Routing sheet: receiver tube clip RTC8"])
    ws.append([])
    for row in RTC8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "rtc8-routing.xlsx")
