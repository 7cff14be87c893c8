"""Generate the Excel document of the blind516 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/sps8-spool-shaft.xlsx (openpyxl: title row, note row, a step table with op codes 10-80,
times in seconds under a `Time (s)` header, `Preceding ops` column). The Markdown table (dkn4) and the
numbered plain-text instruction (rdk2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SPS8_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Clamp shaft", "Clamp the spool shaft in the shaft vise, pinion end up.", "shaft vise",
     "1 spool shaft p13950 (base)", 15, ""),
    (20, "Press lower bearing", "Press the lower ball bearing onto the shaft shoulder.", "arbor press",
     "1 ball bearing p13951", 35, "10"),
    (30, "Fit pinion gear", "Slide the pinion gear over the shaft until it rests on the bearing.", "pinion sleeve",
     "1 pinion gear p13952", 40, "20"),
    (40, "Install E-clips", "Snap the two E-clips into the shaft grooves.", "E-clip applicator",
     "2 E-clips p13953", 25, "30"),
    (50, "Press shaft seal", "Press the shaft seal over the top end of the shaft.", "arbor press",
     "1 shaft seal p13954", 30, "10"),
    (60, "Mount retainer plate", "Mount the retainer plate and drive in the two screws.", "torque driver",
     "1 retainer plate p13955; 2 M2 screws p13946", 45, "40; 50"),
    (70, "Insert oscillation pin", "Push the oscillation pin through the cross bore.", "pin punch",
     "1 oscillation pin p13956", 20, "60"),
    (80, "Runout check", "Spin the shaft between centres and measure the runout.", "dial indicator", "", 60, "70"),
]


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "SPS8"
    ws.append(["Routing sheet: spool shaft SPS8"])
    ws.append(["Spinning reel main shaft, size 2500. Rev. B."])
    ws.append([])
    for row in SPS8_ROWS:
        ws.append(list(row))
    wb.properties.creator = "blind516"
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "sps8-spool-shaft.xlsx")
