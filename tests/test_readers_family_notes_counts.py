"""Three reader fixes (issue 12 §1/§2; blind173, blind174, blind177 observations).

1. A title's own kind wins over a 'Product family:' line that names another kind, and the two readings
   are noted (kb ingest and kb validate); a title with an ID but no kind still takes the family's kind.
2. A note row between an xlsx sheet's title row and its header row is kept as a note naming its cell,
   as the Word and text readers keep a note line above the first step.
3. '1 bar clamp block p6074' in a part list that writes a count before every other part is one
   'bar clamp block'; alone, and for real measures ('100 mm cutting blade', '24 V motor'), the number
   stays in the name.
"""

from __future__ import annotations

import pytest

from assemplanner.knowledge.ingest import ingest_paths, read_document
from assemplanner.knowledge.readers import numbered, prose
from assemplanner.knowledge.readers.common import counts_before_units, parse_part
from assemplanner.knowledge.store import LocalKnowledgeBase
from assemplanner.knowledge.validate import validate
from kbtools import write

TABLE = (
    "| Op | Operation | Description | Tools | Parts | Time (s) |\n"
    "|----|-----------|-------------|-------|-------|----------|\n"
    "| 10 | Clamp header | Clamp the header tube. | header fixture | 1 copper header tube p8883 (base) | 40 |\n"
    "| 20 | Fit clamp | Fit the bar clamp block. | wrench | 1 bar clamp block p6074; 1 clamp screw p6075 | 30 |\n"
)


def one(path):
    doc, _ = read_document(path)
    assert len(doc.products) == 1, [p.id for p in doc.products]
    return doc.products[0]


def _warnings(tmp_path, path):
    with LocalKnowledgeBase(tmp_path / "kb", write=True) as kb:
        results = ingest_paths(kb, [path])
        findings = validate(kb)
    return results[0].to_dict().get("warnings", []), [f for f in findings if f.code == "product-reading"]


# ---------------------------------------------------------------- 1. the title's kind and the family line


def test_markdown_title_kind_wins_over_another_family_and_is_warned(tmp_path):
    path = write(tmp_path / "chf6.md", "# Collector header fitting CHF6 — routing\n\n"
                 "Product family: solar collector hydraulics\n\n" + TABLE)
    p = one(path)
    assert (p.id, p.kind) == ("CHF6", "collector header fitting")
    [note] = p.notes
    assert "solar collector hydraulic" in note and "line 3" in note and "read as kind 'collector header fitting'" in note
    ingest_warnings, findings = _warnings(tmp_path, path)
    assert any("solar collector hydraulic" in w for w in ingest_warnings)
    [finding] = findings
    assert finding.where.endswith("chf6.md:1") and "line 3" in finding.message


@pytest.mark.parametrize(
    "family, kind, noted",
    [
        ("collector header fittings", "collector header fitting", False),  # the same kind, in the plural
        ("fittings", "collector header fitting", False),  # the family the kind belongs to: the longer one stays
        ("solar collector hydraulics", "collector header fitting", True),
    ],
)
def test_a_family_that_agrees_is_no_second_reading(tmp_path, family, kind, noted):
    p = one(write(tmp_path / "chf6.md", f"# Collector header fitting CHF6\n\nProduct family: {family}\n\n{TABLE}"))
    assert p.kind == kind and bool(p.notes) == noted


def test_a_title_without_a_kind_still_takes_the_family(tmp_path):
    p = one(write(tmp_path / "wi.md", f"Product: CHF6\n\nProduct family: solar collector hydraulics\n\n{TABLE}"))
    assert (p.id, p.kind, p.notes) == ("CHF6", "solar collector hydraulic", [])
    p = one(write(tmp_path / "wi.md", f"# CHF6\n\nProduct family: fittings\n\n{TABLE}"))
    assert (p.id, p.kind, p.notes) == ("CHF6", "fitting", [])


def test_a_family_more_specific_than_the_title_kind_is_kept(tmp_path):
    p = one(write(tmp_path / "wi.md", f"# Cylinder HC2\n\nProduct family: hydraulic cylinders\n\n{TABLE}"))
    assert (p.kind, p.notes) == ("hydraulic cylinder", [])


STEPS = ("1. Fit clamp: fit the bar clamp block. Part: 1 bar clamp block p6074, 1 clamp screw p6075. Time: 30 s.\n"
         "2. Test: test the fitting. Time: 20 s.\n")
PROSE = "Fit clamp: fit the clamp p6074 onto the header p8883.\nTest: test it on the rig.\n"


@pytest.mark.parametrize("reader, body", [(numbered, STEPS), (prose, PROSE)])
def test_text_readers_read_the_family_line_the_same_way(reader, body):
    [p] = reader.read(f"Collector header fitting CHF6\nProduct family: solar collector hydraulics\n\n{body}", "chf6.txt")
    assert p.kind == "collector header fitting"
    assert len(p.notes) == 1 and "solar collector hydraulic" in p.notes[0] and "line 2" in p.notes[0]
    [p] = reader.read(f"Product: CHF6\nProduct family: solar collector hydraulics\n\n{body}", "chf6.txt")
    assert (p.kind, p.notes) == ("solar collector hydraulic", [])


