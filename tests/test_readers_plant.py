"""Documents written the way plants write them (issue 12 §1-2): header variants, decoration, note lines, op codes.

Each test writes its document and reads it with the real readers (and, where it says so, the
real CLI). The first five tests are the five refusals and misreadings found on documents
written blind; the rest are further plant-style variants of each layout.
"""

from __future__ import annotations

import base64
import json
import os
from pathlib import Path

import pytest

from assemplanner.errors import InputError
from assemplanner.knowledge.ingest import ingest_paths, read_document
from assemplanner.knowledge.store import LocalKnowledgeBase
from assemplanner.knowledge.validate import validate
from kbtools import cli, write


def one(path: Path, fmt: str = "auto"):
    doc, _ = read_document(path, fmt)
    assert len(doc.products) == 1, [p.id for p in doc.products]
    return doc.products[0]


def graph(p) -> tuple:
    """What planning and QA see of a product: steps, op codes, times, tools, precedence."""
    return (
        p.id.lower(),
        [(s.index, s.op_code, s.operation, s.duration, tuple(s.tools)) for s in p.steps],
        sorted(p.precedence()),
    )


def write_xlsx(path: Path, rows: list[list], title: str = "Routing") -> Path:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = title
    for row in rows:
        ws.append(row)
    wb.save(path)
    return path


# ---------------------------------------------------------------------------- 1. predecessor and content headers


ROUTING = [
    ["Product", "Op", "Operation", "{content}", "Tools", "Time", "{after}"],
    ["hc2", "10", "Insert rod", "Insert the rod into the barrel.", "press", "10", ""],
    ["hc2", "20", "Fit seal", "Fit the seal onto the rod.", "hand", "12", "10"],
    ["hc2", "30", "Close", "Close the barrel.", "wrench", "5", "10; 20"],
]


def routing_csv(path: Path, content: str, after: str) -> Path:
    import csv
    import io

    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    for row in ROUTING:
        w.writerow([c.format(content=content, after=after) for c in row])
    return write(path, out.getvalue())


@pytest.mark.parametrize(
    "after",
    ["Preceding ops", "Preceding operations", "Predecessor(s)", "PREDECESSORS", "Depends on", "After", "Prerequisites",
     "Prerequisite", "Previous op", "predecessor ops (op no.)", "Preceding op."],
)
def test_predecessor_header_variants_are_read(tmp_path, after):
    p = one(routing_csv(tmp_path / "hc2.csv", "Work content", after))
    assert p.precedence() == [(1, 2), (1, 3), (2, 3)]
    assert p.notes == []


@pytest.mark.parametrize(
    "content", ["Work content", "Work description", "Description", "Details", "Instruction", "Instructions", "work content:"]
)
def test_content_header_variants_are_read(tmp_path, content):
    p = one(routing_csv(tmp_path / "hc2.csv", content, "Preceding ops"))
    assert [s.description for s in p.steps] == ["Insert the rod into the barrel.", "Fit the seal onto the rod.", "Close the barrel."]
    assert p.notes == []


def test_a_column_not_read_is_a_warning_in_the_model_ingest_and_validate(tmp_path):
    path = write(
        tmp_path / "docs" / "hc2.csv",
        "Product,Op,Operation,Colour,Time (s),After,Time (min),\n"
        "hc2,10,Insert rod,red,10,,1,\n"
        "hc2,20,Fit seal,blue,12,10,1,\n",
    )
    p = one(path)
    assert len(p.notes) == 2, p.notes
    assert "column 4 'Colour'" in p.notes[0] and "not read" in p.notes[0] and "2 cells" in p.notes[0]
    assert "'Time (min)'" in p.notes[1] and "'Time (s)' is already the time column" in p.notes[1]
    assert [s.duration for s in p.steps] == [10, 12]
    kb = tmp_path / "kb"
    res = cli("kb", "ingest", str(path), "--kb", str(kb))
    assert res.returncode == 0, res.stderr
    assert "warning:" in res.stderr and "'Colour'" in res.stderr
    res = cli("kb", "ingest", str(write(tmp_path / "docs" / "hc3.csv", path.read_text().replace("hc2", "hc3"))),
              "--kb", str(kb), "--json")
    assert any("'Colour'" in w for w in json.loads(res.stdout)["results"][0]["warnings"])
    res = cli("kb", "validate", "--kb", str(kb), "--json")
    shown = json.dumps(json.loads(res.stdout))
    assert "Colour" in shown and "hc2.csv" in shown


