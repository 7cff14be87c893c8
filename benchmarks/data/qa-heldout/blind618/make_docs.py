"""Generate the Word and Excel documents of the blind618 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/htl3-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/ita8-routing.xlsx (openpyxl, one sheet, a title row and a
step table, times in seconds, op codes 10-70 with predecessors).
The Markdown table (hrj4) and the numbered plain-text instruction (tsj5) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

HTL3_PARAS = [
    "Seat lock body: place the lock body in the headrest fixture. Tool: headrest fixture. "
    "Part: 1 lock body p15673 (base).",
    "Press friction bushing: press one friction bushing into the lock body bore. Tool: arbor press. "
    "Part: 1 friction bushing p15661.",
    "Insert locking pawl: drop the locking pawl into its slot in the lock body. Tool: tweezers. "
    "Part: 1 locking pawl p15674.",
    "Hook pawl spring: hook the pawl spring onto the pawl pin. Tool: spring hook. "
    "Part: 1 pawl spring p15675.",
    "Close cover plate: put the cover plate on and drive in the three screws. Tool: torque screwdriver. "
    "Part: 1 cover plate p15676, 3 M3 screws p15677.",
    "Release function check: press the release button ten times and check the pawl snaps back each time. "
    "Tool: test gauge.",
]

ITA8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    (10, "Mount arm base", "Put the arm base on the arm fixture and lock it", "arm fixture",
     "1 arm base p15666 (base)", 25, ""),
    (20, "Press pivot bearing", "Press the pivot bearing into the arm base", "arbor press",
     "1 pivot bearing p15667", 40, "10"),
    (30, "Hook gas spring", "Hook the gas spring onto the lower spring pin of the base", "spring compressor",
     "1 gas spring p15668", 55, "10"),
    (40, "Join upper arm", "Set the upper arm on the pivot and fasten it with two clamp screws", "torque wrench",
     "1 upper arm p15669; 2 M5 clamp screws p15665", 50, "20; 30"),
    (50, "Route suction hose", "Lay the suction hose in the arm channel and close the four hose clips",
     "hose clip pliers", "1 suction hose p15670; 4 hose clips p15671", 70, "40"),
    (60, "Mount tray holder", "Fasten the tray holder on the arm end", "torque wrench",
     "1 tray holder p15672", 35, "40"),
    (70, "Load test", "Hang the 2 kg test weight on the tray holder and check the arm does not drift",
     "test weight set", "", 60, "50; 60"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Headrest tilt lock HTL3 — assembly instruction", level=1)
    doc.add_paragraph("Note: the pawl spring is under tension, wear safety glasses.")
    for text in HTL3_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind618"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "ITA8"
    ws.append(["Routing sheet: instrument tray arm ITA8"])
    ws.append([])
    for row in ITA8_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "htl3-assembly.docx")
    make_xlsx(DOCS / "ita8-routing.xlsx")
