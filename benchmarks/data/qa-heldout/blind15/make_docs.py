"""Write the two binary documents of the blind15 held-out set into docs/ (run from anywhere).

    ../../../../.venv/bin/python make_docs.py      # needs openpyxl and fpdf2

docs/fcu7_routing.xlsx        fan coil unit FCU7: an Excel routing sheet, Op codes 10-100, Time (s),
                              Predecessors naming Op codes (branches and joins).
docs/dac4-work-instruction.pdf damper actuator DAC4: a heading and a ruled step table (Step 1-8),
                              times written as "40 s", "1 min", "1.5 min", "0:45", an After column.

The Markdown table (zvl5.md) and the CSV routing sheet (cdp2-routing.csv) in docs/ are written by hand.
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"

FCU7_ROWS = [
    (10, "Place chassis", "Set the galvanised chassis on the assembly trolley, drain side to the left",
     "assembly trolley", "1 chassis p3301 (base)", 45, None),
    (20, "Mount drain pan", "Clip the condensate drain pan into the chassis rails",
     "rubber mallet", "1 drain pan p3302", 30, "10"),
    (30, "Install water coil", "Slide the 4-row water coil onto the drain pan and screw its side plates to the chassis",
     "electric screwdriver", "1 water coil p3303; 4 self-tapping screws p3304", 120, "20"),
    (40, "Mount fan deck", "Screw the fan deck with the two centrifugal blowers to the chassis",
     "electric screwdriver", "1 fan deck p3305; 6 self-tapping screws p3304", 90, "10"),
    (50, "Fit EC motor", "Mount the EC motor on the fan deck and couple it to both blower shafts",
     "hex key set", "1 EC motor p3306; 2 shaft couplings p3307", 75, "40"),
    (60, "Install filter rack", "Slide the filter rack under the coil and insert the G4 filter",
     None, "1 filter rack p3308; 1 G4 filter p3309", 25, "30"),
    (70, "Mount control box", "Screw the control box to the chassis side wall and fit the terminal strip",
     "electric screwdriver", "1 control box p3310; 1 terminal strip p3311", 60, "10"),
    (80, "Wire fan motor", "Route the motor cable to the control box and land the crimped leads on the terminal strip",
     "crimping pliers", "1 motor cable p3312", 80, "50, 70"),
    (90, "Fit drain hose", "Push the drain hose onto the pan spigot and secure it with the hose clip",
     "hose clamp pliers", "1 drain hose p3313; 1 hose clip p3314", 35, "20"),
    (100, "Run test", "Fill the coil, run the fan at all three speeds and check every joint for leaks",
     "test rig", None, 150, "60, 80, 90"),
]

DAC4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time", "After"),
    ("1", "Place housing base", "Set the die-cast housing base in the nest, output hub up", "assembly nest",
     "1 housing base p3321 (base)", "20 s", ""),
    ("2", "Insert gear train", "Place the spur gear train on the pins of the base, greasing every stage",
     "grease dispenser", "1 gear train p3322", "1.5 min", "1"),
    ("3", "Mount synchronous motor", "Bring the motor pinion into mesh and screw the motor to the base",
     "electric screwdriver", "1 synchronous motor p3323; 2 self-tapping screws p3304", "1 min", "1"),
    ("4", "Fit return spring", "Wind the clock spring into its cup and hook it onto the output gear",
     "spring winding tool", "1 clock spring p3324", "0:45", "2, 3"),
    ("5", "Install shaft clamp", "Push the universal shaft clamp onto the output hub and seat the circlip",
     "circlip pliers", "1 shaft clamp p3325; 1 circlip p3326", "40 s", "4"),
    ("6", "Fit limit switch board", "Snap the auxiliary switch board onto the cam of the output gear",
     "ESD tweezers", "1 limit switch board p3327", "50 s", "2"),
    ("7", "Close cover", "Place the cover with its gasket and drive in the four screws",
     "electric screwdriver", "1 cover p3328; 1 cover gasket p3329; 4 self-tapping screws p3304", "55 s", "5, 6"),
    ("8", "Stroke test", "Run the actuator open and closed on the bench and check the end stops and the spring return",
     "actuator test bench", "", "2 min", "7"),
]


def workbook(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Fan coil unit FCU7"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws["A2"] = "Note: line 2, ceiling cassette cell. Check the coil fins for damage before mounting."
    ws.append([])
    ws.append(["Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"])
    for c in ws[4]:
        c.font = Font(bold=True)
    for r in FCU7_ROWS:
        ws.append(list(r))
    ws.column_dimensions["B"].width = 22
    ws.column_dimensions["C"].width = 80
    ws.column_dimensions["D"].width = 22
    ws.column_dimensions["E"].width = 48
    wb.save(path)


def pdf(path: Path) -> None:
    from fpdf import FPDF

    doc = FPDF(orientation="L", format="A4")
    doc.add_page()
    doc.set_font("Helvetica", "B", 14)
    doc.cell(0, 10, "Work instruction: damper actuator DAC4", new_x="LMARGIN", new_y="NEXT")
    doc.set_font("Helvetica", "", 9)
    with doc.table(col_widths=(10, 38, 86, 34, 72, 16, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in DAC4_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    doc.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    workbook(DOCS / "fcu7_routing.xlsx")
    pdf(DOCS / "dac4-work-instruction.pdf")
