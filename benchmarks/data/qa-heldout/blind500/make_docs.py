"""Generate the Excel and PDF documents of the blind500 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tbc5-routing.xlsx (openpyxl, two title lines above a routing table, op codes 10-70,
times in seconds) and docs/csr4-work-instruction.pdf (fpdf2, heading and a ruled step table, times
in minutes). The Markdown table (tsc7) and the numbered text (csh6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TBC5_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
TBC5_ROWS = [
    (10, "Load fixed fork", "Place the fixed fork in the riveting nest, legs down.", "riveting nest",
     "1 fixed fork p13688 (base)", 15, ""),
    (20, "Rivet top plate", "Rivet the top plate onto the fork with four solid rivets.", "orbital riveter",
     "1 top plate p13680; 4 solid rivets p13689", 45, "10"),
    (30, "Fit brake lever", "Hook the brake lever into the fork lugs and snap it onto its boss.", "assembly fixture",
     "1 brake lever p13690", 30, "20"),
    (40, "Press wheel bearings", "Press the two ball bearings into the hub of the wheel.", "bearing press",
     "1 polyurethane wheel p13684; 2 wheel bearings p13685", 50, "10"),
    (50, "Mount wheel", "Set the wheel in the fork, push the axle bolt through and tighten the lock nut.", "torque wrench",
     "1 M10 axle bolt p13686; 1 M10 lock nut p13687", 60, "30; 40"),
    (60, "Hook brake spring", "Hook the return spring between the brake lever and the fork.", "spring hook",
     "1 brake return spring p13691", 20, "50"),
    (70, "Brake test", "Step on the brake pedal on the test rig and check that the wheel locks.", "caster test rig",
     "", 40, "60"),
]

CSR4_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp recline disc", "Clamp the toothed recline disc in the disc fixture, teeth up", "disc fixture",
     "1 toothed recline disc p13698 (base)", "0.5", ""),
    ("2", "Insert locking pawls", "Drop the two locking pawls into the guides of the disc", "pawl tweezers",
     "2 locking pawls p13699", "1", "1"),
    ("3", "Fit torsion spring", "Wind the torsion spring onto the disc hub and hook its legs", "spring hook",
     "1 torsion spring p13695", "1.5", "1"),
    ("4", "Press pivot pin", "Press the stepped pivot pin through the disc hub", "arbor press",
     "1 stepped pivot pin p13694", "1", "2; 3"),
    ("5", "Rivet disc housing", "Rivet the disc housing closed with four solid rivets", "orbital riveter",
     "4 solid rivets p13689", "2", "4"),
    ("6", "Recline test", "Run the recline lever through every position on the cycle tester", "hinge cycle tester",
     "", "2", "5"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "TBC5 routing"
    ws.append(["Routing sheet: shopping trolley brake caster TBC5"])
    ws.append(["Caster cell 2. Same wheel set as the swivel caster."])
    ws.append([])
    ws.append(list(TBC5_HEADER))
    for row in TBC5_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 20, 46, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: child seat recline hinge CSR4", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    with pdf.table(col_widths=(12, 40, 90, 34, 62, 18, 14), text_align="LEFT", first_row_as_headings=True) as table:
        for row in CSR4_ROWS:
            r = table.row()
            for cell in row:
                r.cell(cell)
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tbc5-routing.xlsx")
    make_pdf(DOCS / "csr4-work-instruction.pdf")