def test_a_predecessor_column_whose_values_cannot_be_read_is_an_error_with_its_line(tmp_path):
    path = write(tmp_path / "hc2.csv", "Op,Operation,Time,Preceding ops\n10,Insert rod,10,\n20,Fit seal,12,the rod step\n")
    with pytest.raises(InputError, match="cannot read the predecessor") as err:
        read_document(path)
    assert err.value.where == f"{path}:3"
    path = write(tmp_path / "hc3.csv", "Op,Operation,Time,Depends on (op no.)\n10,Insert rod,10,\n20,Fit seal,12,15\n")
    with pytest.raises(InputError, match="operation 15, which does not exist") as err:
        read_document(path)
    assert err.value.where == f"{path}:3"


def test_markdown_and_xlsx_share_the_header_logic(tmp_path):
    md = write(
        tmp_path / "hc2.md",
        "# Hydraulic cylinder HC2\n\n| Op. | Operation | Work content | Tools | Time [s] | Preceding ops | Colour |\n"
        "|---|---|---|---|---|---|---|\n| 10 | Insert rod | Insert the rod. | press | 10 | | red |\n"
        "| 20 | Fit seal | Fit the seal. | hand | 12 | 10 | |\n",
    )
    xlsx = write_xlsx(
        tmp_path / "hc2.xlsx",
        [["Hydraulic cylinder HC2"], ["Operation no.", "Operation", "Work content", "Tools", "Cycle time/s", "Preceding ops", "Colour"],
         [10, "Insert rod", "Insert the rod.", "press", 10, None, "red"], [20, "Fit seal", "Fit the seal.", "hand", 12, 10, None]],
    )
    a, b = one(md), one(xlsx)
    assert graph(a) == graph(b) == ("hc2", [(1, "op 10", "Insert rod", 10, ("press",)), (2, "op 20", "Fit seal", 12, ("hand",))], [(1, 2)])
    assert [s.description for s in b.steps] == ["Insert the rod.", "Fit the seal."]
    assert "'Colour'" in a.notes[0] and "line 3" in a.notes[0]
    assert "'Colour'" in b.notes[0] and "Routing!A2" in b.notes[0]
    bad = write_xlsx(tmp_path / "hc4.xlsx", [["Op", "Operation", "Preceding ops"], [10, "A", None], [20, "B", "first one"]])
    with pytest.raises(InputError, match="cannot read the predecessor") as err:
        read_document(bad)
    assert err.value.where == f"{bad}:Routing!C3"


# ---------------------------------------------------------------------------- 2. decoration after a comma


@pytest.mark.parametrize(
    "heading, pid, kind",
    [
        ("## RK2 — safety relay, 24 V DC", "RK2", "safety relay"),
        ("TH4 - room thermostat, wall mounted", "TH4", "room thermostat"),
        ("# Safety relay RK2, 24 V DC", "RK2", "safety relay"),
        ("# Room thermostat TH4 – 230 V", "TH4", "room thermostat"),
        ("# Ball valve bv40 (rev. C)", "bv40", "ball valve"),
        ("# Ball valve bv40 rev B", "bv40", "ball valve"),
        ("# Ball valve bv40, variant 2", "bv40", "ball valve"),
        ("# Ball valve bv40 variant 2", "bv40", "ball valve"),
        ("# Safety relay RK2 (24 V DC, rev. C)", "RK2", "safety relay"),
        ("# RK2, safety relay", "RK2", "safety relay"),
        ("# Safety relay RK2, IP65", "RK2", "safety relay"),
    ],
)
def test_decoration_after_a_comma_or_a_rating_is_not_the_kind(tmp_path, heading, pid, kind):
    md = one(write(tmp_path / "a.md", f"{heading}\n\n| Operation | Time |\n|---|---|\n| Fit | 5 |\n"))
    txt = one(write(tmp_path / "a.txt", f"{heading}\n\n1. Fit: fit it. Time: 5 s.\n"))
    assert (md.id, md.kind) == (txt.id, txt.kind) == (pid, kind)
    assert md.notes == [] and txt.notes == []


