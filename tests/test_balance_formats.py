"""Problem files: our JSON, Scholl .IN2 and Otto .alb, including malformed files."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from assemplanner.balance.formats import read_problem
from assemplanner.errors import InputError

REPO = Path(__file__).resolve().parents[1]
from shared_data import SALBP, needs_shared

IN2 = "5\r\n3\r\n4\r\n2\r\n5\r\n1\r\n1,2\r\n1,3\r\n2,4\r\n3,4\r\n4,5\r\n-1,-1\r\n\r\nRemark: source (1993)\r\n"

ALB = """<number of tasks>
4

<cycle time>
10

<order strength>
0,5

<task times>
1 3
2 4
3 6
4 2

<precedence relations>
1,2
1,3
3,4

<end>
"""


def write(tmp_path: Path, name: str, text: str) -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_in2(tmp_path):
    p = read_problem(write(tmp_path, "G.IN2", IN2))
    assert p.name == "G"
    assert [t.time for t in p.tasks] == [3, 4, 2, 5, 1]
    assert ("4", "5") in p.precedence and len(p.precedence) == 5
    assert p.cycle_time is None


def test_alb(tmp_path):
    p = read_problem(write(tmp_path, "x.alb", ALB))
    assert p.cycle_time == 10
    assert [t.time for t in p.tasks] == [3, 4, 6, 2]
    assert sorted(p.precedence) == [("1", "2"), ("1", "3"), ("3", "4")]


def test_valve_json_files():
    for name in ("valve_table2.json", "valve_dataset_json.json"):
        p = read_problem(REPO / "benchmarks" / "data" / "valve" / name)
        assert p.n == 12 and p.total_time() == 1135
        assert p.stations == 5 and p.cycle_time == 250
        assert all(t.tools for t in p.tasks)
    t2 = read_problem(REPO / "benchmarks" / "data" / "valve" / "valve_table2.json")
    assert ("12", "3") in t2.precedence  # "3 after 12", as the paper's Table 2 prints it


@pytest.mark.parametrize(
    "text, line, needle",
    [
        ("x\n", 1, "number of tasks"),
        ("3\n1\n2\n", 3, "only 2 time lines"),
        ("2\n1\nz\n-1,-1\n", 3, "time of task 2"),
        ("2\n1\n2\n1;2;3\n-1,-1\n", 4, "precedence pair"),
        ("2\n1\n2\n1,5\n-1,-1\n", 4, "outside 1..2"),
        ("2\n1\n2\n1,2\n", 4, "terminator"),
        ("2\n1\n2\n1,2\n2,1\n-1,-1\n", None, "cycle"),
    ],
)
def test_malformed_in2(tmp_path, text, line, needle):
    path = write(tmp_path, "bad.IN2", text)
    with pytest.raises(InputError, match=needle) as exc:
        read_problem(path)
    if line is not None:
        assert exc.value.where == f"{path}:{line}"


@pytest.mark.parametrize(
    "text, line, needle",
    [
        ("<number of tasks>\n2\n<task times>\n1 3\n2 x\n<end>\n", 5, "time of task 2"),
        ("<number of tasks>\n2\n<task times>\n1 3\n3 1\n<end>\n", 5, "outside 1..2"),
        ("<number of tasks>\n2\n<task times>\n1 3\n<end>\n", 3, "task 2 has no time"),
        ("<number of tasks>\n2\n<task times>\n1 3\n2 4\n<precedence relations>\n1-2\n<end>\n", 7, "precedence pair"),
        ("stray\n<number of tasks>\n1\n", 1, "outside a <section>"),
        ("<number of tasks>\n1\n<number of tasks>\n1\n", 3, "appears twice"),
        ("<cycle time>\n5\n", 1, "missing the <number of tasks>"),
    ],
)
def test_malformed_alb(tmp_path, text, line, needle):
    path = write(tmp_path, "bad.alb", text)
    with pytest.raises(InputError, match=needle) as exc:
        read_problem(path)
    assert exc.value.where == f"{path}:{line}"


def test_malformed_json_has_line(tmp_path):
    path = write(tmp_path, "p.json", '{\n  "tasks": [\n    {"id": "1", "time": 3},\n  ]\n}\n')
    with pytest.raises(InputError, match="invalid JSON") as exc:
        read_problem(path)
    assert exc.value.where.startswith(f"{path}:")


def test_unknown_suffix_and_missing_file(tmp_path):
    with pytest.raises(InputError, match="unknown problem file type"):
        read_problem(write(tmp_path, "p.txt", "1"))
    with pytest.raises(InputError, match="no such problem file"):
        read_problem(tmp_path / "nope.json")


def test_json_schema_file(tmp_path):
    data = {"tasks": [{"id": "a", "time": 1.5, "tools": "press"}, {"id": "b", "time": 2}], "precedence": [["a", "b"]], "cycle_time": 4}
    p = read_problem(write(tmp_path, "p.json", json.dumps(data)))
    assert p.tasks[0].tools == ["press"] and p.scale() == 10


@needs_shared("salbp")
def test_real_files_parse():
    # Scholl's files carry remarks (in a DOS code page) after the terminator.
    for name in ("ARC111", "WARNECKE", "MERTENS"):
        p = read_problem(SALBP / "scholl" / "instances" / f"{name}.IN2")
        assert p.n > 0
    arc = read_problem(SALBP / "scholl" / "instances" / "ARC111.IN2")
    assert arc.n == 111 and arc.total_time() == 150399 and max(t.time for t in arc.tasks) == 5689
    alb = read_problem(SALBP / "otto2013" / "small_n20" / "instance_n=20_1.alb")
    assert alb.n == 20 and alb.cycle_time == 1000


def test_fuzz_findings_are_input_errors():
    """Inputs the fuzzer (tests/fuzz_targets.py) found breaking the readers, kept as cases."""
    from assemplanner.balance.formats import read_alb_text, read_json_text
    from assemplanner.errors import InputError

    bad_alb = "<number of tasks>\n-1\n<order strength>\n10\n<cycle time>\n0,500\n<task times>"
    with pytest.raises(InputError, match="must be positive") as err:
        read_alb_text(bad_alb, "x.alb")
    assert err.value.where == "x.alb:2"
    huge = "<number of tasks>\n99999999999999999\n<task times>\n1 3\n<end>\n"
    with pytest.raises(InputError, match="task 2 has no time"):
        read_alb_text(huge, "x.alb")  # without building a set of all the declared tasks
    base = {"tasks": [{"id": "1", "time": 3}, {"id": "2", "time": 4}], "cycle_time": 5}
    for change, words in (({"precedence": -1}, "'precedence'"), ({"cycle_time": 10**400}, "too large"),
                          ({"stations": True}, "stations must be a positive integer"),
                          ({"station_tools": {"1": 5}}, "station_tools"), ({"must_share": [1]}, "'must_share'"),
                          ({"tasks": [{"id": [1], "time": 1}]}, "task ID"), ({"tasks": [{"id": "1", "time": 10**400}]}, "too large"),
                          ({"tool_copies": {"press": False}}, "tool_copies"), ({"cycle_time": float("nan")}, "finite")):
        with pytest.raises(InputError, match=words):
            read_json_text(json.dumps({**base, **change}), "p.json")
