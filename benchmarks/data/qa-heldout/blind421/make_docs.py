"""Generate the Word and Excel documents of the blind421 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mgf5-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/dce7-routing.xlsx (openpyxl, a title row and a step table with op codes 10-70, times in seconds).
The Markdown table (kem4) and the prose text (bgf2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MGF5_PARAS = [
    "Place frame: lay the aluminium filter frame in the filter fixture, hem side up. Tool: filter fixture. "
    "Part: 1 filter frame p12373 (base).",
    "Insert mesh layers: stack the five expanded aluminium mesh layers into the frame, grain crossed. "
    "Tool: filter fixture. Part: 5 mesh layers p12374. After: 1.",
    "Rivet pull handle: rivet the pull handle to the front edge of the frame. Tool: rivet gun. "
    "Part: 1 pull handle p12375, 2 blind rivets p12376. After: 1.",
    "Fold frame edges: fold the frame hem over the mesh pack all round. Tool: edge folding press. After: 2.",
    "Fit spring latch: press the spring latch into the rear edge until it clicks. Tool: latch pliers. "
    "Part: 1 spring latch p12377. After: 3, 4.",
    "Visual inspection: check the hem, the mesh pack and the latch action under the lamp. Tool: inspection lamp. "
    "After: 5.",
]

DCE7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load motor flange", "Place the motor flange in the flange nest, hub up.", "flange nest",
     "1 motor flange p12368 (base)", 20, None),
    (20, "Press stator", "Press the wound stator onto the flange hub.", "stator press",
     "1 wound stator p12369", 45, "10"),
    (30, "Fit control board", "Set the EC control board on the flange standoffs and screw it down.", "torque driver",
     "1 EC control board p12370; 3 M4 screws p12365", 60, "10"),
    (40, "Insert outer rotor", "Slide the outer rotor bell with its two bearings over the stator shaft.", "rotor guide",
     "1 outer rotor p12371; 2 ball bearings p12362", 40, "20"),
    (50, "Solder phase wires", "Solder the three stator phase wires to the board pads.", "soldering station",
     None, 55, "30, 40"),
    (60, "Snap board cover", "Snap the board cover over the control board.", "snap fixture",
     "1 board cover p12372", 15, "50"),
    (70, "Function test", "Run the motor at its three speed settings and read back the fault code.",
     "motor test bench", None, 90, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Mesh grease filter MGF5 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the mesh layers.")
    for text in MGF5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind421"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "DCE7"
    ws.append(["Routing sheet: EC extractor motor DCE7"])
    ws.append([])
    for row in DCE7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "mgf5-assembly.docx")
    make_xlsx(DOCS / "dce7-routing.xlsx")