# ---------------------------------------------------------------------------- 3. a kind in parentheses


@pytest.mark.parametrize(
    "heading, pid, kind",
    [
        ("Product: HG3 (concealed cabinet hinge)", "HG3", "concealed cabinet hinge"),
        ("# HG3 (concealed cabinet hinge)", "HG3", "concealed cabinet hinge"),
        ("# Concealed cabinet hinge (HG3)", "HG3", "concealed cabinet hinge"),
        ("# Concealed cabinet hinge (HG3) (rev. C)", "HG3", "concealed cabinet hinge"),
        ("Product: HG3 (rev. C)", "HG3", "product"),
        ("Product: HG3 (24 V DC)", "HG3", "product"),
        ("Product: HG3 (draft)", "HG3", "product"),
    ],
)
def test_a_kind_in_parentheses_is_the_kind_but_a_revision_is_not(tmp_path, heading, pid, kind):
    p = one(write(tmp_path / "a.txt", f"{heading}\n\n1. Fit cup: fit it. Time: 5 s.\n2. Fit arm: fit it. Time: 5 s.\n"))
    assert (p.id, p.kind) == (pid, kind)
    [c] = read_document(write(tmp_path / "a.csv", f"Product,Operation,Time\n\"{heading.split(': ')[-1].lstrip('# ')}\",Fit,5\n"))[0].products
    assert (c.id, c.kind) == (pid, kind)


def test_kind_and_id_still_split_one_way_in_every_spelling(tmp_path):
    kb = tmp_path / "kb"
    write(kb / "valve.csv", "Product,Operation,Time\nball valve bv40,Fit seat,5\nBV40,Fit ball,6\nbv40,Close,7\n")
    for name in ("bv40", "BV40", "ball valve bv40"):
        res = cli("kb", "show", name, "--kb", str(kb), "--json")
        assert res.returncode == 0, res.stderr
        shown = json.loads(res.stdout)
        assert (shown["id"].lower(), shown["kind"], len(shown["steps"])) == ("bv40", "ball valve", 3)


# ---------------------------------------------------------------------------- 4. note lines in a numbered document


STEPS = "1. Fit base: fit the base plate. Tool: hand press. Time: 5 s.\n2. Wire: connect the wires. Time: 8 s. After: 1.\n"


@pytest.mark.parametrize(
    "note",
    ["Note: wear gloves for all steps.", "All torques per drawing 4711.", "Revision: C", "Author: J. Smith",
     "Caution - the housing edges are sharp", "Wear gloves", "24 V DC supply required.", "2 min per step allowed"],
)
def test_a_note_line_before_step_1_is_kept_as_a_note(tmp_path, note):
    path = write(tmp_path / "th4.txt", f"TH4 - room thermostat, wall mounted\n{note}\n{STEPS}")
    p = one(path)
    assert (p.id, p.kind, len(p.steps)) == ("TH4", "room thermostat", 2)
    assert len(p.notes) == 1 and "line 2" in p.notes[0] and note[:20] in p.notes[0]
    with LocalKnowledgeBase(tmp_path / "kb", write=True) as kb:
        [r] = ingest_paths(kb, [path])
        assert r.status == "added" and r.warnings
        assert any(f.where == "th4.txt:2" and "note" in f.message for f in validate(kb))  # the note's own line


def test_product_family_and_separator_lines_before_step_1(tmp_path):
    p = one(write(tmp_path / "th4.txt", f"TH4\nProduct family: room thermostats\n-----\n{STEPS}"))
    assert (p.kind, len(p.steps), p.notes) == ("room thermostat", 2, [])


