"""Generate the Excel and PDF documents of the blind638 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pfl4-routing.xlsx (openpyxl: a title line, then a routing table with op codes 10-80,
times in seconds as numbers) and docs/pbf3-work-instruction.pdf (fpdf2: a heading and a ruled step
table, times in minutes). The Markdown table (krp6) and the numbered plain text (trp2) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PFL4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load ferrule sleeve", "Place the ferrule sleeve in the V-block nest, lugs up.", "V-block nest",
     "1 ferrule sleeve p15990 (base)", 15, None),
    (20, "Bond shaft insert", "Coat the shaft insert with epoxy and push it into the sleeve to the stop.",
     "epoxy dispenser", "1 shaft insert p15993; 1 two-part epoxy p15994", 50, 10),
    (30, "Cure epoxy", "Cure the bonded sleeve in the curing oven.", "curing oven", None, 240, 20),
    (40, "Insert cam pin", "Set the lever cam between the lugs and press the cam pin through.", "arbor press",
     "1 lever cam p15991; 1 cam pin p15992", 35, 10),
    (50, "Set tension screw", "Screw the lock screw into the lever cam and set the clamping tension.",
     "torque driver", "1 M4 lock screw p15985", 40, 40),
    (60, "Fit seal ring", "Roll the seal O-ring into the groove at the open end of the sleeve.", "O-ring cone",
     "1 seal O-ring p15995", 20, "30; 50"),
    (70, "Pull-out test", "Close the lever on a test shaft and measure the pull-out force.", "pull tester",
     None, 60, 60),
    (80, "Laser mark", "Mark the lot number on the sleeve.", "laser marker", None, 25, 70),
]

PBF3_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp ferrule body", "Clamp the ferrule body in the V-block nest", "V-block nest",
     "1 ferrule body p15999 (base)", "0.5", ""),
    ("2", "Bond shaft insert", "Coat the shaft insert with epoxy and push it into the body", "epoxy dispenser",
     "1 shaft insert p15993; 1 two-part epoxy p15994", "1", "1"),
    ("3", "Insert button spring", "Drop the button spring into the button bore", "spring tweezers",
     "1 button spring p15998", "0.5", "1"),
    ("4", "Fit push button", "Push the button into the bore over the spring until it clicks", "button press",
     "1 push button p15987", "1", "3"),
    ("5", "Fit seal ring", "Roll the seal O-ring into the groove of the body", "O-ring cone",
     "1 seal O-ring p15995", "0.5", "2; 4"),
    ("6", "Pull-out test", "Lock the ferrule on a test shaft and measure the pull-out force", "pull tester",
     "", "1.5", "5"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "PFL4 routing"
    ws.append(["Lever-lock paddle ferrule PFL4"])
    ws.append([])
    for row in PFL4_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: push-button paddle ferrule PBF3", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 80, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in PBF3_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "pfl4-routing.xlsx")
    make_pdf(DOCS / "pbf3-work-instruction.pdf")
