"""Generate the Word and Excel documents of the blind656 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ibh9-assembly.docx (python-docx: heading, a note, Word-numbered paragraphs, no times) and
docs/smv3-routing.xlsx (openpyxl: sheet SMV3 with a title row, a note row and a step table, op codes 10-80,
times in seconds as numbers, a Preceding ops column).
The Markdown table (gbv4) and the prose text (bih5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

IBH9_PARAS = [
    "Seat housing shell: place the housing shell in the housing nest, button opening up. Tool: housing nest. "
    "Part: 1 housing shell p16292 (base).",
    "Insert piezo element: push the piezo element into the shell cavity until the striker faces the opening. "
    "Tool: insertion pliers. Part: 1 piezo element p16293. After: 1.",
    "Fit button spring: drop the button spring onto the piezo striker. Tool: spring hook. "
    "Part: 1 button spring p16294. After: 2.",
    "Route ground wire: lay the ground wire in the shell channel and clip its eyelet under the tab. "
    "Tool: wire tweezers. Part: 1 ground wire p16295. After: 1.",
    "Snap push button: press the push button over the spring until it snaps into the shell. Tool: snap press. "
    "Part: 1 push button p16296. After: 3, 4.",
    "Twist on bezel ring: turn the bezel ring onto the shell thread until it stops. Tool: bezel wrench. "
    "Part: 1 bezel ring p16297. After: 5.",
    "Spark test: press the button five times and check for a spark at the electrode gap. "
    "Tool: spark gap gauge. After: 6.",
]

SMV3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp valve body", "Clamp the valve body in the valve fixture", "valve fixture",
     "1 valve body p16287 (base)", 20, ""),
    (20, "Fit stem O-rings", "Roll both O-rings onto the valve stem", "O-ring cone",
     "2 stem O-rings p16288", 35, "10"),
    (30, "Insert valve stem", "Push the stem with its O-rings into the body bore", "arbor press",
     "1 valve stem p16289", 30, "20"),
    (40, "Install orifice", "Screw the gas orifice into the outlet port", "torque screwdriver",
     "1 gas orifice p16283", 40, "10"),
    (50, "Fit stem bonnet", "Place the stem bonnet and drive in the two screws", "torque screwdriver",
     "1 stem bonnet p16290; 2 M4 screws p16285", 45, "30; 40"),
    (60, "Connect thermocouple", "Screw the thermocouple nut into the safety magnet port", "open-end wrench",
     "1 thermocouple p16291", 50, "50"),
    (70, "Press control knob", "Press the control knob onto the stem", "knob press",
     "1 control knob p16286", 15, "50"),
    (80, "Leak test", "Pressurize the valve and check the stem and thermocouple port for leaks", "leak tester",
     "", 90, "60; 70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Igniter button housing IBH9 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the piezo element by its body only, never by the striker.")
    for text in IBH9_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind656"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "SMV3"
    ws.append(["Smoker box burner valve SMV3 - routing sheet"])
    ws["A1"].font = Font(bold=True, size=13)
    ws.append(["Note: use the new O-ring lot from bin 4."])
    ws.append([])
    for row in SMV3_ROWS:
        ws.append(list(row))
    for cell in ws[4]:
        cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 40, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ibh9-assembly.docx")
    make_xlsx(DOCS / "smv3-routing.xlsx")