def test_csv_and_xlsx_read_the_family_line_the_same_way(tmp_path):
    import openpyxl

    csv = ("Collector header fitting CHF6\nProduct family:,solar collector hydraulics\n"
           "Op,Operation,Parts,Time (s)\n10,Fit clamp,1 clamp screw p6075,30\n")
    p = one(write(tmp_path / "chf6.csv", csv))
    assert p.kind == "collector header fitting" and "line 2" in p.notes[0]
    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    ws.append(["Collector header fitting CHF6"])
    ws.append(["Product family:", "solar collector hydraulics"])
    ws.append(["Op", "Operation", "Parts", "Time (s)"])
    ws.append([10, "Fit clamp", "1 clamp screw p6075", 30])
    wb.save(tmp_path / "chf6.xlsx")
    p = one(tmp_path / "chf6.xlsx")
    assert p.kind == "collector header fitting" and len(p.notes) == 1 and "Routing!A2" in p.notes[0]


# ---------------------------------------------------------------- 2. a note row in a workbook


NOTE = "Note: flush the test rig before the first valve of a shift."


def _sheet(tmp_path, rows):
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Routing"
    for row in rows:
        ws.append(row)
    path = tmp_path / "spv2-routing.xlsx"
    wb.save(path)
    return path


def test_xlsx_note_row_between_title_and_header_is_kept_as_a_note(tmp_path):
    path = _sheet(tmp_path, [["Spittoon valve SPV2"], [NOTE], [], ["Op", "Operation", "Time (s)"],
                             [10, "Load valve body", 20], [20, "Leak test", 30]])
    p = one(path)
    assert (p.id, p.kind, [s.operation for s in p.steps]) == ("SPV2", "spittoon valve", ["Load valve body", "Leak test"])
    assert p.notes == [f"cell Routing!A2 above the first step is read as a note, not a step: {NOTE!r}"]
    ingest_warnings, findings = _warnings(tmp_path, path)
    assert any("Routing!A2" in w and "flush the test rig" in w for w in ingest_warnings)
    assert [f.where.rsplit("/", 1)[-1] for f in findings] == ["spv2-routing.xlsx:Routing!A2"]  # the note's own cell


def test_xlsx_note_cell_is_the_first_filled_one_and_matches_the_word_reader(tmp_path):
    import docx

    p = one(_sheet(tmp_path, [["Spittoon valve SPV2"], [None, NOTE], ["Op", "Operation", "Time (s)"], [10, "Load", 20]]))
    assert p.notes == [f"cell Routing!B2 above the first step is read as a note, not a step: {NOTE!r}"]
    d = docx.Document()
    d.add_paragraph("Spittoon valve SPV2")
    d.add_paragraph(NOTE)
    d.add_paragraph("1. Load valve body: load it. Time: 20 s.")
    d.save(tmp_path / "spv2.docx")
    word = one(tmp_path / "spv2.docx")
    # The same shape of warning: where, 'above the first step is read as a note, not a step:', the text.
    # ... with the place as the document has it: the second paragraph, not a line (blind210, blind221).
    assert word.notes == [f"paragraph 2 above the first step is read as a note, not a step: {NOTE!r}"]


def test_xlsx_labelled_note_keeps_a_title_row_below_a_letterhead(tmp_path):
    p = one(_sheet(tmp_path, [["ACME Plant 3 assembly"], ["Spittoon valve SPV2"], [NOTE], ["Op", "Operation", "Time (s)"],
                              [10, "Load", 20]]))
    assert (p.id, p.kind) == ("SPV2", "spittoon valve") and len(p.notes) == 1 and "Routing!A3" in p.notes[0]


def test_xlsx_rows_before_the_name_stay_silent(tmp_path):
    # A letterhead row above the title is no note (as in the text readers: a preamble before the product).
    p = one(_sheet(tmp_path, [["ACME Plant 3 assembly"], ["Product: SPV2"], ["Op", "Operation", "Time (s)"], [10, "Load", 20]]))
    assert (p.id, p.notes) == ("SPV2", [])


# ---------------------------------------------------------------- 3. a count before a unit word


def _parts(p):
    return [(u.name, u.part_number, u.quantity) for s in p.steps for u in s.parts]


def test_xlsx_one_bar_clamp_block_is_a_count(tmp_path):
    path = _sheet(tmp_path, [["Routing sheet: presser foot bar PFB3"], [], ["Op", "Operation", "Parts", "Time (s)"],
                             [10, "Clamp presser bar", "1 presser bar p6070 (base)", 15],
                             [60, "Screw clamp block", "1 bar clamp block p6074; 1 clamp screw p6075", 45]])
    assert _parts(one(path)) == [("presser bar", "p6070", 1), ("bar clamp block", "p6074", 1), ("clamp screw", "p6075", 1)]


