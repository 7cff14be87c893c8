"""Generate the Excel and PDF documents of the blind551 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/bsv2-routing.xlsx (openpyxl: title row, note row, blank row, a step table with op codes
10-70, Time (s), Predecessors by op code) and docs/cpp9-work-instruction.pdf (fpdf2: a title line, a
note line and numbered step lines as text, no table, no times).
The Markdown table (ndv6) and the numbered plain-text document (tsp4) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

BSV2_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Load valve housing", "Set the valve housing in the holding fixture, outlet up.", "holding fixture",
     "1 valve housing p14528 (base)", 15, None),
    (20, "Press ball seat", "Press the hardened ball seat into the housing bore.", "arbor press",
     "1 hardened ball seat p14529", 40, "10"),
    (30, "Insert release ball", "Place the release ball on the seat.", "magnetic pick",
     "1 release ball p14530", 10, "20"),
    (40, "Fit O-ring", "Fit the nitrile O-ring into the housing groove.", "O-ring cone",
     "1 nitrile O-ring p14521", 25, "10"),
    (50, "Screw in release screw", "Turn the release screw into the housing until it touches the ball.",
     "torque wrench", "1 release screw p14531", 55, "30, 40"),
    (60, "Pressure test", "Apply 300 bar and check that the screw holds the ball closed.", "pressure test rig",
     None, 90, "50"),
    (70, "Mark setting", "Back the release screw off half a turn and paint-mark its position.", "paint marker",
     None, 20, "60"),
]

CPP9_LINES = [
    "1. Clamp piston rod: clamp the piston rod in the collet fixture. Tool: collet fixture. "
    "Part: 1 piston rod p14532 (base).",
    "2. Fit cup seal: stretch the cup seal over the piston head into its groove. Tool: seal installer. "
    "Part: 1 cup seal p14533. After: 1.",
    "3. Press wiper bushing: press the wiper bushing onto the rod shank. Tool: arbor press. "
    "Part: 1 wiper bushing p14534. After: 1.",
    "4. Fit backup ring: slip the backup ring in behind the cup seal. Tool: seal installer. "
    "Part: 1 backup ring p14535. After: 2.",
    "5. Secure retaining clip: snap the retaining clip into the head groove. Tool: circlip pliers. "
    "Part: 1 retaining clip p14536. After: 3, 4.",
    "6. Gauge check: pass the finished piston through the ring gauge. Tool: ring gauge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: ball-seat release valve BSV2"])
    ws.append(["Note: seat and ball are a matched pair, keep them together."])
    ws.append([])
    for row in BSV2_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 60, 20, 32, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="L", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: chrome-plated pump piston CPP9", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 9)
    pdf.cell(0, 6, "Note: handle the chromed rod with cotton gloves only.", new_x="LMARGIN", new_y="NEXT")
    for line in CPP9_LINES:
        pdf.cell(0, 6, line, new_x="LMARGIN", new_y="NEXT")
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "bsv2-routing.xlsx")
    make_pdf(DOCS / "cpp9-work-instruction.pdf")
