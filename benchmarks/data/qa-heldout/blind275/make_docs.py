"""Generate the Word and Excel documents of the blind275 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/btk5-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/vtr6-routing.xlsx (openpyxl, one sheet with a step table, times in seconds).
The Markdown table (lkt3) and the numbered text (tob2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BTK5_PARAS = [
    "Mount key plate: clamp the key plate in the tuner fixture. Tool: tuner fixture. "
    "Part: 1 key plate p9059 (base).",
    "Press post bushing: press the gear bushing into the key plate. Tool: arbor press. "
    "Part: 1 gear bushing p9041. After: 1.",
    "Insert bass string post: push the bass string post through the bushing. Tool: tuner fixture. "
    "Part: 1 bass string post p9046. After: 2.",
    "Fit worm gear: lay the worm gear into its seat so that it meshes with the post. Tool: pin tweezers. "
    "Part: 1 worm gear p9049. After: 1.",
    "Screw gear cover: put the gear cover over the gears and drive in the two screws. Tool: torque driver. "
    "Part: 1 gear cover p9056, 2 M3 screws p9050. After: 3, 4.",
    "Press key button: press the tuner button onto the worm gear shaft. Tool: arbor press. "
    "Part: 1 tuner button p9045. After: 5.",
    "Stringing check: wind a test string on the post and check that it turns smoothly. Tool: string winder. After: 6.",
]

VTR6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Mount baseplate", "Place the tremolo baseplate in the bridge fixture", "bridge fixture",
     "1 tremolo baseplate p9047 (base)", 20, ""),
    (20, "Press sustain block", "Press the sustain block onto the underside of the baseplate", "arbor press",
     "1 sustain block p9048", 45, "10"),
    (30, "Fit block screws", "Drive the three screws through the baseplate into the block", "torque driver",
     "3 M3 screws p9050", 40, "20"),
    (40, "Mount saddles", "Set the six saddles on the baseplate", "saddle tweezers",
     "6 saddles p9052", 60, "10"),
    (50, "Insert arm bushing", "Press the tremolo arm bushing into the block bore", "arbor press",
     "1 arm bushing p9057", 25, "30; 40"),
    (60, "Hook springs", "Hook the three tremolo springs into the block", "spring hook",
     "3 tremolo springs p9058", 35, "50"),
    (70, "Function check", "Dive the arm and check that the bridge returns to pitch", "tremolo test rig", "", 50, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Bass tuning key BTK5 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the gears free of polishing compound.")
    for text in BTK5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind275"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "VTR6"
    ws.append(["Routing sheet: tremolo bridge VTR6"])
    ws.append([])
    for row in VTR6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "btk5-assembly.docx")
    make_xlsx(DOCS / "vtr6-routing.xlsx")