@pytest.mark.parametrize("line", ["3)Fit cover: x.", "3 - Fit cover", "Step 3 Fit cover", "#3 Fit cover"])
def test_a_broken_step_line_stays_an_error_with_its_line(tmp_path, line):
    path = write(tmp_path / "th4.txt", f"TH4 - room thermostat\n{line}\n{STEPS}")
    with pytest.raises(InputError, match="starts like a step") as err:
        read_document(path)
    assert err.value.where == f"{path}:2"


def test_junk_is_still_refused_with_its_line_before_and_inside_the_steps(tmp_path):
    blob = base64.b64encode(os.urandom(57)).decode()
    before = write(tmp_path / "a.txt", f"TH4 - room thermostat\n{blob}\n{STEPS}")
    with pytest.raises(InputError) as err:
        read_document(before, "numbered")
    assert err.value.where == f"{before}:2"
    inside = write(tmp_path / "b.txt", f"TH4 - room thermostat\n1. Fit base: fit it.\n{blob}\n2. Wire: x.\n")
    with pytest.raises(InputError, match="nothing of a step") as err:
        read_document(inside, "numbered")
    assert err.value.where == f"{inside}:3"
    # A real continuation line is still part of its step.
    p = one(write(tmp_path / "c.txt", "TH4 - room thermostat\n1. Fit base: fit it,\n   keeping a 2 mm gap.\n2. Wire: x.\n"))
    assert p.steps[0].description == "fit it, keeping a 2 mm gap."


# ---------------------------------------------------------------------------- 5. op codes in a step column


FAUCET = (
    "Routing sheet - sanitary line\n"
    "Product\tSeq\tOperation\tDetails\tTools\tSeconds\tDepends on\n"
    "kitchen faucet kf3\t10\tFit cartridge\tInsert the cartridge.\tcartridge tool\t35\t\n"
    "kitchen faucet kf3\t20\tScrew bonnet nut\tTighten the nut.\ttorque wrench\t25\t10\n"
    "kitchen faucet kf3\t30\tMount spout\tPush the spout on.\to-ring tool\t40\t10\n"
    "kitchen faucet kf3\t40\tLeak test\tPressurise.\ttest bench\t75\t20, 30\n"
)
FAUCET_GRAPH = (
    "kf3",
    [(1, "op 10", "Fit cartridge", 35, ("cartridge tool",)), (2, "op 20", "Screw bonnet nut", 25, ("torque wrench",)),
     (3, "op 30", "Mount spout", 40, ("o-ring tool",)), (4, "op 40", "Leak test", 75, ("test bench",))],
    [(1, 2), (1, 3), (2, 4), (3, 4)],
)


def test_a_seq_column_of_tens_holds_op_codes_and_steps_are_numbered_by_position(tmp_path):
    p = one(write(tmp_path / "faucet_routing.tsv", FAUCET))
    assert p.kind == "kitchen faucet"
    assert graph(p) == FAUCET_GRAPH


@pytest.mark.parametrize(
    "name, text",
    [
        ("seq.md", "# Kitchen faucet kf3\n\n| Step | Operation | Tools | Time (s) | After |\n|---|---|---|---|---|\n"
                   "| 10 | Fit cartridge | cartridge tool | 35 | |\n| 20 | Screw bonnet nut | torque wrench | 25 | 10 |\n"
                   "| 30 | Mount spout | o-ring tool | 40 | 10 |\n| 40 | Leak test | test bench | 75 | 20, 30 |\n"),
        ("opcell.md", "# Kitchen faucet kf3\n\n| Operation | Tools | Time (s) | After |\n|---|---|---|---|\n"
                      "| Op 10 Fit cartridge | cartridge tool | 35 | |\n| OP20: Screw bonnet nut | torque wrench | 25 | op 10 |\n"
                      "| Op. 30 - Mount spout | o-ring tool | 40 | 10 |\n| Op 40 Leak test | test bench | 75 | 20, 30 |\n"),
        ("tens.txt", "Kitchen faucet kf3\n\n10. Fit cartridge: Tool: cartridge tool. Time: 35 s.\n"
                     "20. Screw bonnet nut: Tool: torque wrench. Time: 25 s. After: 10.\n"
                     "30. Mount spout: Tool: o-ring tool. Time: 40 s. After: 10.\n"
                     "40. Leak test: Tool: test bench. Time: 75 s. After: 20, 30.\n"),
        ("ops.txt", "Kitchen faucet kf3\n\nOp 10: Fit cartridge: Tool: cartridge tool. Time: 35 s.\n"
                    "Op 20: Screw bonnet nut: Tool: torque wrench. Time: 25 s. After: op 10.\n"
                    "Op 30 Mount spout: Tool: o-ring tool. Time: 40 s. After: 10.\n"
                    "OP40 - Leak test: Tool: test bench. Time: 75 s. After: 20, 30.\n"),
        ("zeros.csv", "Product,No.,Operation,Tools,Time,After\nkf3,010,Fit cartridge,cartridge tool,35,\n"
                      "kf3,020,Screw bonnet nut,torque wrench,25,010\nkf3,030,Mount spout,o-ring tool,40,010\n"
                      "kf3,040,Leak test,test bench,75,020;030\n"),
    ],
)
def test_op_codes_give_the_same_steps_in_every_layout(tmp_path, name, text):
    p = one(write(tmp_path / name, text))
    assert graph(p) == FAUCET_GRAPH