def test_markdown_one_mm_spacer_and_one_kg_weight_are_counts_where_every_part_is_counted(tmp_path):
    md = ("# Test rig TR1\n\n| Op | Operation | Parts | Time (s) |\n|---|---|---|---|\n"
          "| 10 | Fit spacer | 1 mm spacer p12; 2 screws p13 | 10 |\n| 20 | Hang weight | 1 kg weight p55 | 5 |\n")
    assert _parts(one(write(tmp_path / "tr1.md", md))) == [("mm spacer", "p12", 1), ("screws", "p13", 2),
                                                           ("kg weight", "p55", 1)]


def test_numbered_part_field_reads_the_same():
    [p] = numbered.read(f"Presser foot bar PFB3\n\n{STEPS}", "pfb3.txt")
    assert _parts(p) == [("bar clamp block", "p6074", 1), ("clamp screw", "p6075", 1)]


@pytest.mark.parametrize(
    "parts",
    [
        "1 mm spacer p12; O-ring p13",  # a part written without a count: the list writes no counts
        "1 mm spacer p12",  # nothing else to go by
        "1 mm spacer p12; 1 kg weight p55",  # only such items
    ],
)
def test_without_counted_siblings_the_measure_stays_in_the_name(tmp_path, parts):
    md = f"# Test rig TR1\n\n| Op | Operation | Parts | Time (s) |\n|---|---|---|---|\n| 10 | Fit spacer | {parts} | 10 |\n"
    got = _parts(one(write(tmp_path / "tr1.md", md)))
    assert ("1 mm spacer", "p12", None) in got


def test_real_measures_and_other_numbers_keep_todays_reading(tmp_path):
    md = ("# Cutter CT2\n\n| Op | Operation | Description | Parts | Time (s) |\n|---|---|---|---|---|\n"
          "| 10 | Fit blade | Keep a 1 mm gap. | 100 mm cutting blade p3766; 2 screws p13 | 20 |\n"
          "| 20 | Fit motor | Torque 2 Nm. | 24 V motor p3720; 2 bar valve p5; 1 screw p14 | 30 |\n")
    p = one(write(tmp_path / "ct2.md", md))
    assert _parts(p) == [("100 mm cutting blade", "p3766", None), ("screws", "p13", 2), ("24 V motor", "p3720", None),
                         ("2 bar valve", "p5", None), ("screw", "p14", 1)]
    assert p.steps[0].description == "Keep a 1 mm gap." and p.steps[1].description == "Torque 2 Nm."
    # With a Qty column the column counts; the item is read as before.
    md = ("# Cutter CT3\n\n| Op | Operation | Parts | Qty | Time (s) |\n|---|---|---|---|---|\n"
          "| 10 | Fit | 1 bar clamp block p6074; 1 clamp screw p6075 | 1; 1 | 20 |\n")
    assert _parts(one(write(tmp_path / "ct3.md", md))) == [("1 bar clamp block", "p6074", 1), ("clamp screw", "p6075", 1)]


def test_the_rule_itself():
    assert parse_part("1 bar clamp block p6074", counted=True).quantity == 1
    assert parse_part("1 bar clamp block p6074").quantity is None
    assert parse_part("1 mm p12", counted=True).name == "1 mm"  # no name word between the unit and the ID
    assert parse_part("1 a spacer p12", counted=True).name == "a spacer"  # the article, as before
    assert counts_before_units(["1 bar clamp block p6074", "1 clamp screw p6075", "subassembly from Process 2"])
    assert not counts_before_units(["1 clamp screw p6075", "2 springs p3"])  # nothing to decide


def test_markdown_free_text_line_above_the_table_is_kept_as_a_note():
    # A line between the title and the table was dropped unsaid; the other readers keep theirs as a note.
    from assemplanner.knowledge.readers import markdown

    text = ("# Assembly routing — meter terminal cover XT7\n\nRevision B. Terminal cover for the smart meter.\n\n"
            "| Step | Operation | Parts | Time |\n|---|---|---|---|\n| 1 | Load cover | 1 cover p1 (base) | 20 s |\n")
    (p,) = markdown.read(text, "xt7.md")
    assert p.id == "XT7" and len(p.steps) == 1
    assert p.notes == ["line 3 above the first step is read as a note, not a step: "
                       "'Revision B. Terminal cover for the smart meter.'"]


def test_xlsx_work_plan_title_names_the_product(tmp_path):
    """"Work plan: magnetic gate latch MGL3" (blind607): a document label like "Routing sheet:", not a lost title."""
    path = _sheet(tmp_path, [["Work plan: magnetic gate latch MGL3"], [], ["Op", "Operation", "Parts", "Time (s)"],
                             [10, "Load latch body", "1 latch body p7001 (base)", 15],
                             [20, "Fit magnet", "1 magnet p7002", 20]])
    product = one(path)
    assert (product.id, product.kind) == ("MGL3", "magnetic gate latch")
