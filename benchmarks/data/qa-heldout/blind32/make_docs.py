"""Write the blind32 workbook (docs/sbt3_routing.xlsx; needs openpyxl). Run from anywhere.

The Markdown, CSV and numbered documents are plain text and kept as they are; this script writes
the one office file: the direct-drive bike trainer routing workbook (times in minutes, Op codes).
"""
from __future__ import annotations

from pathlib import Path

DOCS = Path(__file__).resolve().parent / "docs"


def workbook() -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Direct-drive bike trainer SBT3 (rev. 1)"
    ws["A1"].font = Font(bold=True, size=13)
    ws.merge_cells("A1:G1")
    ws.append([])
    ws.append(["Op", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Predecessors"])
    for c in ws[3]:
        c.font = Font(bold=True)
    rows = [
        (10, "Place base frame", "Set the folding base frame in the assembly jig",
         "assembly jig", "1 base frame p4241 (base)", 0.5, None),
        (20, "Mount leg assemblies", "Bolt the two folding legs to the base frame",
         "torque wrench", "2 folding legs p4242; 4 leg bolts p4243", 1.5, "10"),
        (30, "Press flywheel bearings", "Press the two hub bearings into the flywheel hub",
         "arbor press", "1 flywheel p4244; 2 hub bearings p4245", 1, "10"),
        (40, "Install flywheel", "Mount the flywheel with its axle in the trainer body",
         "torque wrench", "1 flywheel axle p4246", 1.25, "20, 30"),
        (50, "Fit resistance unit", "Fit the electromagnetic resistance unit behind the flywheel",
         "Torx screwdriver", "1 resistance unit p4247", 2, "40"),
        (60, "Mount cassette body", "Slide the freehub body onto the axle and lock the 11-speed cassette on it",
         "cassette tool", "1 freehub body p4248; 1 cassette p4249", 0.75, "40"),
        (70, "Connect control board", "Plug the resistance unit and the power socket into the control board",
         None, "1 control board p4250", 1.5, "50"),
        (80, "Calibration run", "Run the spin-down calibration from the service app",
         None, None, 3, "60, 70"),
    ]
    for r in rows:
        ws.append(list(r))
    ws.column_dimensions["B"].width = 26
    ws.column_dimensions["C"].width = 70
    ws.column_dimensions["E"].width = 40
    notes = wb.create_sheet("Notes")
    notes["A1"] = "Trainer cell notes: keep the flywheel magnets away from steel chips."
    wb.save(DOCS / "sbt3_routing.xlsx")


if __name__ == "__main__":
    workbook()
