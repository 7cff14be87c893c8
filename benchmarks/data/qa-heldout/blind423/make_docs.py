"""Generate the Excel and Word documents of the blind423 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sld8-routing.xlsx (openpyxl, a title row, a note row and a routing table with op codes
10-90, Time (s) and Preceding ops columns) and docs/wca6-assembly.docx (python-docx, heading, a note
paragraph and numbered work-instruction paragraphs with Tool/Part/After fields, no times).
The Markdown table (tsa4) and the prose text (hld2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SLD8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load drum shell", "Place the cast drum shell in the drum nest, flange down.", "drum nest",
     "1 drum shell p12406 (base)", 20, ""),
    (20, "Ream shaft bore", "Ream the shaft bore to the 1 inch shaft size.", "hand reamer", "", 45, "10"),
    (30, "Press drum bushing", "Press the drum bushing into the reamed bore.", "arbor press",
     "1 drum bushing p12407", 30, "20"),
    (40, "Tap set screw holes", "Tap the two set screw holes in the hub boss.", "tapping machine", "", 50, "10"),
    (50, "Fit set screws", "Thread both set screws into the hub boss, heads flush.", "hex key",
     "2 set screws p12408", 25, "40"),
    (60, "Press cable anchor pin", "Press the cable anchor pin into the drum flange.", "arbor press",
     "1 cable anchor pin p12409", 20, "10"),
    (70, "Bolt hub flange", "Bolt the hub flange to the drum shell with two flange bolts.", "torque wrench",
     "1 hub flange p12410; 2 M8 flange bolts p12404", 40, "30; 50"),
    (80, "Wind lift cable", "Hook the lift cable on the anchor pin and wind three turns into the grooves.",
     "cable winder", "1 lift cable p12411", 60, "60; 70"),
    (90, "Balance check", "Spin the drum on the balancing stand and read the imbalance.", "balancing stand",
     "", 35, "80"),
]

WCA6_PARAS = [
    "Clamp cone casting: clamp the winding cone casting in the cone chuck. Tool: cone chuck. "
    "Part: 1 winding cone casting p12412 (base).",
    "Drill winding bar holes: drill the four winding bar holes around the cone collar. Tool: drill press. After: 1.",
    "Press shaft sleeve: press the shaft sleeve into the cone bore. Tool: arbor press. "
    "Part: 1 shaft sleeve p12413. After: 1.",
    "Fit spring clamp ring: spread the spring clamp ring over the cone tail and let it close. Tool: ring pliers. "
    "Part: 1 spring clamp ring p12414. After: 2.",
    "Tighten clamp bolts: fit the two clamp bolts through the ring and tighten them. Tool: torque wrench. "
    "Part: 2 clamp bolts p12415. After: 3, 4.",
    "Mark wind direction: paint the red wind-direction arrow on the cone collar. Tool: paint marker. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: standard-lift cable drum SLD8"])
    ws.append(["Note: left-hand and right-hand drums use the same routing."])
    ws.append([])
    for row in SLD8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Spring winding cone WCA6 — assembly instruction", level=1)
    doc.add_paragraph("Note: the cone is wound from the collar end; never strike the casting.")
    for text in WCA6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind423"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "sld8-routing.xlsx")
    make_docx(DOCS / "wca6-assembly.docx")
