"""Generate the Excel and PDF documents of the blind603 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/td318-routing.xlsx (openpyxl, two title lines above a routing table with op codes
10-80, times in seconds, preceding ops) and docs/bt66-work-instruction.pdf (fpdf2, a heading, a
note and numbered work-instruction lines with Tool/Part/Time/After, times in s and min).
The Markdown table (bw207) and the prose text (fb52) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

TD318_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
TD318_ROWS = [
    (10, "Load tension stud", "Place the threaded tension stud in the dial nest, thread up.", "dial nest",
     "1 tension stud p15409 (base)", 15, ""),
    (20, "Stack tension discs", "Slide both tension discs onto the stud, convex faces together.", "disc arbor",
     "2 tension discs p15410", 25, "10"),
    (30, "Press release pin", "Press the thread release pin into the cross bore of the stud.", "arbor press",
     "1 release pin p15411", 30, "10"),
    (40, "Set tension spring", "Drop the conical tension spring over the discs, wide end down.", "spring hook",
     "1 tension spring p15412", 20, "20"),
    (50, "Hook check spring", "Hook the check spring into the stud slot and load it one turn.", "spring hook",
     "1 check spring p15413", 35, "20"),
    (60, "Fit numbered dial", "Push the numbered dial onto the stud and drive in the set screw.", "torque screwdriver",
     "1 numbered dial p15414; 1 M3 screw p15408", 40, "30; 40"),
    (70, "Calibrate tension", "Turn the dial to 4 and adjust until the thread pull reads 80 cN.", "tension gauge",
     "", 90, "50; 60"),
    (80, "Check release", "Lift the release pin and confirm the pull drops below 5 cN.", "tension gauge",
     "", 15, "70"),
]

BT66_LINES = [
    "1. Clamp dial housing: clamp the dial housing in the dial nest. Tool: dial nest. "
    "Part: 1 dial housing p15418 (base). Time: 20 s.",
    "2. Stack tension discs: place both tension discs on the housing post. Tool: disc arbor. "
    "Part: 2 tension discs p15410. Time: 30 s. After: 1.",
    "3. Insert tension spring: drop the tension spring over the discs. Tool: spring hook. "
    "Part: 1 tension spring p15412. Time: 25 s. After: 2.",
    "4. Press adjusting knob: press the adjusting knob onto the housing shaft. Tool: arbor press. "
    "Part: 1 adjusting knob p15419. Time: 1 min. After: 1.",
    "5. Lock knob screw: drive the M3 screw through the knob hub. Tool: torque screwdriver. "
    "Part: 1 M3 screw p15408. Time: 40 s. After: 4.",
    "6. Zero the dial: turn the knob to the zero mark and set the bobbin pull with the gauge. "
    "Tool: tension gauge. Time: 2 min. After: 3, 5.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: thread tension dial TD318"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Front-mounted dial, 0-9 scale. Line 3, dial cell."
    for c, value in enumerate(TD318_HEADER, start=1):
        ws.cell(row=4, column=c, value=value).font = Font(bold=True)
    for r, row in enumerate(TD318_ROWS, start=5):
        for c, value in enumerate(row, start=1):
            ws.cell(row=r, column=c, value=value if value != "" else None)
    for col, width in zip("ABCDEFG", (6, 22, 60, 20, 40, 9, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_pdf(path: Path) -> None:
    from fpdf import FPDF

    pdf = FPDF(orientation="P", format="A4")
    pdf.add_page()
    pdf.set_font("Helvetica", "B", 14)
    pdf.cell(0, 10, "Work instruction: bobbin tension dial BT66", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", "", 10)
    pdf.cell(0, 7, "Note: keep the tension discs free of oil.", new_x="LMARGIN", new_y="NEXT")
    pdf.ln(2)
    pdf.set_font("Helvetica", "", 8)
    for line in BT66_LINES:
        pdf.cell(0, 6, line, new_x="LMARGIN", new_y="NEXT")
    pdf.output(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "td318-routing.xlsx")
    make_pdf(DOCS / "bt66-work-instruction.pdf")
