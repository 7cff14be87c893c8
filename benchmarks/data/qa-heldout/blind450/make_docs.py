"""Generate the Excel and Word documents of the blind450 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cmt4-routing.xlsx (openpyxl, one sheet with a title row above the step table, op codes
10-80, times in seconds as numbers) and docs/lkx2-assembly.docx (python-docx, heading, a note line and
numbered work-instruction paragraphs, no times).
The Markdown table (flk7) and the prose text (scm6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CMT4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load canopy shell", "Place the canopy shell upside down in the canopy nest.", "canopy nest",
     "1 canopy shell p12846 (base)", 20, ""),
    (20, "Rivet hanger bracket", "Rivet the hanger bracket to the inside of the canopy shell.", "rivet press",
     "1 hanger bracket p12847; 4 pop rivets p12848", 55, "10"),
    (30, "Fit ground screw", "Drive the green ground screw into the hanger bracket.", "torque screwdriver",
     "1 ground screw p12849", 15, "20"),
    (40, "Insert grommets", "Push the rubber isolation grommets into the three shell holes.", "grommet tool",
     "3 rubber grommets p12850", 35, "10"),
    (50, "Fit mounting ring", "Set the mounting ring over the grommets and drive in the three screws.",
     "torque screwdriver", "1 mounting ring p12851; 3 #8-32 screws p12843", 40, "30; 40"),
    (60, "Snap trim ring", "Snap the decorative trim ring onto the canopy rim.", "snap fixture",
     "1 trim ring p12852", 25, "50"),
    (70, "Pull test", "Load the hanger bracket to 50 lb on the pull tester and hold.", "pull tester", "", 60, "60"),
    (80, "Bag and label", "Bag the canopy mount and print the carton label.", "label printer", "", 30, "70"),
]

LKX2_PARAS = [
    "Clamp fitter body: clamp the fitter body in the kit fixture. Tool: kit fixture. "
    "Part: 1 fitter body p12853 (base).",
    "Install socket: press the candelabra socket into the fitter body. Tool: socket press. "
    "Part: 1 E12 socket p12841. After: 1.",
    "Fit pull chain switch: push the pull chain switch through the side hole and tighten its nut. "
    "Tool: nut driver. Part: 1 pull chain switch p12854. After: 1.",
    "Join leads: strip the switch and socket leads and join them with a wire nut. Tool: wire stripper. "
    "Part: 1 wire nut p12844. After: 2, 3.",
    "Continuity check: check the switched circuit in both chain positions. Tool: continuity tester. After: 4.",
    "Attach dome glass: set the dome glass over the socket and tighten the finial nut. Tool: finial wrench. "
    "Part: 1 dome glass p12855, 1 finial nut p12856. After: 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "CMT4"
    ws.append(["Routing sheet: hugger canopy mount CMT4"])
    ws.append([])
    for row in CMT4_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 44, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Dome light kit LKX2 — assembly instruction", level=1)
    doc.add_paragraph("Note: check that the socket shell is not cracked before fitting.")
    for text in LKX2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind450"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cmt4-routing.xlsx")
    make_docx(DOCS / "lkx2-assembly.docx")
