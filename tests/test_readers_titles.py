"""A product title line is recognised by its ID token in every layout (issue 12 §1), and prose tool lists.

Found by a test writer: a kind ending in a word that also opens a reference ("Bedside table
NST2": "table 3") named no product, a bare title line over prose steps was not detected, and
"using a hex key and slide the drawer onto the runners" gave the tool "slide the drawer".
"""

from __future__ import annotations

import pytest

from assemplanner.errors import InputError
from assemplanner.knowledge.ingest import read_document
from assemplanner.knowledge.optypes import classify
from assemplanner.knowledge.readers import detect_format, prose, read_products
from assemplanner.knowledge.readers.naming import name_line
from kbtools import cli, write

PROSE = (
    "Fit top: place the top p1 onto the frame p2. The frame is the base part.\n"
    "Fit drawer: slide the drawer p3 onto the runners using a hex key and slide the drawer onto the runners.\n"
)
NUMBERED = (
    "1. Fit top: place the top p1 onto the frame p2. Tool: hex key. Part: 1 frame p2 (base), 1 top p1. Time: 20 s.\n"
    "2. Fit drawer: slide the drawer p3 in. Tool: hand. Part: 1 drawer p3. Time: 5 s. After: 1.\n"
)
MARKDOWN = "| Op | Operation | Tools | Time (s) | After |\n|---|---|---|---|---|\n| 10 | Fit top | hex key | 20 | |\n| 20 | Fit drawer | hand | 5 | 10 |\n"
CSV = "Op,Operation,Tools,Time (s),After\n10,Fit top,hex key,20,\n20,Fit drawer,hand,5,10\n"

TITLES = [
    ("Bedside table NST2", "NST2", "bedside table"),
    ("Coffee table CT1", "CT1", "coffee table"),
    ("Ball table BT3", "BT3", "ball table"),
    ("Bedside cabinet NST2", "NST2", "bedside cabinet"),
    ("Load cell LC5", "LC5", "load cell"),
    ("Docking station DS3 (rev. B)", "DS3", "docking station"),
    ("NST2 (bedside table)", "NST2", "bedside table"),
]


def one(path, fmt="auto"):
    doc, _ = read_document(path, fmt)
    assert len(doc.products) == 1, [p.id for p in doc.products]
    return doc.products[0]


@pytest.mark.parametrize("title, pid, kind", TITLES)
def test_a_title_line_names_the_product_by_its_id(title, pid, kind):
    name = name_line(title)
    assert name is not None and (name.id, name.kind) == (pid, kind)


def test_reference_words_still_open_references():
    for line in ("Table T1", "see table T1", "Step 10", "Work step 4a", "Assembly line L3"):
        assert name_line(line) is None, line
    # After an ID or a word that leads a reference, 'line', 'table', 'drawing' open one: no second ID.
    for line, pid in (("Hydraulic cylinder HC2 — line L3", "HC2"), ("Pump pm2, see table T4", "pm2"),
                      ("Pump pm2 per drawing D12", "pm2"), ("Load cell LC5 on line L2", "LC5")):
        name = name_line(line)
        assert (name.id, name.notes) == (pid, []), line


@pytest.mark.parametrize("title, pid, kind", TITLES)
def test_plain_title_over_prose_steps(tmp_path, title, pid, kind):
    path = write(tmp_path / "wi.txt", f"{title}\n\n{PROSE}")
    for fmt in ("auto", "prose"):
        p = one(path, fmt)
        assert (p.id, p.kind, len(p.steps)) == (pid, kind, 2), fmt
        assert [s.operation for s in p.steps] == ["Fit top", "Fit drawer"], fmt
    assert detect_format(path.read_text(), str(path)) == "prose"


@pytest.mark.parametrize("title, pid, kind", TITLES)
def test_plain_title_over_numbered_steps_tables_and_routing_sheets(tmp_path, title, pid, kind):
    numbered = one(write(tmp_path / "a.txt", f"{title}\n\n{NUMBERED}"))
    assert (numbered.id, numbered.kind, len(numbered.steps)) == (pid, kind, 2)
    assert numbered.steps[1].predecessors == [1]
    markdown = one(write(tmp_path / "b.md", f"{title}\n\n{MARKDOWN}"))
    assert (markdown.id, markdown.kind, [s.op_code for s in markdown.steps]) == (pid, kind, ["op 10", "op 20"])
    sheet = one(write(tmp_path / "c.csv", f"{title}\n{CSV}"))
    assert (sheet.id, sheet.kind, len(sheet.steps)) == (pid, kind, 2)


