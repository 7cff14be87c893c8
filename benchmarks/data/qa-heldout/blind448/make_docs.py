"""Generate the PDF and Excel documents of the blind448 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/tcp2-work-instruction.pdf (fpdf2: a heading, a note line and a ruled step table whose
Time column mixes seconds and minutes) and docs/skc3_routing.xlsx (openpyxl: a title row, a blank row,
then a step table with Op. codes, times in minutes as bare numbers and preceding ops).
The CSV routing sheet (trp7) and the prose text (dsh6, no times, no predecessors) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TCP2_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time", "After"),
    ("1", "Clamp pedal frame", "Clamp the pedal frame in the pedal fixture", "pedal fixture",
     "1 pedal frame p12827 (base)", "30 s", ""),
    ("2", "Press pivot bushings", "Press both pivot bushings into the frame eyes", "arbor press",
     "2 pivot bushings p12828", "1 min", "1"),
    ("3", "Install toe lever", "Hold the toe lever between the eyes and drive the lever axle through",
     "rubber mallet", "1 toe lever p12829; 1 lever axle p12830", "1.5 min", "2"),
    ("4", "Route rudder cable", "Route the rudder cable through the frame guide", "cable threader",
     "1 rudder cable p12826", "45 s", "1"),
    ("5", "Clamp cable to lever", "Clamp the cable in the lever clamp and tighten both clamp screws",
     "torque driver", "2 M4 stainless screws p12824", "50 s", "3; 4"),
    ("6", "Crimp cable end", "Crimp the ferrule onto the free cable end", "crimping tool",
     "1 cable ferrule p12825", "40 s", "5"),
    ("7", "Lever stroke test", "Work the toe lever through its full stroke and read the cable pull",
     "pull gauge", "", "2 min", "6"),
]

SKC3_ROWS = [
    ("Op.", "Operation", "Description", "Tools", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Mount cassette shell", "Set the cassette shell in the skeg fixture, blade slot up.", "skeg fixture",
     "1 cassette shell p12831 (base)", 0.5, None),
    (20, "Press blade pivot", "Line up the skeg blade in the slot and press the pivot pin through shell and blade.",
     "arbor press", "1 skeg blade p12832; 1 pivot pin p12833", 1.5, "10"),
    (30, "Hook return spring", "Hook the return spring between the blade heel and the shell post.", "spring hook",
     "1 return spring p12834", 1, "20"),
    (40, "Seal cable conduit", "Push the cable conduit into the shell port and run a bead of sealant round it.",
     "sealant gun", "1 cable conduit p12835", 2, "10"),
    (50, "Connect control cable", "Feed the skeg control cable through the conduit and clamp it to the blade heel.",
     "cable threader", "1 skeg control cable p12836", 1, "30, 40"),
    (60, "Close cassette cover", "Fit the cassette cover and drive in the two screws.", "torque driver",
     "1 cassette cover p12837; 2 M4 stainless screws p12824", 1, "50"),
    (70, "Cycle skeg blade", "Deploy and retract the blade ten times and read the slider force.", "pull gauge",
     None, 2.5, "60"),
]


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: toe-control rudder pedal TCP2", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    pdf.cell(0, 6, "Note: keep the cable ends taped until step 6.", new_x="LMARGIN", new_y="NEXT")
    with pdf.table(col_widths=(12, 38, 86, 30, 62, 16, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in TCP2_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "SKC3"
    ws.append(["Routing sheet — retractable skeg cassette SKC3"])
    ws.append([])
    for row in SKC3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 70, 16, 48, 14, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_pdf(DOCS / "tcp2-work-instruction.pdf")
    make_xlsx(DOCS / "skc3_routing.xlsx")
