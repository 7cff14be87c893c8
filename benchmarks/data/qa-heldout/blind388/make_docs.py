"""Generate the Excel and Word documents of the blind388 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pfk6-routing.xlsx (openpyxl: a title row, a note row, a step table with op codes 10-70,
times in seconds, a Total row) and docs/hff4-assembly.docx (python-docx: heading, a note paragraph and
Word-numbered step paragraphs, no times). The Markdown table (dxl3) and the prose text (rdl5) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PFK6_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
PFK6_ROWS = [
    (10, "Clamp fork bracket", "Clamp the stainless fork bracket in the fork fixture.", "fork fixture",
     "1 fork bracket p11827 (base)", 15, None),
    (20, "Press rubber bumpers", "Press the two rubber bumpers into the bracket holes.", "arbor press",
     "2 rubber bumpers p11828", 30, "10"),
    (30, "Set height screw", "Screw the height adjustment screw into the bracket and set it to the gauge.", "hex key",
     "1 height adjustment screw p11829", 25, "10"),
    (40, "Mount fork arms", "Fit both fork arms to the bracket and drive in the four screws.", "torque driver",
     "2 fork arms p11830; 4 M3 screws p11825", 50, "30"),
    (50, "Fit micro switch", "Clip the micro switch into its pocket behind the bumpers.", "ESD tweezers",
     "1 micro switch p11831", 45, "20; 40"),
    (60, "Route switch cable", "Plug the switch cable onto the switch and tie it down along the bracket.", "cable tie gun",
     "1 switch cable p11832; 2 cable ties p11833", 40, "50"),
    (70, "Switch test", "Push a portafilter into the fork and check that the switch closes.", "continuity tester",
     None, 35, "60"),
]

HFF4_PARAS = [
    "Mount base plate: lay the base plate in the fork fixture, slot side up. Tool: fork fixture. "
    "Part: 1 base plate p11834 (base).",
    "Screw fork arms: fit the two fork arms to the base plate and drive in the four screws. Tool: torque driver. "
    "Part: 2 fork arms p11830, 4 M3 screws p11825. After: 1.",
    "Glue felt pads: dispense adhesive on the rest of the base plate and press the two felt pads on. "
    "Tool: glue dispenser. Part: 2 felt pads p11835. After: 1.",
    "Fit activation paddle: set the micro switch in its seat and hinge the activation paddle over it. "
    "Tool: ESD tweezers. Part: 1 activation paddle p11836, 1 micro switch p11831. After: 2, 3.",
    "Snap trim cover: snap the trim cover over the switch seat. Tool: snap fixture. "
    "Part: 1 trim cover p11837. After: 4.",
    "Paddle function check: press the paddle with a portafilter and check that the switch closes. "
    "Tool: continuity tester. After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "PFK6"
    ws.append(["Routing sheet: portafilter fork PFK6"])
    ws.append(["Fork for grinder-activated dosing, 58 mm baskets."])
    ws.append([])
    ws.append(list(PFK6_HEADER))
    for row in PFK6_ROWS:
        ws.append(list(row))
    ws.append([None, "Total", None, None, None, sum(r[5] for r in PFK6_ROWS), None])
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Hands-free portafilter fork HFF4 — assembly instruction", level=1)
    doc.add_paragraph("Note: the felt pads need a clean, grease-free rest.")
    for text in HFF4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind388"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "pfk6-routing.xlsx")
    make_docx(DOCS / "hff4-assembly.docx")
