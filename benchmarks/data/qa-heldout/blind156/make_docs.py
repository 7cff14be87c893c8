"""Generate the Word document of the blind156 held-out set (run from this folder).

    /work/wt/lead/.venv/bin/python make_docs.py

Writes docs/syp6-assembly.docx (python-docx, heading and numbered paragraphs, no times, no
predecessors: the steps run in document order). The Markdown table (btf4) and the CSV routing
sheet (kcp2) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

SYP6_PARAS = [
    "Mount pump housing: clamp the pump housing in the pump fixture. Tool: pump fixture. "
    "Part: 1 pump housing p9321 (base).",
    "Insert diaphragm: lay the diaphragm into the housing recess. Tool: assembly pliers. "
    "Part: 1 diaphragm p9322.",
    "Fit check valves: press the two duckbill check valves into the valve seats. Tool: seal press. "
    "Part: 2 duckbill check valves p9323.",
    "Mount valve plate: set the valve plate on the housing and drive in the four hex screws. Tool: torque wrench. "
    "Part: 1 valve plate p9324, 4 hex screws p9316.",
    "Attach gas motor: bolt the gas motor to the housing flange. Tool: torque wrench. "
    "Part: 1 gas motor p9325.",
    "Fit barb fittings: screw the two hose barb fittings into the syrup ports. Tool: fitting wrench. "
    "Part: 2 barb fittings p9326.",
    "Prime test: run the pump on CO2 and check the syrup flow at the outlet. Tool: flow test rig.",
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Syrup pump SYP6 — assembly instruction", level=1)
    doc.add_paragraph("Note: keep the syrup ports capped until the barb fittings are fitted.")
    for text in SYP6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind156"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "syp6-assembly.docx")
