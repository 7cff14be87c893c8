"""Generate the Word and Excel documents of the blind542 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fdl6-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/rsp7-routing.xlsx (openpyxl, title rows and a step table with op codes 10-60, times in seconds,
no predecessor column, so the steps follow document order).
The Markdown table (dlh4) and the numbered plain text (ttr5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FDL6_PARAS = [
    "Mount lever blank: clamp the steel lever blank in the handle fixture. Tool: handle fixture. "
    "Part: 1 steel lever blank p14391 (base).",
    "Press spindle bush: press the spindle bush into the lever neck. Tool: arbor press. "
    "Part: 1 spindle bush p14382. After: 1.",
    "Insert square spindle: push the 8 mm square spindle through the bush. Tool: spindle gauge. "
    "Part: 1 square spindle p14392. After: 2.",
    "Lay intumescent pad: lay the intumescent pad on the back face of the rose seat. Tool: pad applicator. "
    "Part: 1 intumescent pad p14393. After: 1.",
    "Mount steel rose: put the steel rose over the pad and the lever neck. Tool: handle fixture. "
    "Part: 1 steel rose p14394. After: 3, 4.",
    "Tighten grub screw: drive the grub screw to lock the square spindle. Tool: hex key. "
    "Part: 1 grub screw p14385. After: 5.",
    "Drive fixing screws: drive the three fixing screws through the rose. Tool: torque driver. "
    "Part: 3 fixing screws p14380. After: 5.",
    "Apply fire label: stick the fire rating label on the back of the rose. Tool: label applicator. "
    "Part: 1 fire rating label p14395. After: 6, 7.",
]

RSP7_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)")
RSP7_ROWS = [
    (10, "Load base plate", "Place the steel base plate in the plate nest.", "plate nest",
     "1 steel base plate p14387 (base)", 12),
    (20, "Press bearing ring", "Press the spindle bearing ring into the centre hole of the plate.", "arbor press",
     "1 spindle bearing ring p14388", 30),
    (30, "Rivet bolt sleeves", "Rivet the two through-bolt sleeves into the plate.", "riveting machine",
     "2 through-bolt sleeves p14389", 45),
    (40, "Insert fixing screws", "Set the two fixing screws in the plate holes and drive them to the stop.",
     "torque driver", "2 fixing screws p14380", 35),
    (50, "Snap cover ring", "Push the chrome cover ring over the plate until it clicks.", "snap press",
     "1 chrome cover ring p14390", 20),
    (60, "Pull test", "Pull the cover ring with the pull gauge to check that it holds.", "pull gauge", "", 25),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Fire door lever FDL6 — assembly instruction", level=1)
    doc.add_paragraph("Note: use only the certified intumescent pads from the fire-rated bin.")
    for text in FDL6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind542"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "RSP7 routing"
    ws.append(["Routing sheet: rosette plate RSP7"])
    ws.append(["Hardware line, station 5."])
    ws.append([])
    ws.append(list(RSP7_HEADER))
    for row in RSP7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEF", (6, 22, 66, 20, 36, 10)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "fdl6-assembly.docx")
    make_xlsx(DOCS / "rsp7-routing.xlsx")