def test_kb_show_lists_op_codes_the_same_way_across_layouts(tmp_path):
    kb = tmp_path / "kb"
    write(kb / "faucet_routing.tsv", FAUCET)
    write(kb / "kf4.txt", "Kitchen faucet kf4\n\n10. Fit cartridge: Tool: cartridge tool. Time: 35 s.\n"
                          "20. Screw bonnet nut: Tool: torque wrench. Time: 25 s. After: 10.\n"
                          "30. Mount spout: Tool: o-ring tool. Time: 40 s. After: 10.\n"
                          "40. Leak test: Tool: test bench. Time: 75 s. After: 20, 30.\n")
    shown = {}
    for pid in ("kf3", "kf4"):
        res = cli("kb", "show", pid, "--kb", str(kb), "--json")
        assert res.returncode == 0, res.stderr
        data = json.loads(res.stdout)
        shown[pid] = ([(s["index"], s["op_code"]) for s in data["steps"]], data["precedence"])
    assert shown["kf3"] == shown["kf4"] == ([(1, "op 10"), (2, "op 20"), (3, "op 30"), (4, "op 40")],
                                           [[1, 2], [1, 3], [2, 4], [3, 4]])
    text = cli("kb", "show", "kf3", "--kb", str(kb)).stdout
    assert "4. op 40 Leak test" in text


@pytest.mark.parametrize("numbers", [["1", "2", "3"], ["1", "2", "4"], ["2", "3", "4"]])
def test_step_numbers_that_are_no_codes_stay_step_numbers(tmp_path, numbers):
    rows = "".join(f"{n},Op{n},5\n" for n in numbers)
    p = one(write(tmp_path / "pm1.csv", "Step,Operation,Time\n" + rows))
    assert [s.index for s in p.steps] == [int(n) for n in numbers] and all(s.op_code is None for s in p.steps)


# ---------------------------------------------------------------------------- more plant-style variants


def test_time_units_in_headers(tmp_path):
    for header, cell, seconds in [("Time [s]", "12", 12), ("Std. time (min)", "1.5", 90), ("Cycle time/s", "7", 7),
                                  ("Time, min", "2", 120), ("Time in min", "0,5", 30), ("Minutes", "3", 180),
                                  ("Std. time (min)", "45 s", 45), ("Duration (h)", "0.5", 1800), ("TIME (SEC)", "9", 9)]:
        p = one(write(tmp_path / "pm1.csv", f'Operation,"{header}"\nFit,"{cell}"\n'))
        assert p.steps[0].duration == seconds, header


