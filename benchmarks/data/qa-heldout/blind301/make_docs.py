"""Generate the Word document of the blind301 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/epd6-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: the steps run in document order). The Markdown table (pba8), the CSV routing
sheet (hpc2) and the numbered plain-text instruction (plu7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

EPD6_PARAS = [
    "Mount gearbox housing: clamp the planetary gearbox housing in the assembly fixture. "
    "Tool: assembly fixture. Part: 1 gearbox housing p10374 (base).",
    "Fit pitch motor: set the pitch motor on the gearbox input flange and tighten the four bolts. "
    "Tool: torque wrench. Part: 1 pitch motor p10375, 4 M12 bolts p10372.",
    "Press output pinion: press the output pinion onto the gearbox output shaft. "
    "Tool: hydraulic press. Part: 1 output pinion p10376.",
    "Connect encoder: mount the absolute encoder on the motor's rear shaft and plug in its cable. "
    "Tool: ESD screwdriver. Part: 1 absolute encoder p10377.",
    "Fill gear oil: fill the gearbox with gear oil up to the sight glass mark. Tool: oil dispenser.",
    "Run test: run the drive in both directions and record current and noise. Tool: drive test stand.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Electric pitch drive EPD6 — assembly instruction", level=1)
    doc.add_paragraph("Note: the pitch motor weighs 38 kg; use the hoist to lift it.")
    for text in EPD6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind301"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "epd6-assembly.docx")
