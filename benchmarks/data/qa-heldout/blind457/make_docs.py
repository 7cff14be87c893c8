"""Generate the Excel and PDF documents of the blind457 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/ces4-routing.xlsx (openpyxl, a title line above a routing table with op codes 10-70,
times in seconds) and docs/mes9-work-instruction.pdf (fpdf2, heading and a ruled step table,
times in minutes). The Markdown table (crg7) and the numbered text (wgl2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CES4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load stop housing", "Put the end stop housing in the assembly fixture.", "assembly fixture",
     "1 stop housing p12967 (base)", 15, ""),
    (20, "Insert clamp plate", "Insert the clamp plate into the slot under the housing.", "plate gripper",
     "1 clamp plate p12968", 25, "10"),
    (30, "Drive set screws", "Drive both M3 set screws through the housing into the clamp plate.", "torque screwdriver",
     "2 M3 set screws p12966", 30, "20"),
    (40, "Press rubber buffer", "Press the rubber buffer into the front face of the housing.", "arbor press",
     "1 rubber buffer p12969", 45, "10"),
    (50, "Fit cover cap", "Snap the cover cap over the housing.", "snap pliers",
     "1 cover cap p12970", 20, "30; 40"),
    (60, "Apply label", "Stick the product label on top of the cover cap.", "label applicator",
     "1 product label p12971", 10, "50"),
    (70, "Clamp force test", "Clamp the stop on a test rail and measure the holding force.", "force gauge",
     "", 60, "60"),
]

MES9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp stop body", "Clamp the end stop body in the clamping vice", "clamping vice",
     "1 stop body p12976 (base)", "0.5", ""),
    ("2", "Glue magnet", "Dose adhesive into the pocket and set the neodymium magnet", "glue dispenser",
     "1 neodymium magnet p12977; 1 magnet adhesive p12978", "1.5", "1"),
    ("3", "Cure adhesive", "Leave the body under the curing lamp until the adhesive has set", "curing lamp",
     "", "3", "2"),
    ("4", "Press rubber buffer", "Press the rubber buffer into the front face of the body", "arbor press",
     "1 rubber buffer p12969", "0.75", "1"),
    ("5", "Drive set screw", "Drive the M3 set screw into the side of the body", "torque screwdriver",
     "1 M3 set screw p12966", "0.5", "4"),
    ("6", "Holding force test", "Set the stop on a steel test rail and measure the magnetic holding force",
     "force gauge", "", "1", "3; 5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "CES4"
    ws.append(["Routing sheet: clamp end stop CES4"])
    ws.append([])
    for row in CES4_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: magnetic end stop MES9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 36, 86, 32, 66, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in MES9_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ces4-routing.xlsx")
    make_pdf(DOCS / "mes9-work-instruction.pdf")