def test_header_row_below_a_title_block_total_row_and_blank_rows(tmp_path):
    path = write(
        tmp_path / "routing.csv",
        "ROUTING SHEET,,,,\nProduct:,Hydraulic cylinder HC2,,,\nDate:,2026-12-01,,,\n,,,,\n"
        "OP.,OPERATION,TOOL(S),TIME [S],PRED.\n10,Insert rod,press,10,\n,,,,\n20,Fit seal,hand,12,10\n\n"
        "30,Close,wrench,5,20\nTotal,,,27,\n",
    )
    p = one(path)
    assert (p.id, p.kind) == ("HC2", "hydraulic cylinder")
    assert graph(p)[1] == [(1, "op 10", "Insert rod", 10, ("press",)), (2, "op 20", "Fit seal", 12, ("hand",)),
                           (3, "op 30", "Close", 5, ("wrench",))]
    # The 'Date:' line between the product's name and the header is kept as a note, as in Markdown; the bare
    # document label 'ROUTING SHEET' is none.
    assert p.precedence() == [(1, 2), (2, 3)] and p.notes == [
        "line 3 above the first step is read as a note, not a step: 'Date:,2026-12-01'"]
    wrong = one(write(tmp_path / "hc3.csv", "Operation,Time\nA,10\nB,12\nTotal time:,30\n"))
    assert len(wrong.steps) == 2 and "Total row" in wrong.notes[0] and "30 s" in wrong.notes[0] and "22 s" in wrong.notes[0]
    md = one(write(tmp_path / "hc4.md", "# HC4\n\n| Operation | Time |\n|---|---|\n| A | 10 |\n| **Total** | 10 |\n"))
    assert [s.operation for s in md.steps] == ["A"]
    xlsx = one(write_xlsx(tmp_path / "hc5.xlsx", [["Product: HC5"], [], ["Operation", "Time"], ["A", 10], [None, None], ["B", 3], ["Sum", 13]]))
    assert [s.operation for s in xlsx.steps] == ["A", "B"] and xlsx.notes == []


def test_a_successor_column_gives_the_same_precedence(tmp_path):
    p = one(write(tmp_path / "pm1.csv", "Op,Operation,Successors\n10,A,20; 30\n20,B,40\n30,C,40\n40,D,\n"))
    assert sorted(p.precedence()) == [(1, 2), (1, 3), (2, 4), (3, 4)]


# ---------------------------------------------------------------------------- title rows and document numbers


def test_a_long_decorated_title_row_names_the_product(tmp_path):
    rows = [["Routing sheet - miniature circuit breaker MCB6 (line 3, rev. 2)"], [],
            ["Op", "Operation", "Time (s)"], [10, "Fit contact", 12], [20, "Close case", 8]]
    for name in ("mcb6_routing.xlsx", "line3_routing.xlsx", "routing.xlsx"):
        p = one(write_xlsx(tmp_path / name, rows))
        assert (p.id, p.kind) == ("MCB6", "miniature circuit breaker"), name


@pytest.mark.parametrize(
    "heading",
    ["# Work instruction WI-114: espresso portafilter EX8 (rev. B)", "Work instruction WI-114 for espresso portafilter EX8",
     "# SOP-0042 Espresso portafilter EX8"],
)
def test_a_document_number_is_not_the_product(tmp_path, heading):
    for name in ("WI-114_portafilter.md", "work.md"):
        p = one(write(tmp_path / name, f"{heading}\n\n| Operation | Time |\n|---|---|\n| Fit basket | 5 |\n"))
        assert (p.id, p.kind, p.notes) == ("EX8", "espresso portafilter", []), (name, p.notes)


def test_a_document_number_in_the_file_name_names_no_product(tmp_path):
    path = write(tmp_path / "WI-114_portafilter.csv", "Operation,Time\nFit basket,5\n")
    with pytest.raises(InputError, match="no product"):
        read_document(path)


def test_a_line_with_an_id_not_read_as_a_name_is_noted_when_the_file_name_names_the_product(tmp_path):
    p = one(write(tmp_path / "hc2.csv", "Checked against HC3 drawings, lot 5.\nOperation,Time\nFit seal,5\n"))
    assert p.id == "hc2" and len(p.notes) == 1 and "HC3" in p.notes[0] and "file name" in p.notes[0]


# ---------------------------------------------------------------------------- more layouts of each kind


