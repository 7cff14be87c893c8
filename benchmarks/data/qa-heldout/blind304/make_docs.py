"""Generate the Word and Excel documents of the blind304 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pfh3-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/cfh9-routing.xlsx (openpyxl, a title row and a step table, times in seconds as numbers).
The Markdown table (mpi4) and the numbered text file (hfi6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PFH3_PARAS = [
    "Clamp head body: clamp the head body in the head nest, ports facing you. Tool: head nest. "
    "Part: 1 head body p10437 (base).",
    "Fit priming plunger: insert the priming plunger and its return spring into the plunger bore. "
    "Tool: spring hook. Part: 1 priming plunger p10438, 1 return spring p10432. After: 1.",
    "Mount hose connectors: screw both hose connectors into the head ports. Tool: torque driver. "
    "Part: 2 hose connectors p10430. After: 1.",
    "Fit lid seal: lay the lid seal ring into the groove without twisting it. Tool: O-ring tool. "
    "Part: 1 lid seal ring p10439. After: 2, 3.",
    "Pressure test: pressurise the head and watch the gauge for a pressure drop. Tool: leak tester. After: 4.",
]

CFH9_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (1, "Load head housing", "Place the filter head housing in the head nest", "head nest",
     "1 filter head housing p10427 (base)", 15, ""),
    (2, "Press well insert", "Press the impeller well insert into the housing", "arbor press",
     "1 impeller well insert p10428", 40, "1"),
    (3, "Press shaft seal", "Press the shaft seal into the bottom of the impeller well", "seal press",
     "1 shaft seal p10429", 35, "2"),
    (4, "Insert impeller shaft", "Set the ceramic shaft with its two rubber bushings into the well", "shaft tweezers",
     "1 ceramic shaft p10421; 2 rubber bushings p10422", 25, "3"),
    (5, "Mount hose connectors", "Screw the inlet and outlet hose connectors into the head", "torque driver",
     "2 hose connectors p10430", 50, "2"),
    (6, "Fit priming button", "Put the return spring in its pocket and press the priming button over it", "spring hook",
     "1 priming button p10431; 1 return spring p10432", 30, "5"),
    (7, "Seat head O-ring", "Lay the head O-ring into the rim groove", "O-ring tool",
     "1 head O-ring p10433", 20, "4; 6"),
    (8, "Leak test", "Pressurise the head to 0.5 bar and check for a pressure drop", "leak tester", "", 60, "7"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Priming filter head PFH3 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the lid seal rings in their bag until step 4.")
    for text in PFH3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind304"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Canister filter head CFH9 - assembly routing"
    ws.append([])
    for row in CFH9_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "pfh3-assembly.docx")
    make_xlsx(DOCS / "cfh9-routing.xlsx")
