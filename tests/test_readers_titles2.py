"""A product title is read by what it holds in every layout (issue 12 §1): descriptions after a dash, formulas in a kind.

Found by people writing process documents:
1. An .xlsx whose A1 was 'Centrifuge rotor CTR9 - swing-out rotor, 6 x 50 ml' over a step table named
   product 'ctr9' (from the file name) with kind 'product': the description after the dash made the
   plain title line too long to count as a title.
2. A Word heading 'Room CO2 sensor CRS7 — assembly instruction' was read as product CO2 (kind 'room'),
   with the warning "names CO2 and CRS7; read as product CO2": the first ID-shaped token won, even a
   formula inside the kind.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

import pytest

from assemplanner.knowledge.ingest import read_document
from assemplanner.knowledge.readers.naming import name_line, split_name
from kbtools import cli, cli_json, write

TITLES = [
    ("Centrifuge rotor CTR9 - swing-out rotor, 6 x 50 ml", "CTR9", "centrifuge rotor"),
    ("Orbital shaker OSP5 — 230 V, 4 kg load", "OSP5", "orbital shaker"),
    ("Ball valve bv40 - rev C, DN 25", "bv40", "ball valve"),
    ("Room CO2 sensor CRS7 — assembly instruction", "CRS7", "room CO2 sensor"),
    ("Room CO2 sensor CRS7", "CRS7", "room CO2 sensor"),
]
IDS = [pid + ("-" + str(k) if pid == "CRS7" else "") for k, (_, pid, _) in enumerate(TITLES)]

HEADER = ["Op", "Operation", "Tools", "Time (s)", "After"]
ROWS = [["10", "Fit rotor", "hex key", "20", ""], ["20", "Fit lid", "hand", "5", "10"]]
PROSE = (
    "Fit rotor: place the rotor p1 onto the shaft p2. The shaft is the base part.\n"
    "Fit lid: press the lid p3 onto the rotor p1 by hand.\n"
)
NUMBERED = (
    "1. Fit rotor: place the rotor p1 onto the shaft p2. Tool: hex key. Time: 20 s.\n"
    "2. Fit lid: press the lid p3 onto the rotor p1. Tool: hand. Time: 5 s. After: 1.\n"
)


def md_table() -> str:
    lines = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in ROWS]) + "\n"


def csv_text(title: str) -> str:
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow([title])
    w.writerow(HEADER)
    w.writerows(ROWS)
    return buf.getvalue()


def write_xlsx(path: Path, title: str) -> Path:
    import openpyxl

    path.parent.mkdir(parents=True, exist_ok=True)
    wb = openpyxl.Workbook()
    ws = wb.active
    ws["A1"] = title  # the title right above the step table, as the document writers had it
    ws.append(HEADER)
    for r in ROWS:
        ws.append([int(r[0]), r[1], r[2], int(r[3]), int(r[4]) if r[4] else None])
    wb.save(path)
    return path


def write_docx(path: Path, title: str, heading: bool) -> Path:
    import docx

    path.parent.mkdir(parents=True, exist_ok=True)
    d = docx.Document()
    if heading:
        d.add_heading(title, level=1)
    else:
        d.add_paragraph(title)
    t = d.add_table(rows=len(ROWS) + 1, cols=len(HEADER))
    for r, row in enumerate([HEADER, *ROWS]):
        for c, value in enumerate(row):
            t.cell(r, c).text = value
    d.save(path)
    return path


def write_pdf(path: Path, title: str) -> Path:
    from fpdf import FPDF

    pdf = FPDF()
    pdf.add_page()
    font = Path("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
    if font.exists():
        pdf.add_font("DejaVu", "", str(font))
        pdf.set_font("DejaVu", size=14)
    else:  # the core fonts have no dash but '-'
        pdf.set_font("Helvetica", size=14)
        title = title.replace("—", "-")
    pdf.cell(0, 10, title, new_x="LMARGIN", new_y="NEXT")
    pdf.set_font("Helvetica", size=9)
    with pdf.table() as table:
        for values in [HEADER, *ROWS]:
            row = table.row()
            for c in values:
                row.cell(c)
    pdf.output(str(path))
    return path


def layouts(tmp_path: Path, title: str, stem: str) -> dict[str, Path]:
    """The same title over the same two steps in every layout that reads a title (the file named after the ID)."""
    d = tmp_path / stem
    return {
        "markdown heading": write(d / "heading" / f"{stem}.md", f"# {title}\n\n{md_table()}"),
        "markdown title line": write(d / "line" / f"{stem}.md", f"{title}\n\n{md_table()}"),
        "numbered text": write(d / "numbered" / f"{stem}.txt", f"{title}\n\n{NUMBERED}"),
        "prose": write(d / "prose" / f"{stem}.txt", f"{title}\n\n{PROSE}"),
        "csv": write(d / "csv" / f"{stem}.csv", csv_text(title)),
        "xlsx": write_xlsx(d / f"{stem}.xlsx", title),
        "docx heading": write_docx(d / f"{stem}-h.docx", title, heading=True),
        "docx paragraph": write_docx(d / f"{stem}.docx", title, heading=False),
        "pdf": write_pdf(d / f"{stem}.pdf", title),
    }


def one(path: Path):
    doc, _ = read_document(path)
    assert len(doc.products) == 1, [p.id for p in doc.products]
    return doc.products[0]


@pytest.mark.parametrize("title, pid, kind", TITLES, ids=IDS)
def test_the_title_names_the_product_in_every_layout(tmp_path, title, pid, kind):
    for layout, path in layouts(tmp_path, title, pid.lower()).items():
        p = one(path)
        assert (p.id, p.kind, len(p.steps)) == (pid, kind, 2), layout
        assert [s.operation for s in p.steps] == ["Fit rotor", "Fit lid"], layout
        assert p.notes == [], (layout, p.notes)  # no 'read as product', no 'the file name names product'


@pytest.mark.parametrize("title, pid, kind", TITLES, ids=IDS)
def test_the_title_line_itself(title, pid, kind):
    for line in (title, f"# {title}", f"## {title}", f"**{title}**"):
        name = name_line(line)
        assert name is not None and (name.id, name.kind, name.notes) == (pid, kind, []), line
    name = name_line(title, heading=True)  # a Word heading style
    assert (name.id, name.kind, name.notes) == (pid, kind, [])


def test_a_product_column_with_a_formula_in_the_kind(tmp_path):
    assert split_name("room CO2 sensor CRS7") == ("room CO2 sensor", "CRS7")
    assert split_name("H2O filter cartridge WF3") == ("H2O filter cartridge", "WF3")
    rows = "Product,Operation,Time (s)\nroom CO2 sensor CRS7,Fit board,20\nroom CO2 sensor CRS7,Fit cover,5\n"
    p = one(write(tmp_path / "sensors.csv", rows))
    assert (p.id, p.kind, len(p.steps), p.notes) == ("CRS7", "room CO2 sensor", 2, [])
    table = "| Product | Operation |\n|---|---|\n| room CO2 sensor CRS7 | Fit board |\n| room CO2 sensor CRS7 | Fit cover |\n"
    p = one(write(tmp_path / "sensors.md", "Sensor routings\n\n" + table))
    assert (p.id, p.kind, len(p.steps), p.notes) == ("CRS7", "room CO2 sensor", 2, [])


def test_which_token_is_the_id():
    cases = [
        # Units, formulas, threads, ratings and sizes are no ID when another token is one: no warning.
        ("Hex bolt M8 HB8", "HB8", "hex bolt M8", False),
        ("M8 hex bolt HB8", "HB8", "M8 hex bolt", False),
        ("IP65 relay RK2", "RK2", "relay", False),
        ("Ball valve BV40 DN25", "BV40", "ball valve", False),
        ("Sample rack SR2 6x50", "SR2", "sample rack", False),
        ("Water H2O2 dosing pump DP4", "DP4", "water H2O2 dosing pump", False),
        # Alone, such a token is still an ID.
        ("CO2 sensor", "CO2", "sensor", False),
        # An unknown token inside the kind gives way to the one that ends it, but the reading is noted.
        ("Room VOC2 sensor CRS7", "CRS7", "room VOC2 sensor", True),
        # Two products joined by a word that leads a phrase: the first, noted (as before).
        ("Seal kit SK4 for hydraulic cylinder HC2", "SK4", "seal kit", True),
        ("Hinge H2 for door D4", "H2", "hinge", True),
    ]
    for line, pid, kind, noted in cases:
        name = name_line(line, heading=True)
        assert (name.id, name.kind, bool(name.notes)) == (pid, kind, noted), (line, name)


def test_a_long_line_with_a_dash_is_still_no_title():
    # A description after the dash may not name another product or be a sentence; the name itself stays short.
    for line in (
        "Fit top - place the top p1 onto the frame p2 and press it down firmly",
        "Pump pm2 - replaces pump pm1 of the old line, see notes",
        "Pump pm2 - fitted by hand. The cover goes on after the test run",
        "Spare part kit for the large centrifuge rotor of line three CTR9 - swing-out rotor",
        "Centrifuge rotor CTR9 - swing-out rotor for six tubes of fifty millilitres each with a lid",
    ):
        assert name_line(line) is None, line


def test_kb_show_and_validate(tmp_path):
    docs = tmp_path / "docs"
    write_xlsx(docs / "ctr9.xlsx", TITLES[0][0])
    write_docx(docs / "crs7.docx", TITLES[3][0], heading=True)
    write(docs / "osp5.md", f"# {TITLES[1][0]}\n\n{md_table()}")
    kb = str(tmp_path / "kb")
    res = cli("kb", "ingest", str(docs), "--kb", kb)
    assert res.returncode == 0, res.stderr
    for pid, kind in (("CTR9", "centrifuge rotor"), ("CRS7", "room CO2 sensor"), ("OSP5", "orbital shaker")):
        shown = cli_json("kb", "show", pid.lower(), "--kb", kb)
        assert (shown["id"], shown["kind"], len(shown["steps"])) == (pid, kind, 2)
    res = cli("kb", "validate", "--kb", kb)
    assert "read as product" not in res.stdout + res.stderr
    assert "file name names product" not in res.stdout + res.stderr
