"""Generate the Excel and Word documents of the blind651 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ppr7-routing.xlsx (openpyxl: a title row, a note row, one step table with op codes 10-70,
times in seconds, a Preceding ops column) and docs/lpc2-assembly.docx (python-docx: a heading, a note
paragraph and numbered work-instruction paragraphs with After fields, no times).
The Markdown table (tec3) and the prose plain-text instruction (mpb2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PPR7_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
PPR7_ROWS = [
    (10, "Load plunger shaft", "Place the stainless plunger shaft in the V-block nest.", "V-block nest",
     "1 plunger shaft p16206 (base)", 15, None),
    (20, "Fit piston seal", "Roll the PTFE piston seal onto the shaft tip.", "seal cone",
     "1 piston seal p16207", 40, 10),
    (30, "Grease seal", "Apply a thin film of silicone grease around the piston seal.", "grease dispenser",
     "1 silicone grease p16208", 25, 20),
    (40, "Press stop washer", "Press the stop washer onto the shaft shoulder until it bottoms.", "arbor press",
     "1 stop washer p16209", 30, 10),
    (50, "Fit return spring", "Slide the return spring over the shaft until it sits on the stop washer.",
     "spring hook", "1 return spring p16210", 20, 40),
    (60, "Mount plunger button", "Push the plunger button onto the shaft end and lock it with the set screw.",
     "torque driver", "1 plunger button p16211; 1 set screw p16212", 35, "30; 50"),
    (70, "Check stroke length", "Press the button down and measure the stroke with the dial gauge.",
     "dial gauge", "", 50, 60),
]

LPC2_PARAS = [
    "Clamp collar shell: clamp the collar shell in the collar fixture. Tool: collar fixture. "
    "Part: 1 collar shell p16213 (base).",
    "Insert locking cam: set the locking cam into the recess of the shell. Tool: ESD tweezers. "
    "Part: 1 locking cam p16214. After: 1.",
    "Fit cam spring: hook the cam spring between the cam and the shell post. Tool: spring hook. "
    "Part: 1 cam spring p16215. After: 2.",
    "Press ejector sleeve: press the ejector sleeve into the shell bore. Tool: arbor press. "
    "Part: 1 ejector sleeve p16216. After: 1.",
    "Screw cover plate: close the shell with the cover plate and drive in the two screws. Tool: torque driver. "
    "Part: 1 cover plate p16217, 2 pan-head screws p16205. After: 3, 4.",
    "Lock test: turn the collar to the locked position on the shaft gauge and check that it holds. "
    "Tool: lock gauge. After: 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "PPR7 routing"
    ws.append(["Routing sheet: piston plunger PPR7"])
    ws.append(["Plunger bench 2. Handle the seals with clean gloves only."])
    ws.append([])
    ws.append(list(PPR7_HEADER))
    for row in PPR7_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 22, 70, 20, 46, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Locking ejector collar LPC2 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the cam springs in the covered tray until use.")
    for text in LPC2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind651"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "ppr7-routing.xlsx")
    make_docx(DOCS / "lpc2-assembly.docx")
