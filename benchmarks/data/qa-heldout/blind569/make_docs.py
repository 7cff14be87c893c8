"""Generate the Word and Excel documents of the blind569 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lbc3-routing.xlsx (openpyxl: a title row, a note row and a step table with op codes
10-70, times in seconds, a Preceding ops column) and docs/blc7-assembly.docx (python-docx: a heading
and numbered work-instruction paragraphs with Tool/Part/After fields, no times).
The Markdown table (pgh8) and the prose text (pbs6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LBC3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load clamp base", "Place the die-cast clamp base in the nest, lugs up.", "clamp nest",
     "1 clamp base p14828 (base)", 15, None),
    (20, "Press pivot bushings", "Press the two pivot bushings into the base lugs.", "arbor press",
     "2 pivot bushings p14829", 30, "10"),
    (30, "Fit clamp lever", "Set the clamp lever between the lugs, in line with the bushings.", "lever jig",
     "1 clamp lever p14830", 25, "20"),
    (40, "Insert detent spring", "Drop the detent spring into the pocket of the base.", "spring hook",
     "1 detent spring p14831", 20, "10"),
    (50, "Drive pivot pin", "Push the pivot pin through lugs and lever and fit a circlip on each end.",
     "circlip pliers", "1 pivot pin p14832; 2 circlips p14833", 40, "30; 40"),
    (60, "Fasten clamp plate", "Screw the clamp plate onto the base.", "torque driver",
     "1 clamp plate p14834; 2 M4 screws p14827", 35, "50"),
    (70, "Clamp force test", "Lock a test bowl in the clamp and read the holding force.", "force gauge",
     None, 60, "60"),
]

BLC7_PARAS = [
    "Mount lift bracket: clamp the lift bracket in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 lift bracket p14835 (base).",
    "Fit lift lever: slide the lift lever onto the bracket boss. Tool: lever jig. "
    "Part: 1 lift lever p14836. After: 1.",
    "Press bowl pins: press the two bowl pins into the bracket arms. Tool: arbor press. "
    "Part: 2 bowl pins p14837. After: 1.",
    "Secure lift lever: fit the circlip on the lever boss. Tool: circlip pliers. "
    "Part: 1 circlip p14833. After: 2.",
    "Hook return spring: hook the return spring between the lever and the bracket. Tool: spring hook. "
    "Part: 1 return spring p14838. After: 3, 4.",
    "Fasten stop screw: drive the stop screw into the bracket. Tool: torque driver. "
    "Part: 1 M4 screw p14827. After: 5.",
    "Lift function check: raise and lower the bowl twice and check that the lever snaps home. "
    "Tool: lift test rig. After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: lever bowl clamp LBC3"])
    ws.append(["Note: check the clamp base for casting burrs before loading."])
    ws.append([])
    for row in LBC3_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Bowl lift clamp BLC7 — assembly instruction", level=1)
    for text in BLC7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind569"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "lbc3-routing.xlsx")
    make_docx(DOCS / "blc7-assembly.docx")
