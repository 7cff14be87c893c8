"""Generate the office/PDF documents of the blind20 held-out set (run from this folder).

    ../../../../.venv/bin/python make_docs.py

Writes docs/phb3-routing.xlsx (openpyxl: a merged title row, one step table with Op codes,
mixed time units and a Preceding ops column) and docs/mst6-work-instruction.pdf (fpdf2: a
heading and a ruled step table with step numbers and mixed times, no predecessors).
The Markdown table (MPT5) and the prose document (MSR2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PHB3_HEADER = ["Op", "Operation", "Description", "Tool", "Parts", "Time", "Preceding ops"]
PHB3_ROWS = [
    (10, "Place housing bottom", "Lay the housing bottom into the nest, display window down", "assembly nest",
     "1 housing bottom p3621 (base)", "20 s", None),
    (20, "Mount main board", "Place the main PCB on the bosses and fix it with three screws", "electric screwdriver",
     "1 main board p3622; 3 PCB screws p3634", "1.5 min", "10"),
    (30, "Fit LCD module", "Connect the flex cable and seat the LCD module in the display window", "ESD vacuum pen",
     "1 LCD module p3623; 1 flex cable p3624", "1 min", "20"),
    (40, "Install BNC socket", "Screw the BNC electrode socket into the rear panel and solder its lead",
     "soldering iron", "1 BNC socket p3625; 1 rear panel p3626", "2 min", "10"),
    (50, "Insert keypad", "Lay the silicone keypad into the top housing", None,
     "1 top housing p3627; 1 silicone keypad p3629", "40 s", "10"),
    (60, "Connect power jack", "Solder the DC power jack to the main board", "soldering iron",
     "1 DC power jack p3630", "0:50", "20, 40"),
    (70, "Close housing", "Put the top housing on and drive in the four housing screws", "electric screwdriver",
     "4 self-tapping screws p3628", "1 min", "30, 50, 60"),
    (80, "Fit electrode holder arm", "Clamp the electrode holder arm to the side rail", "hex key",
     "1 electrode holder arm p3631; 1 clamp screw p3632", "45 s", "70"),
    (90, "Calibration test", "Two-point calibration with buffer solutions, check the slope, apply the test label",
     "buffer test set", "1 test label p3633", "5 min", "80"),
]

MST6_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time"),
    ("1", "Mount stage plate", "Fix the stage plate on the mounting fixture, reference edge left", "stage fixture",
     "1 stage plate p3641 (base)", "30 s"),
    ("2", "Fit dovetail guide", "Screw the X dovetail guide to the underside of the stage plate", "Torx screwdriver",
     "1 X-axis dovetail guide p3642; 2 countersunk screws p3643", "1 min"),
    ("3", "Insert X rack", "Press the X gear rack into the slot of the guide", "arbor press",
     "1 X-axis gear rack p3644", "40 s"),
    ("4", "Mount specimen holder", "Slide the specimen holder onto the dovetail and hook in the spring clip", "",
     "1 specimen holder p3645; 1 spring clip p3646", "45 s"),
    ("5", "Fit Y carriage", "Screw the Y carriage with its gear rack under the plate", "Torx screwdriver",
     "1 Y carriage p3647; 1 Y gear rack p3648", "1.5 min"),
    ("6", "Install coaxial drive", "Insert the coaxial drive shaft with both pinions and set the two knobs", "hex key",
     "1 coaxial drive p3649; 2 control knobs p3650", "2 min"),
    ("7", "Adjust backlash", "Set the pinion mesh and the friction with the adjusting screw", "hex key",
     "1 adjusting screw p3651", "0:50"),
    ("8", "Travel check", "Run both axes end to end and read the vernier scales", "dial gauge", "", "1 min"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Benchtop pH meter PHB3"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(PHB3_HEADER)
    for c in ws[3]:
        c.font = Font(bold=True)
    for r in PHB3_ROWS:
        ws.append(list(r))
    for col, width in zip("ABCDEFG", (6, 26, 70, 22, 48, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: mechanical microscope stage MST6", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 92, 34, 72, 16), text_align="LEFT", first_row_as_headings=True) as table:
        for row in MST6_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "phb3-routing.xlsx")
    make_pdf(DOCS / "mst6-work-instruction.pdf")
