"""Generate the Word and Excel documents of the blind136 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/flv7-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/pbc2-routing.xlsx (openpyxl, one sheet, a step table
under a title, times in seconds, op codes 10-80). The Markdown table (asv4) and the numbered
plain-text instruction (tmv3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FLV7_PARAS = [
    "Mount valve body: set the float valve body upright in the body fixture. Tool: body fixture. "
    "Part: 1 float valve body p1070 (base).",
    "Insert diaphragm seal: press the rubber diaphragm seal into the seat of the body. Tool: seal press. "
    "Part: 1 diaphragm seal p1071.",
    "Fit pilot pin: push the pilot pin through the diaphragm centre. Tool: pin pliers. "
    "Part: 1 pilot pin p1072.",
    "Attach float arm: hang the float arm on the body lugs and drive in the pivot screw. Tool: torque driver. "
    "Part: 1 float arm p1073, 1 M4 screw p1056.",
    "Clip float ball: clip the float ball onto the end of the arm. Tool: clip pliers. "
    "Part: 1 float ball p1075.",
    "Set water level: turn the adjusting screw until the arm closes at the marked height. Tool: height gauge. "
    "Part: 1 adjusting screw p1076.",
    "Leak test: pressurise the inlet with air and check the closed seat for leaks. Tool: air leak tester.",
]

PBC2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load cartridge housing", "Place the cartridge housing in the nest, spool bore up.", "cartridge nest",
     "1 cartridge housing p1060 (base)", 15, ""),
    (20, "Insert balance spool", "Slide the pressure balance spool into the spool bore.", "spool pusher",
     "1 balance spool p1061", 30, "10"),
    (30, "Fit spool O-rings", "Roll two O-rings onto the spool sleeve.", "O-ring pick",
     "2 O-rings 8x1.5 p1051", 45, "20"),
    (40, "Insert ceramic discs", "Lay the fixed and the moving ceramic disc in the disc seat.", "disc tweezers",
     "2 ceramic discs p1063", 40, "10"),
    (50, "Press stem retainer", "Press the stem retainer over the disc stack.", "arbor press",
     "1 stem retainer p1064", 25, "40"),
    (60, "Fit end cap", "Put on the end cap and tighten the two cap screws.", "torque wrench",
     "1 end cap p1065; 2 cap screws p1066", 50, "30; 50"),
    (70, "Grease seals", "Apply silicone grease to the outer seals.", "grease dispenser",
     "1 silicone grease p1067", 20, "60"),
    (80, "Flow balance test", "Run hot and cold supply with a pressure drop and check outlet temperature stays steady.",
     "flow test rig", "", 90, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Float valve FLV7 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the diaphragm seals free of grease.")
    for text in FLV7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind136"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: pressure balance cartridge PBC2"])
    ws.append([])
    for row in PBC2_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind136"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "flv7-assembly.docx")
    make_xlsx(DOCS / "pbc2-routing.xlsx")
