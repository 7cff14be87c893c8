"""Generate the Word and Excel documents of the blind352 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/tpp2_routing.xlsx (openpyxl: a title row, a blank row, then a step table with Op. codes,
times in minutes as bare numbers and preceding ops) and docs/skb6-assembly.docx (python-docx: heading,
a note, Word-numbered paragraphs, no times and no predecessors, so document order).
The Markdown table (rpk4) and the numbered plain text (ssl5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TPP2_ROWS = [
    ("Op.", "Operation", "Description", "Tools", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Mount base bracket", "Clamp the pedal base bracket in the pedal fixture.", "pedal fixture",
     "1 base bracket p11227 (base)", 0.5, None),
    (20, "Press pivot bushings", "Press the two pivot bushings into the bracket eyes.", "arbor press",
     "2 pivot bushings p11228", 1, "10"),
    (30, "Insert pivot axle", "Hold the toe plate between the eyes and drive the pivot axle through.", "rubber mallet",
     "1 toe plate p11229; 1 pivot axle p11230", 1.5, "20"),
    (40, "Hook return spring", "Hook the torsion return spring between the bracket and the toe plate.", "spring hook",
     "1 return spring p11231", 1, "30"),
    (50, "Attach rudder cable", "Run the rudder cable under the toe plate and fasten its guide with two screws.",
     "torque driver", "1 rudder cable p11225; 2 M5 stainless screws p11224", 1, "30"),
    (60, "Crimp cable ferrule", "Crimp the ferrule onto the cable end at the toe plate lever.", "crimping tool",
     "1 cable ferrule p11226", 0.5, "50"),
    (70, "Apply grip pad", "Peel the liner and roll the non-slip grip pad onto the toe plate.", "pad roller",
     "1 grip pad p11232", 0.5, "30"),
    (80, "Pedal travel test", "Swing the toe plate through its full travel and check the spring return and cable pull.",
     "travel gauge", None, 2, "40, 60, 70"),
]

SKB6_PARAS = [
    "Set box shell: lay the skeg box shell in the bonding jig with the slot facing up. Tool: bonding jig. "
    "Part: 1 skeg box shell p11233 (base).",
    "Insert skeg blade: lower the skeg blade into the slot with its arm towards the bow. Tool: blade gauge. "
    "Part: 1 skeg blade p11234.",
    "Press pivot pin: press the pivot pin through the box cheeks and the blade. Tool: arbor press. "
    "Part: 1 pivot pin p11235.",
    "Connect control cable: hook the Z-bend of the skeg control cable into the blade arm. Tool: needle-nose pliers. "
    "Part: 1 skeg control cable p11236.",
    "Secure guide tube: tighten the two hose clamps over the cable guide tube on the box spigot. Tool: nut driver. "
    "Part: 2 hose clamps p11237.",
    "Seal box flange: run a bead of sealant all round the box flange. Tool: sealant gun.",
    "Deployment check: pull the cable and check that the blade swings fully out and back into the box. "
    "Tool: pull gauge.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "TPP2"
    ws.append(["Routing sheet — toe-pivot rudder pedal TPP2"])
    ws.append([])
    for row in TPP2_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 16, 44, 14, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Kayak skeg box SKB6 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear nitrile gloves when handling the sealant.")
    for text in SKB6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind352"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tpp2_routing.xlsx")
    make_docx(DOCS / "skb6-assembly.docx")
