"""Generate the Word and Excel documents of the blind346 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/vrv8-assembly.docx (python-docx: heading, a note, Word-numbered paragraphs, no times) and
docs/caf5-routing.xlsx (openpyxl: title row, a note row, an op-code step table with times in minutes).
The Markdown table (tpv6) and the prose instruction (paf2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

VRV8_PARAS = [
    "Clamp valve body: clamp the brass vacuum valve body in the vise fixture, vent side up. "
    "Tool: vise fixture. Part: 1 vacuum valve body p11133 (base).",
    "Insert poppet: drop the poppet into the body guide, stem first. Tool: poppet tweezers. "
    "Part: 1 poppet p11134. After: 1.",
    "Seat O-ring: roll the silicone O-ring into the seat groove of the body. Tool: O-ring pick. "
    "Part: 1 silicone O-ring p11135. After: 1.",
    "Fit return spring: compress the return spring over the poppet stem. Tool: spring compressor. "
    "Part: 1 return spring p11136. After: 2.",
    "Stake body lip: stake the body lip over the spring end so the poppet is held closed. "
    "Tool: staking tool. After: 3, 4.",
    "Vacuum test: draw a vacuum on the outlet and check that the poppet lifts at the set point. "
    "Tool: leak test bench. After: 5.",
]

CAF5_HEADER = ("Op.", "Operation", "Description", "Tool", "Parts", "Std. time (min)", "Preceding ops")
CAF5_ROWS = [
    (10, "Load outlet nipple", "Place the steel outlet nipple in the fitting fixture", "fitting fixture",
     "1 outlet nipple p11128 (base)", 0.25, None),
    (20, "Press dielectric liner", "Press the polypropylene liner into the nipple bore", "arbor press",
     "1 dielectric liner p11129", 0.75, 10),
    (30, "Crimp anode rod", "Crimp the magnesium anode rod into the lower end of the nipple", "crimping press",
     "1 magnesium anode rod p11130", 1.5, 10),
    (40, "Wrap threads", "Wrap PTFE tape around the outer pipe thread", "tape applicator",
     "1 PTFE thread tape p11120", 0.5, 20),
    (50, "Place gaskets", "Lay the two fibre gaskets on the nipple collar", "gasket pick",
     "2 fibre gaskets p11131", 0.5, 30),
    (60, "Mount hex cap", "Screw the hex cap over the gaskets and torque it", "torque wrench",
     "1 hex cap p11132", 1, "40; 50"),
    (70, "Continuity check", "Measure the resistance between the anode rod and the nipple", "ohmmeter",
     None, 0.5, 60),
    (80, "Stamp date code", "Stamp the production date code on the hex cap", "marking stamp",
     None, 0.25, 70),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Vacuum relief valve VRV8 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the silicone O-rings free of grease.")
    for text in VRV8_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind346"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Combination anode fitting CAF5 — routing sheet"
    ws["A2"] = "Note: hot-water outlet nipple with magnesium anode, 3/4 in. NPT."
    ws.append([])
    ws.append(list(CAF5_HEADER))
    for row in CAF5_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 58, 18, 32, 15, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "vrv8-assembly.docx")
    make_xlsx(DOCS / "caf5-routing.xlsx")
