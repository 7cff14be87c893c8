"""Generate the Word and Excel documents of the blind635 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sph6-assembly.docx (python-docx: a heading, a note paragraph and numbered work
instruction paragraphs with After fields, no times) and docs/pgb2-routing.xlsx (openpyxl: a title
row, a note row, a blank row, one step table with op codes 10-70, times in seconds, a Preceding
ops column). The Markdown table (wmv3) and the prose instruction (bgb9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SPH6_PARAS = [
    "Clamp head body: place the head body in the valve fixture and close the clamp. Tool: valve fixture. "
    "Part: 1 head body p15950 (base).",
    "Assemble valve pin: slide the stem spring over the valve pin and fit the O-ring in the pin groove. "
    "Tool: O-ring cone. Part: 1 valve pin p15951, 1 stem spring p15942, 1 O-ring p15943. After: 1.",
    "Insert valve pin: push the pin assembly into the body bore until the spring is held. Tool: stem guide. "
    "After: 2.",
    "Rivet carry handle: set the carry handle and the discharge lever on the body and rivet the pivot pin. "
    "Tool: riveting press. Part: 1 carry handle p15952, 1 discharge lever p15953, 1 pivot pin p15947. After: 3.",
    "Screw pressure gauge: screw the pressure gauge into the gauge port. Tool: torque wrench. "
    "Part: 1 pressure gauge p15945. After: 1.",
    "Fit discharge hose: screw the discharge hose onto the outlet thread. Tool: torque wrench. "
    "Part: 1 discharge hose p15954. After: 1.",
    "Insert safety pin: push the safety pin through lever and handle and close the tamper seal. "
    "Tool: seal pliers. Part: 1 safety pin p15948, 1 tamper seal p15949. After: 4.",
    "Leak test: pressurise the head with nitrogen and check the pin seat, the gauge port and the hose "
    "connection. Tool: leak test bench. After: 5, 6, 7.",
]

PGB2_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
PGB2_ROWS = [
    (10, "Load bezel ring", "Place the stainless bezel ring face down in the crimp nest.", "crimp nest",
     "1 bezel ring p15955 (base)", 15, None),
    (20, "Fit window gasket", "Lay the window gasket into the bezel groove and roll it down.", "gasket roller",
     "1 window gasket p15956", 20, 10),
    (30, "Insert gauge window", "Lift the gauge window with the suction cup and drop it onto the gasket.",
     "suction lifter", "1 gauge window p15957", 25, 20),
    (40, "Press mounting clips", "Press the three mounting clips into the slots on the bezel rim.", "arbor press",
     "3 mounting clips p15958", 40, 10),
    (50, "Crimp bezel lip", "Roll-crimp the bezel lip over the window edge.", "crimping press", "", 35, "30; 40"),
    (60, "Clean window", "Blow off the window face with ionised air.", "ionising air gun", "", 10, 50),
    (70, "Visual inspection", "Check the crimp, the gasket seat and the window for scratches.", "inspection lamp",
     "", 30, 60),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Stored-pressure extinguisher valve head SPH6 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the nitrogen supply closed until the leak test.")
    for text in SPH6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind635"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "PGB2 routing"
    ws.append(["Routing sheet: pressure gauge bezel PGB2"])
    ws.append(["Bezel line, station B. Handle windows by the edge only."])
    ws.append([])
    ws.append(list(PGB2_HEADER))
    for row in PGB2_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 20, 34, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "sph6-assembly.docx")
    make_xlsx(DOCS / "pgb2-routing.xlsx")