def test_a_markdown_table_without_outer_pipes(tmp_path):
    p = one(write(tmp_path / "pm9.md", "# Pump PM9\n\nOp | Operation | Time [s] | After\n---|---|---|---\n"
                                        "10 | Fit | 5 |\n20 | Wire | 6 | 10\n\nSome closing words.\n"))
    assert graph(p) == ("pm9", [(1, "op 10", "Fit", 5, ()), (2, "op 20", "Wire", 6, ())], [(1, 2)])


def test_numbered_steps_with_a_dash_and_a_total_line(tmp_path):
    p = one(write(tmp_path / "pm11.txt", "Pump PM11\n\n1) Fit base – fit the base plate. Tool: hand. Time: 5 s.\n\n"
                                          "2) Wire - connect the wires. Time: 6 s.\n\nTotal: 11 s\n"))
    assert [(s.operation, s.description) for s in p.steps] == [("Fit base", "fit the base plate."), ("Wire", "connect the wires.")]
    assert [s.duration for s in p.steps] == [5, 6] and p.notes == []
    wrong = one(write(tmp_path / "pm12.txt", "Pump PM12\n\n1. Fit base: x. Time: 5 s\n2. Wire: y. Time: 6 s\nTotal time: 12 s\n"))
    assert len(wrong.steps) == 2 and "12 s" in wrong.notes[0] and "11 s" in wrong.notes[0]


def test_qty_and_part_name_columns_go_with_the_part_numbers(tmp_path):
    p = one(write(tmp_path / "pm8.csv", "Product,Step,Operation,Part no.,Part description,Qty,Time\n"
                                        "pm8,1,Fit,p12,O-ring,2,5\npm8,2,Wire,p13;4711-001,cable;plug,1;2,6\npm8,3,Test,,,,7\n"))
    assert [[(u.name, u.part_number, u.quantity) for u in s.parts] for s in p.steps] == [
        [("O-ring", "p12", 2)], [("cable", "p13", 1), ("plug", "4711-001", 2)], []]
    assert p.notes == []
    bad = write(tmp_path / "pm9.csv", "Operation,Part no.,Qty\nFit,p12;p13,2\n")
    with pytest.raises(InputError, match="1 quantities for 2 parts") as err:
        read_document(bad)
    assert err.value.where == f"{bad}:2"


def test_prose_keeps_labelled_note_lines_as_notes_not_steps(tmp_path):
    path = write(tmp_path / "tc6.txt", "TC6 — horizontal toggle clamp, 230 V\nNote: wear gloves for all steps.\nRevision: C\n"
                                      "Fit base: fit the base plate p12 onto the fixture.\nPress pin: press pin p13 into the arm p14.\n")
    p = one(path, "prose")
    assert (p.id, p.kind) == ("TC6", "horizontal toggle clamp")
    assert [s.operation for s in p.steps] == ["Fit base", "Press pin"]
    assert len(p.notes) == 2 and "wear gloves" in p.notes[0] and "Revision" in p.notes[1]


def test_a_workbook_with_a_merged_title_wrapped_headers_seq_of_tens_and_a_formula_total(tmp_path):
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "KF3"
    ws.append(["Kitchen faucet kf3, rev. 2"])
    ws.merge_cells("A1:F1")
    ws.append(["Seq", "Operation", "Work content", "Tool(s)", "Time\n[min]", "Preceding\nops", "Station"])
    ws.append([10.0, "Fit cartridge", "Insert it.", "cartridge tool", 0.5, None, "S1"])
    ws.append([20.0, "Screw nut", "Tighten.", "torque wrench", 1, 10, "S1"])
    ws.append([None] * 7)
    ws.append([30, "Leak test", "Pressurise.", "bench", 1.5, "10\n20", "S2"])
    ws.append(["Total", None, None, None, "=SUM(E3:E6)", None, None])  # never calculated: no saved value
    wb.save(tmp_path / "faucets.xlsx")
    p = one(tmp_path / "faucets.xlsx")
    assert (p.id, p.kind) == ("kf3", "kitchen faucet")
    assert graph(p) == ("kf3", [(1, "op 10", "Fit cartridge", 30, ("cartridge tool",)), (2, "op 20", "Screw nut", 60, ("torque wrench",)),
                                (3, "op 30", "Leak test", 90, ("bench",))], [(1, 2), (1, 3), (2, 3)])
    assert [s.location for s in p.steps] == ["KF3!A3", "KF3!A4", "KF3!A6"]
    assert len(p.notes) == 1 and "'Station'" in p.notes[0] and "KF3!A2" in p.notes[0]


