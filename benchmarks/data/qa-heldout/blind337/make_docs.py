"""Generate the Excel and Word documents of the blind337 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/tcn8-routing.xlsx (openpyxl, a title line and a routing table with op codes 10-90,
times in seconds) and docs/tdc3-assembly.docx (python-docx, heading and numbered paragraphs,
no times). The Markdown table (qcs5) and the prose text (hdp2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TCN8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load coupler body", "Place the coupler body in the nest fixture, thread end down.", "nest fixture",
     "1 coupler body p10968 (base)", 15, ""),
    (20, "Insert check valve", "Push the check valve cartridge into the body bore until it stops.", "valve inserter",
     "1 check valve p10969", 30, "10"),
    (30, "Fit valve O-ring", "Fit the O-ring onto the check valve seat.", "O-ring pick",
     "1 O-ring 19x2 p10963", 25, "20"),
    (40, "Fit backup rings", "Place the two PTFE backup rings in the groove of the body.", "O-ring pick",
     "2 backup rings p10970", 35, "10"),
    (50, "Tighten sleeve nut", "Run the sleeve nut onto the body thread and tighten it to 45 N·m.", "torque wrench",
     "1 sleeve nut p10971", 50, "30; 40"),
    (60, "Press retaining ring", "Press the retaining ring into the nut groove.", "ring press",
     "1 retaining ring p10972", 20, "50"),
    (70, "Leak test", "Pressurise the coupler to 300 bar and hold for 30 s.", "leak test rig", "", 90, "60"),
    (80, "Laser marking", "Mark the part number and date code on the sleeve nut.", "laser marker", "", 40, "60"),
    (90, "Final inspection", "Check the thread, the marking and the leak test record.", "thread gauge", "", 30, "70; 80"),
]

TDC3_PARAS = [
    "Load cap shell: put the cap shell in the cap fixture, open side up. Tool: cap fixture. "
    "Part: 1 cap shell p10973 (base).",
    "Insert seal disc: press the rubber seal disc into the bottom of the cap. Tool: disc press. "
    "Part: 1 seal disc p10974. After: 1.",
    "Fit tether ring: snap the tether ring over the cap collar. Tool: snap press. "
    "Part: 1 tether ring p10975. After: 1.",
    "Attach tether strap: hook the tether strap into the ring eye and crimp its end. Tool: crimping pliers. "
    "Part: 1 tether strap p10976, 1 crimp ferrule p10977. After: 3.",
    "Pad print logo: print the maker's logo on the cap top. Tool: pad printer. After: 2.",
    "Pull test: pull the strap with 50 N and check that the ring holds. Tool: force gauge. After: 4, 5.",
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: thread-to-connect coupler TCN8"
    for i, row in enumerate(TCN8_ROWS, start=3):
        for j, cell in enumerate(row, start=1):
            if cell != "":
                ws.cell(row=i, column=j, value=cell)
    widths = (6, 22, 60, 18, 30, 10, 14)
    for j, w in enumerate(widths):
        ws.column_dimensions[chr(ord("A") + j)].width = w
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Tethered dust cap TDC3 — assembly instruction", level=1)
    doc.add_paragraph("Note: handle the seal discs with clean gloves only.")
    for text in TDC3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind337"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "tcn8-routing.xlsx")
    make_docx(DOCS / "tdc3-assembly.docx")
