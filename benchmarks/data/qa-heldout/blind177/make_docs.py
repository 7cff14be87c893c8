"""Generate the Excel and Word documents of the blind177 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/pfb3-routing.xlsx (openpyxl, one sheet, title line above an Op-coded step table, times in
seconds) and docs/fdg5-work-instruction.docx (python-docx, heading and a step table, times in minutes).
The Markdown table (bch7) and the numbered plain text (ttu8) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

PFB3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp presser bar", "Clamp the presser bar in the bar vise, flat side up.", "bar vise",
     "1 presser bar p6070 (base)", 15, ""),
    (20, "Press guide bushing", "Press the guide bushing onto the upper end of the bar.", "arbor press",
     "1 guide bushing p6071", 30, "10"),
    (30, "Fit pressure spring", "Compress the pressure spring and slide it over the bar.", "spring compressor",
     "1 pressure spring p6072", 40, "20"),
    (40, "Install retaining ring", "Snap the retaining ring into the groove above the spring.", "ring pliers",
     "1 retaining ring p6061", 20, "30"),
    (50, "Mount lifter cam", "Slide the lifter cam onto the bar and align it with the lifter lever.", "cam alignment gauge",
     "1 lifter cam p6073", 35, "10"),
    (60, "Screw clamp block", "Fit the bar clamp block and tighten the clamp screw.", "torque driver",
     "1 bar clamp block p6074; 1 clamp screw p6075", 45, "40; 50"),
    (70, "Attach presser foot", "Snap the presser foot onto the shank at the lower end of the bar.", "snap fixture",
     "1 snap-on presser foot p6076", 25, "60"),
    (80, "Height check", "Measure the foot lift height with the lever raised.", "height gauge", "", 50, "70"),
]

FDG5_ROWS = [
    ("Step", "Operation", "Description", "Tool", "Parts", "Time (min)", "After"),
    ("1", "Clamp feed bar", "Clamp the feed bar in the feed bar fixture.", "feed bar fixture",
     "1 feed bar p6090 (base)", "0.5", ""),
    ("2", "Press rock shaft", "Press the feed rock shaft into the rear eye of the feed bar.", "shaft press",
     "1 feed rock shaft p6091", "1.5", "1"),
    ("3", "Mount feed dog", "Set the feed dog on the feed bar and drive in both screws.", "torque driver",
     "1 feed dog p6092; 2 M2 screws p6060", "1", "2"),
    ("4", "Fit cam follower", "Push the cam follower onto the front stud of the feed bar.", "follower pliers",
     "1 cam follower p6093", "1", "1"),
    ("5", "Adjust feed height", "Set the feed dog height above the needle plate and lock it.", "height gauge",
     "", "2", "3; 4"),
    ("6", "Lubricate pivots", "Put one drop of oil on each pivot point.", "oil dispenser",
     "1 sewing machine oil p6094", "0.5", "5"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Routing sheet: presser foot bar PFB3"])
    ws.append([])
    for row in PFB3_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Work instruction: feed dog assembly FDG5", level=1)
    doc.add_paragraph("Wear cut-resistant gloves when handling the feed dog teeth.")
    table = doc.add_table(rows=0, cols=len(FDG5_ROWS[0]))
    table.style = "Table Grid"
    for row in FDG5_ROWS:
        cells = table.add_row().cells
        for c, v in zip(cells, row):
            c.text = v
    doc.core_properties.author = "blind177"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "pfb3-routing.xlsx")
    make_docx(DOCS / "fdg5-work-instruction.docx")
