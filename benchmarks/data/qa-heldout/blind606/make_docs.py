"""Generate the Excel and Word documents of the blind606 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/prp7-routing.xlsx (openpyxl, a title row above a routing table with op codes 10-80,
times in seconds, a Predecessors column) and docs/rsh5-assembly.docx (python-docx, a heading and
numbered work-instruction paragraphs with After fields, no times).
The Markdown table (rsp4) and the prose instruction (frp9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PRP7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load plug body", "Place the plug body in the plug fixture, thread up.", "plug fixture",
     "1 plug body p15446 (base)", 15, ""),
    (20, "Insert valve ball", "Drop the hardened valve ball onto the body seat.", "ball tweezers",
     "1 valve ball p15447", 12, "10"),
    (30, "Insert relief spring", "Stand the relief spring on the valve ball.", "spring tongs",
     "1 relief spring p15448", 18, "20"),
    (40, "Fit O-ring", "Roll the O-ring into the undercut below the plug thread.", "O-ring pick",
     "1 O-ring p15449", 25, "10"),
    (50, "Screw in adjusting screw", "Screw the adjusting screw into the body until it touches the spring.",
     "torque wrench", "1 adjusting screw p15450", 40, "30"),
    (60, "Set cracking pressure", "Turn the adjusting screw on the rig until the plug opens at 180 bar.",
     "pressure test rig", "", 90, "40, 50"),
    (70, "Tighten lock nut", "Run the lock nut down onto the adjusting screw and tighten it to hold the setting.",
     "torque wrench", "1 lock nut p15451", 30, "60"),
    (80, "Press on tamper cap", "Press the tamper-evident cap over the lock nut.", "seal press",
     "1 tamper cap p15452", 20, "70"),
]

RSH5_PARAS = [
    "Clamp seal housing: clamp the seal housing in the seal fixture, flange face down. Tool: seal fixture. "
    "Part: 1 seal housing p15453 (base).",
    "Press guide bushing: press the bronze guide bushing into the housing bore until it bottoms. "
    "Tool: seal press. Part: 1 guide bushing p15454. After: 1.",
    "Fit rod seal: fold the U-cup seal and let it spring open in the inner groove above the bushing. "
    "Tool: seal insertion cone. Part: 1 U-cup seal p15442. After: 2.",
    "Install static O-rings: fit the two O-rings into the grooves on the housing outside diameter. "
    "Tool: O-ring pick. Part: 2 O-rings p15449. After: 1.",
    "Install wiper ring: snap the wiper ring into the housing mouth, lip facing out. "
    "Tool: wiper installer. Part: 1 wiper ring p15443. After: 3.",
    "Bolt on flange: set the retaining flange on the housing and tighten the four cap screws crosswise. "
    "Tool: torque wrench. Part: 1 retaining flange p15455, 4 cap screws p15456. After: 4, 5.",
    "Final inspection: check the seal and wiper lips for cuts and the screw torque marks. "
    "Tool: inspection lamp. After: 6.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "PRP7"
    ws.append(["Pressure relief plug PRP7 — routing sheet"])
    ws.append([])
    for row in PRP7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 26, 70, 20, 28, 9, 13)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Ram rod seal housing RSH5 — assembly instruction", level=1)
    for text in RSH5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind606"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "prp7-routing.xlsx")
    make_docx(DOCS / "rsh5-assembly.docx")