def test_markdown_revision_and_parts_tables_beside_the_step_table_are_skipped_with_a_note(tmp_path):
    p = one(write(tmp_path / "bv50.md", "# Work instruction: ball valve BV50\n\n| Rev | Date | Description |\n|---|---|---|\n"
                                        "| B | 2026-11-02 | new seat |\n\n## Parts list\n\n| Item | Part no. | Qty |\n|---|---|---|\n"
                                        "| 1 | p501 | 1 |\n\n## Steps\n\n| Step | Operation | Time (s) |\n|---|---|---|\n"
                                        "| 1 | Fit seat | 5 |\n| 2 | Fit ball | 6 |\n"))
    assert (p.id, p.kind, [s.operation for s in p.steps]) == ("BV50", "ball valve", ["Fit seat", "Fit ball"])
    assert len(p.notes) == 2 and "line 3" in p.notes[0] and "line 9" in p.notes[1]
    only = write(tmp_path / "bv51.md", "# Ball valve BV51\n\n| Item | Part no. | Qty |\n|---|---|---|\n| 1 | p501 | 1 |\n")
    with pytest.raises(InputError, match="no operation column") as err:
        read_document(only)
    assert err.value.where == f"{only}:3"


def test_a_step_column_of_op_names_holds_codes(tmp_path):
    p = one(write(tmp_path / "kf3.csv", "Step,Operation,Tools,Time,After\nOp 10,Fit cartridge,cartridge tool,35,\n"
                                        "Op 20,Screw bonnet nut,torque wrench,25,10\nOP30,Mount spout,o-ring tool,40,op 10\n"
                                        "Op. 40,Leak test,test bench,75,20; 30\n"))
    assert graph(p) == FAUCET_GRAPH


def test_predecessors_named_by_their_operation(tmp_path):
    p = one(write(tmp_path / "kf3.csv", "Op,Operation,Tools,Time,Preceding ops\n10,Fit cartridge,cartridge tool,35,\n"
                                        "20,Screw bonnet nut,torque wrench,25,Fit cartridge\n30,Mount spout,o-ring tool,40,fit cartridge\n"
                                        "40,Leak test,test bench,75,Screw bonnet nut; Mount spout\n"))
    assert graph(p) == FAUCET_GRAPH
    bad = write(tmp_path / "kf4.csv", "Op,Operation,Time,Preceding ops\n10,Fit cartridge,35,\n20,Screw nut,25,Fit the cartridge\n")
    with pytest.raises(InputError, match="cannot read the predecessor") as err:
        read_document(bad)
    assert err.value.where == f"{bad}:3"


def test_short_wrapped_continuations_without_words_stay_part_of_their_step(tmp_path):
    p = one(write(tmp_path / "pm1.txt", "Pump PM1\n\n1. Fit base: x. Time: 5 s.\n2. Fit bearing: press it. Part: 1 housing\n"
                                        "A-4711. After:\n1.\n"))
    assert p.steps[1].predecessors == [1] and p.steps[1].parts[0].part_number == "A-4711"


def test_numbered_fields_on_lines_of_their_own_and_sub_steps(tmp_path):
    p = one(write(tmp_path / "pm20.txt", "Pump PM20\n\n1. Fit base: fit it.\n   Tool: hand press\n   Part: 1 base p20\n   Time: 5 s\n"
                                         "1.1 Fit screw: turn it in.\n2. Wire: connect it\n   - Tool: crimp tool\n   - Time: 6 s\n   - After: 1\n"))
    s1, s2 = p.steps
    assert (s1.tools, [u.part_number for u in s1.parts], s1.duration) == (["hand press"], ["p20"], 5)
    assert (s2.operation, s2.tools, s2.duration, s2.predecessors) == ("Wire", ["crimp tool"], 6, [1])
    assert len(p.notes) == 1 and "sub-step" in p.notes[0] and "line 7" in p.notes[0]
