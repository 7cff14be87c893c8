"""Generate the Excel and Word documents of the blind533 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/lix41-routing.xlsx (openpyxl, a title line above an Op-coded routing table, times in seconds,
predecessors by op code) and docs/slt62-assembly.docx (python-docx, heading and numbered paragraphs, no times,
After: lines). The Markdown table (kbh26) and the numbered plain text (dgh19) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

LIX41_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load actuator housing", "Place the actuator housing in the nest, bore up.", "housing nest",
     "1 actuator housing p14228 (base)", 12, ""),
    (20, "Insert plunger", "Slide the interlock plunger into the housing bore.", "plunger insertion tool",
     "1 interlock plunger p14229", 20, "10"),
    (30, "Fit return spring", "Set the return spring behind the plunger collar.", "spring hook",
     "1 return spring p14230", 18, "20"),
    (40, "Insert microswitch", "Press the microswitch into the side pocket of the housing.", "ESD tweezers",
     "1 microswitch p14231", 25, "10"),
    (50, "Solder leads", "Solder the two lead wires to the switch terminals.", "soldering iron",
     "2 lead wires p14232", 45, "40"),
    (60, "Close housing", "Put the housing cover on and drive in both screws.", "torque driver",
     "1 housing cover p14233; 2 self-tapping screws p14234", 30, "30; 50"),
    (70, "Switching test", "Push the plunger home and check that the switch closes.", "continuity tester",
     "", 40, "60"),
]

SLT62_PARAS = [
    "Mount latch frame: clamp the latch frame in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 latch frame p14237 (base).",
    "Insert latch lever: put the latch lever into the frame pivot. Tool: lever pliers. "
    "Part: 1 latch lever p14238. After: 1.",
    "Press pivot pin: press the pivot pin through the frame and the lever. Tool: arbor press. "
    "Part: 1 pivot pin p14239. After: 2.",
    "Fit return spring: hook the return spring between the lever and the frame. Tool: spring hook. "
    "Part: 1 return spring p14230. After: 3.",
    "Insert microswitch: press the microswitch into the frame pocket. Tool: ESD tweezers. "
    "Part: 1 microswitch p14231. After: 1.",
    "Screw latch cover: set the latch cover on the frame and drive in the two screws. Tool: torque driver. "
    "Part: 1 latch cover p14227, 2 self-tapping screws p14234. After: 4, 5.",
    "Function check: close a test lid, check that the latch engages and the switch clicks. "
    "Tool: continuity tester. After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: lid interlock actuator LIX41"
    ws["A2"] = "Line 3, station group B. Times are standard times."
    for r, row in enumerate(LIX41_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value)
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Lid latch module SLT62 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the latch lever for burrs before assembly.")
    for text in SLT62_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind533"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "lix41-routing.xlsx")
    make_docx(DOCS / "slt62-assembly.docx")
