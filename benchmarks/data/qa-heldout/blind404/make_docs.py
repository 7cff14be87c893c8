"""Generate the Word and Excel documents of the blind404 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mcf9-routing.xlsx (openpyxl, one sheet, op codes 10-70, times in seconds) and
docs/pjb5-work-instruction.docx (python-docx, heading and a step table, times in minutes).
The Markdown table (sjb6) and the numbered text (mcm2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MCF9_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Strip cable", "Strip 7 mm of insulation from the PV cable end.", "cable stripper",
     "1 PV cable p12083 (base)", 15, ""),
    (20, "Crimp female contact", "Crimp the female contact socket on the bare conductor.", "MC4 crimping tool",
     "1 female contact p12087", 20, "10"),
    (30, "Insert female contact", "Push the crimped socket into the female insulator until it clicks.",
     "insertion pin", "1 female insulator p12088", 10, "20"),
    (40, "Thread nut and seal", "Slide the sealing nut and the cable seal over the cable jacket.",
     "seal expander", "1 sealing nut p12089; 1 cable seal p12090", 12, "10"),
    (50, "Tighten sealing nut", "Screw the sealing nut on the insulator and tighten it.", "MC4 spanner",
     "", 18, "30; 40"),
    (60, "Pull test", "Pull the cable with the test force and check the contact stays seated.", "pull tester",
     "", 25, "50"),
    (70, "Apply polarity label", "Stick the minus polarity label next to the nut.", "label printer",
     "1 polarity label p12091", 8, "60"),
]

PJB5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Mount back plate", "Clamp the back plate in the holding fixture", "holding fixture",
     "1 back plate p12095 (base)", "0.5", ""),
    ("2", "Press diode carrier", "Press the diode carrier with its two bypass diodes onto the plate", "arbor press",
     "1 diode carrier p12096; 2 bypass diodes p12081", "1", "1"),
    ("3", "Fit cable glands", "Screw the two cable glands into the plate", "gland spanner",
     "2 cable glands p12082", "1", "1"),
    ("4", "Weld ribbon tabs", "Weld the four ribbon tabs to the diode carrier pads", "resistance welder",
     "4 ribbon tabs p12097", "1.5", "2; 3"),
    ("5", "Pot with resin", "Fill the box with potting resin up to the mark", "glue dispenser",
     "1 potting resin p12098", "3", "4"),
    ("6", "Cure resin", "Leave the box in the curing oven", "curing oven", "", "5", "5"),
    ("7", "Fit cover", "Put on the cover and drive in the screws", "torque screwdriver",
     "1 cover p12099", "0.5", "6"),
    ("8", "Wet leakage test", "Dip the box in water and measure the leakage current", "leakage tester", "", "2", "7"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "MCF9"
    ws.append(["Routing sheet: MC4 female connector MCF9"])
    ws.append([])
    for row in MCF9_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Work instruction: potted micro junction box PJB5", level=1)
    doc.add_paragraph("Note: wear nitrile gloves when handling the resin.")
    table = doc.add_table(rows=0, cols=len(PJB5_ROWS[0]))
    table.style = "Table Grid"
    for row in PJB5_ROWS:
        cells = table.add_row().cells
        for c, text in zip(cells, row):
            c.text = text
    doc.core_properties.author = "blind404"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "mcf9-routing.xlsx")
    make_docx(DOCS / "pjb5-work-instruction.docx")
