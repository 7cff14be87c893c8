"""Generate the Word and Excel documents of the blind272 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/hfn7-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/tbr3-routing.xlsx (openpyxl, title line above a step table, times in seconds, op codes 10-70).
The Markdown table (vbh5) and the numbered plain-text instruction (upn2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HFN7_PARAS = [
    "Place sole plate: lay the sole plate in the assembly nest. Tool: assembly nest. "
    "Part: 1 sole plate p5971 (base).",
    "Glue felt strips: glue the two felt strips along the front and rear edges of the sole. Tool: glue gun. "
    "Part: 2 felt strips p5979. After: 1.",
    "Clip rear wheels: snap the two rear wheels onto the axle stubs. Tool: wheel press. "
    "Part: 2 rear wheels p5967. After: 1.",
    "Attach swivel neck: push the swivel neck into the joint until it clicks. Tool: joint press. "
    "Part: 1 swivel neck p5977. After: 2, 3.",
    "Glide check: slide the nozzle over the test plate and check that the felt touches all along. "
    "Tool: test plate. After: 4.",
    "Pack nozzle: put the nozzle in a poly bag and seal it. Tool: bag sealer. "
    "Part: 1 poly bag p5978. After: 5.",
]

TBR3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load turbine housing", "Put the turbine housing in the housing fixture.", "housing fixture",
     "1 turbine housing p5968 (base)", 15, ""),
    (20, "Insert air turbine", "Drop the air turbine into the turbine chamber.", "alignment pin",
     "1 air turbine p5969", 35, "10"),
    (30, "Press turbine bearings", "Press both ball bearings onto the turbine shaft.", "bearing press",
     "2 ball bearings p5970", 45, "20"),
    (40, "Fit brush roll", "Lay the brush roll into the front channel and clip it.", "end cap pliers",
     "1 brush roll p5963", 30, "10"),
    (50, "Mount drive belt", "Fit the flat belt between the turbine pulley and the brush roll.", "belt hook",
     "1 flat belt p5972", 25, "30; 40"),
    (60, "Screw turbine cover", "Put the turbine cover on and drive in the three screws.", "torque screwdriver",
     "1 turbine cover p5973; 3 self-tapping screws p5966", 40, "50"),
    (70, "Airflow test", "Put the head on the suction test rig and check the roll speed.", "suction test rig",
     "", 60, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Hard floor nozzle HFN7 — assembly instruction", level=1)
    for text in HFN7_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind272"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "TBR3"
    ws.append(["Routing sheet: turbo brush head TBR3"])
    ws.append([])
    for row in TBR3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "hfn7-assembly.docx")
    make_xlsx(DOCS / "tbr3-routing.xlsx")
