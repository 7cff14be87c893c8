"""Generate the Word and Excel documents of the blind515 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/spf6-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/nfp8-routing.xlsx (openpyxl, title row, op codes 10-70,
times in seconds, Preceding ops column). The Markdown table (wjb5) and the numbered plain text
(cjn3) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SPF6_PARAS = [
    "Mount pad housing: clamp the pad housing in the jaw fixture. Tool: jaw fixture. "
    "Part: 1 pad housing p13934 (base).",
    "Insert vacuum nozzle: screw the vacuum nozzle into the housing port. Tool: torque driver. "
    "Part: 1 vacuum nozzle p13935.",
    "Fit suction cup: push the silicone suction cup over the nozzle collar. Tool: assembly pliers. "
    "Part: 1 suction cup p13936.",
    "Install check valve: drop the check valve into the housing bore. Tool: micro tweezers. "
    "Part: 1 check valve p13937.",
    "Leak test: apply vacuum and read the hold time on the leak tester. Tool: leak tester.",
]

NFP8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load pad carrier", "Place the pad carrier in the pad nest.", "pad nest",
     "1 pad carrier p13927 (base)", 15, None),
    (20, "Insert gripper needles", "Drop a gripper needle into each needle bore.", "needle loading jig",
     "24 gripper needles p13928", 60, "10"),
    (30, "Press needle plate", "Press the needle plate over the needle heads.", "arbor press",
     "1 needle plate p13929", 35, "20"),
    (40, "Fit return spring", "Hook the return spring into the carrier pocket.", "spring hook",
     "1 return spring p13930", 25, "10"),
    (50, "Mount piston", "Push the actuation piston with its seal into the cylinder bore.", "assembly pliers",
     "1 actuation piston p13931; 1 piston seal p13932", 40, "30; 40"),
    (60, "Fasten end cap", "Fit the end cap and drive in the four screws.", "torque driver",
     "1 end cap p13933; 4 M4 screws p13926", 45, "50"),
    (70, "Stroke test", "Cycle the pad on air and check that the needles extend fully.", "pneumatic test bench",
     None, 30, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Suction finger pad SPF6 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the silicone parts free of grease.")
    for text in SPF6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind515"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "NFP8"
    ws.append(["Routing sheet: needle finger pad NFP8"])
    ws.append([])
    for row in NFP8_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind515"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "spf6-assembly.docx")
    make_xlsx(DOCS / "nfp8-routing.xlsx")
