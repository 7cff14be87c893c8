"""Generate the Word and Excel documents of the blind249 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tcc5-assembly.docx (python-docx, heading and numbered paragraphs, no times) and
docs/icb3-routing.xlsx (openpyxl, one routing sheet, op codes 10-80, times in seconds).
The Markdown table (sbh8) and the numbered plain-text instruction (rbh2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TCC5_PARAS = [
    "Mount case shell: clamp the case shell in the case fixture, hinge side back. Tool: case fixture. "
    "Part: 1 case shell p2994 (base).",
    "Insert charging coil: press the charging coil into the floor of the case. Tool: coil press. "
    "Part: 1 charging coil p2988. After: 1.",
    "Fit USB-C socket: press the USB-C socket into the opening at the case front. Tool: socket press. "
    "Part: 1 USB-C socket p2995. After: 1.",
    "Solder socket leads: solder the coil and socket leads together on the contact strip. Tool: soldering iron. "
    "After: 2, 3.",
    "Fit case lid: hang the lid on the hinge and close it until it latches. Tool: case fixture. "
    "Part: 1 case lid p2996. After: 4.",
    "Charging test: put a test handle in the case, plug in USB-C and check the charging current. "
    "Tool: charge tester. After: 5.",
]

ICB3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Place base housing", "Place the base housing in the assembly nest", "assembly nest",
     "1 base housing p2987 (base)", 15, ""),
    (20, "Insert charging coil", "Press the charging coil into the coil seat", "coil press",
     "1 charging coil p2988", 35, "10"),
    (30, "Fit ferrite plate", "Press the ferrite plate under the coil", "coil press",
     "1 ferrite plate p2989", 25, "20"),
    (40, "Mount driver board", "Set the driver board on its posts and drive in the two screws", "torque driver",
     "1 driver board p2990; 2 M2 screws p2985", 40, "10"),
    (50, "Solder coil leads", "Solder the coil leads to the driver board", "soldering iron", "", 45, "30; 40"),
    (60, "Route mains cable", "Lay the mains cable through the cable channel and clip it in", "cable hook",
     "1 mains cable p2991", 50, "40"),
    (70, "Snap top cover", "Snap the top cover onto the base housing", "snap fixture",
     "1 top cover p2993", 20, "50; 60"),
    (80, "Charging test", "Set a test handle on the base and check the charging current", "charge tester",
     "", 90, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Travel charger case TCC5 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the charging coil by its edges only.")
    for text in TCC5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind249"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: inductive charging base ICB3"])
    ws.append([])
    for row in ICB3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "tcc5-assembly.docx")
    make_xlsx(DOCS / "icb3-routing.xlsx")
