"""Generate the Excel and Word documents of the blind368 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/cpi4-routing.xlsx (openpyxl, title rows, a step table with op codes 10-80, times in
seconds, a Total row) and docs/rbk2-assembly.docx (python-docx, heading, a note and numbered
paragraphs, no times). The Markdown table (brl6) and the prose text (cpc8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

CPI4_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load port body", "Place the port body in the port nest, flange up.", "port nest",
     "1 port body p11488 (base)", 15, None),
    (20, "Insert power pins", "Press the two power pins into the body until they bottom.", "pin press",
     "2 power pins p11489", 40, "10"),
    (30, "Insert signal pins", "Press the three signal pins into the small cavities.", "pin press",
     "3 signal pins p11490", 45, "10"),
    (40, "Crimp wire harness", "Crimp the harness leads to the pin tails.", "crimp tool",
     "1 wire harness p11491", 60, "20; 30"),
    (50, "Fit sealing gasket", "Seat the sealing gasket in the flange groove.", "seal pusher",
     "1 sealing gasket p11492", 30, "10"),
    (60, "Mount flange", "Fit the port flange and drive in the two screws.", "torque driver",
     "1 port flange p11493; 2 M3 pan-head screws p11487", 50, "40; 50"),
    (70, "Hi-pot test", "Run the withstand voltage test between power pins and signal pins.", "hi-pot tester",
     None, 90, "60"),
    (80, "Apply QR label", "Print the QR label and stick it on the flange.", "label printer",
     "1 QR label p11494", 20, "70"),
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Charging port insert CPI4 — routing sheet"
    ws["A1"].font = Font(bold=True, size=13)
    ws.append([])
    for row in CPI4_ROWS:
        ws.append(list(row))
    for c in ws[3]:
        c.font = Font(bold=True)
    ws.append(["Total", None, None, None, None, sum(r[5] for r in CPI4_ROWS[1:]), None])
    for col, w in zip("ABCDEFG", (6, 22, 58, 16, 44, 10, 14)):
        ws.column_dimensions[col].width = w
    wb.properties.creator = "blind368"
    wb.save(str(path))


RBK2_PARAS = [
    "Mount lock base: clamp the lock base in the latch fixture. Tool: latch fixture. "
    "Part: 1 lock base p11495 (base).",
    "Press lock cylinder: press the lock cylinder into the bore of the lock base. Tool: arbor press. "
    "Part: 1 lock cylinder p11483. After: 1.",
    "Fit locking hook: set the locking hook on the base and drive the roll pin through its pivot. Tool: pin punch. "
    "Part: 1 locking hook p11496, 1 roll pin p11485. After: 1.",
    "Hook torsion spring: hook the torsion spring between the locking hook and the base. Tool: spring hook. "
    "Part: 1 torsion spring p11497. After: 3.",
    "Close cover: fit the cover plate over cylinder and hook and drive in the two screws. Tool: torque driver. "
    "Part: 1 cover plate p11486, 2 M3 pan-head screws p11487. After: 2, 4.",
    "Key lock test: lock and unlock with the key and check that the hook catches the battery rail. "
    "Tool: latch gauge. After: 5.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Rack battery lock RBK2 — assembly instruction", level=1)
    doc.add_paragraph("Note: check the key number against the order before you start.")
    for text in RBK2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind368"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "cpi4-routing.xlsx")
    make_docx(DOCS / "rbk2-assembly.docx")
