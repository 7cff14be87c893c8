"""Generate the Word and Excel documents of the blind386 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/esm19-assembly.docx (python-docx, heading, a note and Word-numbered paragraphs, no times) and
docs/rbv63-routing.xlsx (openpyxl, a title, a note and a step table with op codes 10-70, times in minutes).
The Markdown table (grv82) and the numbered plain-text instruction (pzi35) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

ESM19_PARAS = [
    "Mount module housing: place the module housing in the assembly fixture. Tool: assembly fixture. "
    "Part: 1 module housing p11792 (base).",
    "Insert circuit board: slide the spark circuit board into the housing guides. Tool: ESD tweezers. "
    "Part: 1 spark circuit board p11793. After: 1.",
    "Fit battery holder: screw the battery holder to the housing back wall. Tool: torque driver. "
    "Part: 1 AA battery holder p11794, 2 M3 screws p11795. After: 1.",
    "Solder battery wires: solder the two battery holder wires to the board pads. Tool: soldering iron. After: 2, 3.",
    "Connect ignition leads: crimp the four ignition leads onto the output terminals. Tool: crimping pliers. "
    "Part: 4 ignition leads p11791. After: 4.",
    "Snap front cover: snap the front cover with the push button window onto the housing. Tool: snap fixture. "
    "Part: 1 front cover p11796. After: 5.",
    "Spark test: fit a test battery, press the button and check a spark at all four lead ends. Tool: spark tester. "
    "After: 6.",
]

RBV63_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (min)", "Preceding ops"),
    (10, "Clamp valve body", "Clamp the rotisserie valve body in the valve fixture", "valve fixture",
     "1 rotisserie valve body p11797 (base)", 0.5, None),
    (20, "Insert valve cone", "Press the greased tapered valve cone into the body bore", "cone press",
     "1 tapered valve cone p11781", 1, 10),
    (30, "Mount magnet unit", "Screw the flame-failure magnet unit to the body flange", "torque driver",
     "1 flame-failure magnet unit p11798; 2 M4 screws p11785", 1.5, 10),
    (40, "Fit return spring", "Set the return spring on the cone shank", "spring pliers",
     "1 return spring p11782", 0.5, 20),
    (50, "Attach thermocouple", "Thread the thermocouple into the magnet unit and tighten the nut", "open-end wrench",
     "1 thermocouple p11799", 1, 30),
    (60, "Press control knob", "Press the control knob onto the valve stem", "knob press",
     "1 control knob p11786", 0.5, "40; 50"),
    (70, "Leak test", "Check the valve and the thermocouple joint for leaks under air pressure", "leak tester",
     None, 2, 60),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Electronic spark igniter ESM19 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear an ESD wrist strap while handling the circuit board.")
    for text in ESM19_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind386"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "RBV63"
    ws["A1"] = "Work instruction: rotisserie burner valve RBV63"
    ws["A1"].font = Font(bold=True, size=14)
    ws["A2"] = "Note: test every valve at 50 mbar."
    for r, row in enumerate(RBV63_ROWS, start=4):
        for c, value in enumerate(row, start=1):
            cell = ws.cell(row=r, column=c, value=value)
            if r == 4:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 22, 60, 18, 50, 11, 14)):
        ws.column_dimensions[col].width = width
    wb.properties.creator = "blind386"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "esm19-assembly.docx")
    make_xlsx(DOCS / "rbv63-routing.xlsx")
