"""Generate the Word and Excel documents of the blind222 held-out set (run from this folder).

    /path/to/.venv/bin/python make_docs.py

Writes docs/fld9-routing.xlsx (openpyxl: a title row, a note row, one step table with op codes
10-80, times in seconds, a "Preceding ops" column) and docs/exs5-assembly.docx (python-docx: a
heading, a note and numbered work-instruction paragraphs, no times and no predecessors, so the
steps follow document order). The Markdown table (wwl6) and the numbered plain text (bll4) in
docs/ are written by hand.
"""

from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

FLD9_HEADER = ("Op", "Operation", "Description", "Tool", "Parts", "Time (s)", "Preceding ops")
FLD9_ROWS = [
    (10, "Load housing", "Set the die-cast housing face-up in the housing nest.", "housing nest",
     "1 die-cast housing p8187 (base)", 15, None),
    (20, "Mount LED module", "Spread thermal paste on the heat-sink face and screw the LED module down "
     "with its captive screws.", "torque driver", "1 LED module p8188", 70, "10"),
    (30, "Insert gasket", "Roll the silicone gasket into the front groove of the housing.", "gasket roller",
     "1 silicone gasket p8190", 40, "20"),
    (40, "Install driver", "Fit the LED driver in the rear compartment and fasten it.", "torque driver",
     "1 LED driver p8189", 55, "10"),
    (50, "Fit cable gland", "Screw the cable gland into the rear compartment and connect the mains cable "
     "to the driver terminal.", "gland spanner", "1 cable gland p8186", 65, "40"),
    (60, "Fit front glass", "Lay the tempered glass front on the gasket and clamp the frame ring down with "
     "the six M4 screws.", "torque driver", "1 tempered glass front p8191; 6 M4 screws p8185", 80, "30; 50"),
    (70, "Attach mounting bracket", "Bolt the U-shaped mounting bracket to both housing sides.",
     "ratchet wrench", "1 mounting bracket p8192", 45, "60"),
    (80, "Leak test", "Pressurise the closed housing and check the pressure decay against the limit.",
     "leak tester", None, 120, "70"),
]

EXS5_PARAS = [
    "Mount sign housing: clamp the sign housing in the assembly fixture, open side up. "
    "Tool: assembly fixture. Part: 1 sign housing p8197 (base).",
    "Fit LED board: screw the LED board to the back plate of the housing. "
    "Tool: torque driver. Part: 1 LED board p8181.",
    "Install emergency driver: fasten the LED driver next to the board and plug the board cable into it. "
    "Tool: torque driver. Part: 1 LED driver p8189.",
    "Connect battery pack: plug the battery pack lead into the driver and clip the pack into its holder. "
    "Tool: connector pliers. Part: 1 battery pack p8198.",
    "Insert pictogram panel: slide the running-man pictogram panel into the front frame. "
    "Tool: assembly fixture. Part: 1 pictogram panel p8199.",
    "Emergency light test: switch the mains off and measure the illuminance of the pictogram on battery. "
    "Tool: lux meter.",
]


def make_xlsx(path: Path) -> None:
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    ws.title = "FLD9 routing"
    ws.append(["Routing sheet: LED floodlight FLD9"])
    ws.append(["Line 4, IP66 housing assembly. Torque values on the station card."])
    ws.append([])
    ws.append(list(FLD9_HEADER))
    for row in FLD9_ROWS:
        ws.append(list(row))
    for col, width in zip("ABCDEFG", (6, 24, 70, 18, 44, 10, 14)):
        ws.column_dimensions[col].width = width
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Emergency exit sign EXS5 — assembly instruction", level=1)
    doc.add_paragraph("Note: the battery pack is delivered charged; do not short its leads.")
    for text in EXS5_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind222"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_xlsx(DOCS / "fld9-routing.xlsx")
    make_docx(DOCS / "exs5-assembly.docx")
