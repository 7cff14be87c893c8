"""Generate the Excel and Word documents of the blind687 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sch62-routing.xlsx (openpyxl, a title row and a step table, times in seconds, branch and join)
and docs/csh74-assembly.docx (python-docx, heading and numbered paragraphs with After, no times).
The Markdown table (bcl57) and the numbered text (lcl38, document order) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SCH62_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Load hook body", "Place the forged hook body in the hook fixture", "hook fixture",
     "1 forged hook body p16807 (base)", 15, ""),
    (2, "Deburr throat", "Deburr the hook throat and the gate seat", "deburring tool", "", 30, "1"),
    (3, "Insert gate latch", "Insert the spring gate latch into the gate seat", "pawl pliers",
     "1 spring gate latch p16808", 25, "2"),
    (4, "Press gate rivet", "Press the gate rivet through the hook nose and the latch", "arbor press",
     "1 gate rivet p16809", 40, "3"),
    (5, "Fit gate spring", "Wind the gate torsion spring onto its post", "spring hook tool",
     "1 gate torsion spring p16810", 35, "2"),
    (6, "Attach connecting link", "Bolt the connecting link to the hook eye", "torque wrench",
     "1 connecting link p16811; 2 M8 flange bolts p16805", 45, "4; 5"),
    (7, "Proof load test", "Load the hook to twice its rating and check for deformation", "proof load tester",
     "", 90, "6"),
    (8, "Stamp rating", "Stamp the load rating and fix the rating tag", "marking stamp",
     "1 rating tag p16812", 20, "7"),
]

CSH74_PARAS = [
    "Clamp hook blank: clamp the clevis hook body in the hook fixture. Tool: hook fixture. "
    "Part: 1 clevis hook body p16817 (base).",
    "Insert clevis pin: press the clevis pin through the clevis ears. Tool: arbor press. "
    "Part: 1 clevis pin p16818. After: 1.",
    "Fit slip latch: set the slip latch and its gate torsion spring in the hook nose. Tool: latch pliers. "
    "Part: 1 slip latch p16819, 1 gate torsion spring p16810. After: 1.",
    "Secure clevis pin: push the safety pin clip through the clevis pin. Tool: clip pliers. "
    "Part: 1 safety pin clip p16806. After: 2, 3.",
    "Proof load test: load the hook to twice its rating and check the latch closes. Tool: proof load tester. "
    "After: 4.",
    "Stamp rating: stamp the load rating and fix the rating tag. Tool: marking stamp. "
    "Part: 1 rating tag p16812. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: safety chain hook SCH62"])
    ws.append([])
    for row in SCH62_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Clevis slip hook CSH74 — assembly instruction", level=1)
    for text in CSH74_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind687"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "sch62-routing.xlsx")
    make_docx(DOCS / "csh74-assembly.docx")
