"""Generate the Word and Excel documents of the blind313 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/nsc6-work-instruction.docx (python-docx, heading, a note and numbered paragraphs, no times,
no predecessors: document order) and docs/acx3-routing.xlsx (openpyxl, one routing sheet with op codes
10-70, times in seconds, a Preceding ops column). The Markdown table (sgn8) and the prose text (rja5)
in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

NSC6_PARAS = [
    "Place cartridge housing: set the cartridge housing upright in the seal fixture. Tool: seal fixture. "
    "Part: 1 cartridge housing p10570 (base).",
    "Insert packing rings: stack the three PTFE packing rings into the housing bore. Tool: packing press. "
    "Part: 3 PTFE packing rings p10563.",
    "Press lip seal: press the lip seal into the housing mouth until it sits flush. Tool: packing press. "
    "Part: 1 lip seal p10571.",
    "Fit spacer washer: drop the spacer washer onto the lip seal. Tool: spring pliers. "
    "Part: 1 spacer washer p10572.",
    "Screw in gland nut: screw the gland nut into the housing and tighten it. Tool: torque wrench. "
    "Part: 1 gland nut p10573.",
    "Leak test: pressurise the cartridge and watch the pressure decay. Tool: pressure decay tester.",
]

ACX3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load air cap body", "Put the air cap body in the cap nest, horns up.", "cap nest",
     "1 air cap body p10566 (base)", 15, ""),
    (20, "Drill horn holes", "Drill the two atomising holes in each horn.", "micro drill", "", 60, "10"),
    (30, "Deburr horn holes", "Brush the burrs off the horn holes.", "deburring brush", "", 35, "20"),
    (40, "Press centre insert", "Press the centre insert into the cap face.", "arbor press",
     "1 centre insert p10567", 25, "10"),
    (50, "Fit O-ring", "Fit the O-ring into the groove behind the centre insert.", "O-ring pick",
     "1 O-ring p10568", 20, "40"),
    (60, "Screw on retaining ring", "Screw the retaining ring onto the cap and tighten it.", "torque wrench",
     "1 retaining ring p10569", 30, "30; 50"),
    (70, "Flow test", "Run the cap on the airflow test bench and record the air consumption.",
     "airflow test bench", "", 90, "60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Needle seal cartridge NSC6 — work instruction", level=1)
    doc.add_paragraph("Note: keep the PTFE rings in their bag until use.")
    for text in NSC6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind313"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "HVLP air cap ACX3"
    for row in ACX3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "nsc6-work-instruction.docx")
    make_xlsx(DOCS / "acx3-routing.xlsx")
