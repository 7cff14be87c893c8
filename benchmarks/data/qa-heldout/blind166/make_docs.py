"""Generate the Word and Excel documents of the blind166 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ipc2-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/rcl5-routing.xlsx (openpyxl, one sheet, op codes 10-80,
times in seconds, preceding ops). The Markdown table (dcc4) and the numbered text (fsh6) in docs/
are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

IPC2_PARAS = [
    "Mount clamp jaw: clamp the cast clamp jaw in the bench vise. Tool: bench vise. "
    "Part: 1 clamp jaw p9980 (base).",
    "Press thread insert: press the brass thread insert into the jaw boss. Tool: arbor press. "
    "Part: 1 thread insert p9981.",
    "Screw in clamping spindle: turn the clamping spindle through the thread insert. Tool: spindle wrench. "
    "Part: 1 clamping spindle p9982.",
    "Fit pressure pad: snap the rubber pressure pad onto the spindle tip. Tool: soft mallet. "
    "Part: 1 pressure pad p9985.",
    "Attach pump bracket: fix the pump bracket to the jaw with four screws. Tool: torque driver. "
    "Part: 1 pump bracket p9983, 4 M2.5 screws p9967.",
    "Fit star knob: press the star knob onto the spindle end. Tool: arbor press. "
    "Part: 1 star knob p9984.",
    "Load test: clamp the assembly on a test pole and hang a 20 kg load from the bracket. Tool: load tester.",
]

RCL5_ROWS = [
    ("Product", "Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    ("roller clamp RCL5", 10, "Load clamp body", "Place the roller clamp body in the clamp fixture.",
     "clamp fixture", "1 roller clamp body p9970 (base)", 15, None),
    ("roller clamp RCL5", 20, "Insert roller wheel", "Snap the roller wheel into the ramp track.",
     "roller press", "1 roller wheel p9971", 30, "10"),
    ("roller clamp RCL5", 30, "Press axle pin", "Press the axle pin through the wheel hub.",
     "arbor press", "1 axle pin p9972", 25, "20"),
    ("roller clamp RCL5", 40, "Fit tube retainers", "Clip the two tube retainers into the body slots.",
     "retainer pliers", "2 tube retainers p9973", 40, "10"),
    ("roller clamp RCL5", 50, "Weld end cap", "Weld the end cap onto the open end of the body.",
     "ultrasonic welder", "1 end cap p9974", 50, "30; 40"),
    ("roller clamp RCL5", 60, "Fix luer hook", "Fasten the luer hook to the body with two screws.",
     "electric screwdriver", "1 luer hook p9975; 2 M2.5 screws p9967", 35, "50"),
    ("roller clamp RCL5", 70, "Mark lot number", "Laser-mark the lot number on the body.",
     "laser marker", None, 20, "60"),
    ("roller clamp RCL5", 80, "Flow stop check", "Roll the wheel through its travel and check that the flow stops.",
     "flow bench", None, 60, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("IV pole clamp IPC2 — assembly instruction", level=1)
    doc.add_paragraph("Note: wear safety glasses when pressing.")
    for text in IPC2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind166"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing RCL5"
    for row in RCL5_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ipc2-assembly.docx")
    make_xlsx(DOCS / "rcl5-routing.xlsx")
