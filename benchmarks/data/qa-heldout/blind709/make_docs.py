"""Generate the Word and Excel documents of the blind709 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/ksc2-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: document order) and docs/fpj7-routing.xlsx (openpyxl, a title line and a step table
with op codes 10-80, times in seconds, an After column). The Markdown table (krs5) and the prose
instruction (ppa6) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

KSC2_PARAS = [
    "Mount spring plate: clamp the spring plate in the leg fixture. Tool: leg fixture. "
    "Part: 1 spring plate p17167 (base).",
    "Rivet hanger post: set the hanger post into the plate hole and rivet it. Tool: rivet press. "
    "Part: 1 hanger post p17168.",
    "Hook inner spring: hook the inner spring onto the hanger post. Tool: spring puller. "
    "Part: 1 inner spring p17169.",
    "Hook outer spring: hook the outer spring over the inner spring. Tool: spring puller. "
    "Part: 1 outer spring p17175.",
    "Fit spring sleeve: slide the rubber sleeve over both springs. Tool: sleeve cone. "
    "Part: 1 rubber sleeve p17176.",
    "Check preload: pull the spring pack to its mark and read the preload. Tool: spring scale.",
]

FPJ7_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "After"),
    (10, "Load peg body", "Place the footpeg body in the peg nest", "peg nest",
     "1 footpeg body p17170 (base)", 20, None),
    (20, "Insert detent ball", "Drop the detent ball into the bore of the peg body", "magnetic pick",
     "1 detent ball p17171", 15, "10"),
    (30, "Fit detent spring", "Push the detent spring down on top of the ball", "magnetic pick",
     "1 detent spring p17172", 18, "20"),
    (40, "Press pivot bushings", "Press the two pivot bushings into the peg clevis", "arbor press",
     "2 pivot bushings p17161", 45, "10"),
    (50, "Insert pivot pin", "Slide the pivot pin through the clevis and the mounting bracket", "alignment drift",
     "1 footpeg pivot pin p17173", 30, "30, 40"),
    (60, "Fit retaining clip", "Snap the retaining clip into the groove of the pin", "circlip pliers",
     "1 retaining clip p17174", 12, "50"),
    (70, "Grease pivot", "Grease the pivot through the grease nipple", "grease gun",
     "1 lithium grease p17162", 20, "60"),
    (80, "Fold test", "Fold the peg up and down ten times and check that the detent holds", "detent force gauge",
     None, 25, "70"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Kickstand spring pack KSC2 — assembly instruction", level=1)
    for text in KSC2_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind709"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Footpeg pivot pin assembly FPJ7"])
    ws.append([])
    for row in FPJ7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "ksc2-assembly.docx")
    make_xlsx(DOCS / "fpj7-routing.xlsx")