def _docx(path, title, heading: bool, paragraphs=(), table=None):
    import docx

    d = docx.Document()
    if heading:
        d.add_heading(title, level=1)
    else:
        d.add_paragraph(title)
    if table:
        t = d.add_table(rows=len(table), cols=len(table[0]))
        for r, row in enumerate(table):
            for c, value in enumerate(row):
                t.cell(r, c).text = value
    for text in paragraphs:
        d.add_paragraph(text)
    d.save(path)
    return path


@pytest.mark.parametrize("heading", [True, False], ids=["heading", "paragraph"])
def test_word_document_with_a_plain_product_line(tmp_path, heading):
    title = "Bedside table NST2"
    cases = {
        "prose": PROSE.splitlines(),
        "numbered": NUMBERED.splitlines(),
    }
    for name, paragraphs in cases.items():
        p = one(_docx(tmp_path / f"{name}.docx", title, heading, paragraphs))
        assert (p.id, p.kind, len(p.steps)) == ("NST2", "bedside table", 2), name
        assert p.steps[0].location == "paragraph 2", name
    rows = [["Op", "Operation", "Time (s)"], ["10", "Fit top", "20"], ["20", "Fit drawer", "5"]]
    p = one(_docx(tmp_path / "table.docx", title, heading, table=rows))
    assert (p.id, p.kind, [s.op_code for s in p.steps]) == ("NST2", "bedside table", ["op 10", "op 20"])


def test_a_using_list_ends_where_a_clause_begins():
    text = (
        "Bedside table NST2\n"
        "Fit drawer: slide the drawer p3 onto the runners using a hex key and slide the drawer onto the runners.\n"
        "Fix rail: fix the rail p4 using a hex key and press the cover on.\n"
        "Fix rotor: fit rotor p13 using rotor jig p14 and fit cover p15 onto it.\n"
        "Solder: solder using a soldering iron and solder wire.\n"
        "Fix back: fix the back p5 using a hex key and a soft mallet.\n"
        "Fix top: fix the top p6 using a hex key and press fit tool.\n"
    )
    [p] = prose.read(text, "nst2.txt")
    assert [s.tools for s in p.steps] == [
        ["hex key"], ["hex key"], [], ["soldering iron", "solder wire"], ["hex key", "soft mallet"],
        ["hex key", "press fit tool"],
    ]
    roles = {u.part_number: u.role for u in p.steps[2].parts}
    assert roles == {"p13": None, "p14": "tooling", "p15": None}  # the cover is fitted, not a tool


def test_check_valve_is_a_part_not_a_check():
    assert classify("Press in check valves") == "press_fit"
    assert classify("Fit check valve") == "insertion"
    assert classify("Install valve", "push the check valve p3 into the body") == "insertion"
    for op in ("Check valve seat", "Check the valve", "Leak check", "Inspect check valve", "Function check"):
        assert classify(op) == "inspection", op


def test_bad_input_still_gets_one_clear_error(tmp_path):
    # A line with an ID deep inside a letter is no title: the layout is still unknown, at line 1.
    letter = "Dear supplier,\nthank you for the parts.\nWe ordered more.\nThe order for pump pm2 is late\nRegards\n"
    with pytest.raises(InputError, match="cannot tell the document's layout") as err:
        read_document(write(tmp_path / "letter.txt", letter))
    assert err.value.where.endswith("letter.txt:1")
    # A title over lines that are no steps (a parts list, a CSV without an operation column) is no prose process.
    for text in ("Bedside table NST2\n\nTop;1\nDrawer;2\nRunner;2\n", "Bedside table NST2\n\n1. Fit top\n2. Fit drawer\n"):
        assert prose.detect(text) == 0.0
    with pytest.raises(InputError, match="no product named") as err:
        read_products("Fit top: place the top p1 onto the frame p2.\n", "x.txt", "prose")
    assert err.value.where == "x.txt:1"
    doc = write(tmp_path / "bad.txt", "Bedside table NST2\n\nFit top: place the top.\nQUJDREVGR0hJSktMTU5PUFFSU1RVVldYWVo0NTY3ODkw\n")
    res = cli("kb", "ingest", str(doc), "--kb", str(tmp_path / "kb"))
    assert res.returncode == 2 and "Traceback" not in res.stderr
    assert f"{doc}:4" in res.stderr
