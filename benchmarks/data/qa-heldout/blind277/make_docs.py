"""Generate the Word and Excel documents of the blind277 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/mrf2-assembly.docx (python-docx, heading, a note and numbered paragraphs, no times) and
docs/rrh6-routing.xlsx (openpyxl, title row, op codes 10-60, times in seconds, Predecessors column).
The Markdown table (hgb5) and the numbered plain text (hgt9) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

MRF2_PARAS = [
    "Place fixed plate: lay the fixed plate in the assembly fixture, toothed side up. Tool: assembly fixture. "
    "Part: 1 fixed plate p9066 (base).",
    "Insert locking pawls: set the three locking pawls into the guide slots of the fixed plate. Tool: pawl gripper. "
    "Part: 3 locking pawls p9067. After: 1.",
    "Fit cam: press the cam onto the central hub. Tool: arbor press. Part: 1 cam p9068. After: 1.",
    "Hook spiral spring: hook the spiral spring onto the cam and the plate stud. Tool: spring hook. "
    "Part: 1 spiral spring p9069. After: 2, 3.",
    "Join moving plate: lay the moving plate over the pawls and press the retaining ring on. Tool: arbor press. "
    "Part: 1 moving plate p9070, 1 retaining ring p9071. After: 4.",
    "Weld retaining ring: laser-weld the retaining ring to the fixed plate all round. Tool: laser welder. After: 5.",
    "Release torque check: turn the cam with the test lever and check the release torque. Tool: torque wrench. "
    "After: 6.",
]

RRH6_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load handle shell", "Place the handle shell in the nest", "handle nest", "1 handle shell p9072 (base)", 20, ""),
    (20, "Insert pivot pin", "Press the pivot pin through the shell bosses", "arbor press", "1 pivot pin p9073", 35, "10"),
    (30, "Fit return spring", "Hook the return spring between the handle and the shell", "spring hook",
     "1 return spring p9074", 30, "20"),
    (40, "Attach Bowden cable", "Hang the cable nipple in the handle and crimp the sleeve", "cable crimper",
     "1 Bowden cable p9075", 45, "30"),
    (50, "Screw handle cover", "Put the cover on the shell and drive in both screws", "torque driver",
     "1 handle cover p9076; 2 M4 screws p9065", 40, "40"),
    (60, "Function check", "Pull the handle and measure the cable travel and the pull force", "push-pull gauge", "",
     50, "50"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Manual recliner fitting MRF2 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear cut-resistant gloves when handling the plates.")
    for text in MRF2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind277"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Recliner release handle RRH6 - routing sheet"])
    for row in RRH6_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "mrf2-assembly.docx")
    make_xlsx(DOCS / "rrh6-routing.xlsx")
