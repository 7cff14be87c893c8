"""Generate the Word and Excel documents of the blind589 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/rct6-assembly.docx (python-docx: heading, a note, Word-numbered paragraphs with Tool:/Part:/After:,
no times) and docs/spc3-routing.xlsx (openpyxl: sheet "Routing", a title in A1, a note in A2, a step table with
Op codes 10-90, Time (s) as numbers and Preceding ops).
The Markdown table (hct8) and the prose plain text (qsc7) in docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

RCT6_PARAS = [
    "Mount tensioner arm: clamp the tensioner arm in the arm fixture, pivot eye to the left. "
    "Tool: arm fixture. Part: 1 tensioner arm p15176 (base).",
    "Press pivot bushing: press the pivot bushing into the arm eye until it sits flush. "
    "Tool: arbor press. Part: 1 pivot bushing p15177. After: 1.",
    "Fit chain roller: set the chain roller on the arm tip and tighten the axle bolt through it. "
    "Tool: torque wrench. Part: 1 chain roller p15178, 1 M8 axle bolt p15179. After: 1.",
    "Hook tension spring: hook the tension spring between the arm and the anchor plate. "
    "Tool: spring hook. Part: 1 tension spring p15164. After: 2.",
    "Set retaining clip: push the pivot pin through the bushing and snap the retaining clip onto its end. "
    "Tool: circlip pliers. Part: 1 retaining clip p15165. After: 3, 4.",
    "Function check: swing the arm through its full travel and check the spring pulls the roller back. "
    "Tool: spring scale. After: 5.",
]

SPC3_ROWS = [
    ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops"),
    (10, "Load carrier hub", "Place the carrier hub on the press table, sprocket face up.", "press table",
     "1 carrier hub p15168 (base)", 20, None),
    (20, "Press carrier bearing", "Press the carrier bearing into the hub bore.", "arbor press",
     "1 carrier bearing p15169", 50, "10"),
    (30, "Fit bearing circlip", "Set the circlip in the groove above the bearing.", "circlip pliers",
     "1 circlip p15170", 25, "20"),
    (40, "Insert cush rubbers", "Push the six cush drive rubbers into the hub pockets.", "rubber mallet",
     "6 cush drive rubbers p15171", 60, "10"),
    (50, "Fit spacer sleeve", "Slide the spacer sleeve through the bearing from the wheel side.", "sleeve drift",
     "1 spacer sleeve p15173", 30, "30"),
    (60, "Mount rear sprocket", "Place the rear sprocket on the carrier studs over the rubbers.", "sprocket locator",
     "1 rear sprocket p15174", 35, "40; 50"),
    (70, "Torque sprocket nuts", "Run on the six nuts and torque them to 50 Nm in a cross pattern.", "torque wrench",
     "6 sprocket nuts p15172", 80, "60"),
    (80, "Fit dust seal", "Drive the dust seal into the hub face on the wheel side.", "seal driver",
     "1 dust seal p15175", 30, "70"),
    (90, "Runout check", "Spin the carrier on the mandrel and measure the sprocket runout.", "dial indicator",
     None, 45, "80"),
]


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Roller chain tensioner RCT6 — assembly instruction", level=1)
    doc.add_paragraph("Note: grease the pivot bushing bore before pressing.")
    for text in RCT6_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind589"
    doc.save(str(path))


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    wb = Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws["A1"] = "Routing sheet: rear sprocket carrier SPC3"
    ws["A1"].font = Font(bold=True, size=13)
    ws["A2"] = "Revision: D"
    for i, row in enumerate(SPC3_ROWS):
        ws.append(list(row))
        if i == 0:
            for cell in ws[ws.max_row]:
                cell.font = Font(bold=True)
    for col, width in zip("ABCDEFG", (6, 24, 60, 18, 34, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_docx(DOCS / "rct6-assembly.docx")
    make_xlsx(DOCS / "spc3-routing.xlsx")
