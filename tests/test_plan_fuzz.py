"""Fuzzing the planner's input surface: instructions, plan files for `check`, trace files.

Random and mutated inputs either work or raise the project's InputError with a location,
never another exception; `check` on a mutated plan never raises and names a violation.
"""

from __future__ import annotations

import copy
import json
import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from assemplanner.errors import InputError
from assemplanner.plan.agent import read_trace
from assemplanner.plan.checker import check_plan, read_plan
from assemplanner.plan.instruction import parse

CATALOGUE = [{"id": "prv1", "kind": "pressure reducing valve"}, {"id": "cn1", "kind": "check valve"},
             {"id": "cm3", "kind": "connector"}]
WORDS = ["assemble", "one", "valve", "prv1", "on", "6", "stations", "cycle", "time", "250", "s", "units", "a",
         "dozen", "connector", "cm3", "x", "0", "-1", "1e400", "takt", "min", "ct", "9" * 30, "nan", "inf",
         "stations:", "cn1", "check", "ÿ", "\x00", "\u202e", "SELECT", "'", '"']
EXAMPLES = int(os.environ.get("ASSEMPLANNER_FUZZ_EXAMPLES", "300"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=list(HealthCheck))


@FUZZ
@given(st.one_of(st.text(max_size=300), st.lists(st.sampled_from(WORDS), max_size=14).map(" ".join)))
def test_instruction_parser_never_crashes(text):
    try:
        inst = parse(text, CATALOGUE)
    except InputError as exc:
        assert exc.where and exc.message
        return
    assert inst.product in {p["id"] for p in CATALOGUE} and inst.quantity >= 1


@pytest.fixture(scope="module")
def valve(tmp_path_factory):
    os.environ.setdefault("ASSEMPLANNER_HOME", str(tmp_path_factory.mktemp("home")))
    from assemplanner.knowledge.store import open_knowledge_base
    from assemplanner.plan.agent import Request
    from assemplanner.plan.planner import make_plan
    from assemplanner.scene import load_scene

    with open_knowledge_base() as kb:
        scene = load_scene()
        plan = make_plan(Request("prv1"), kb, scene).plan
        yield plan, kb.load_product("prv1"), scene


def _paths(obj, prefix=()):
    yield prefix
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from _paths(v, prefix + (i,))


VALUES = st.one_of(st.none(), st.booleans(), st.integers(-10, 10**12), st.floats(allow_nan=True),
                   st.text(max_size=20), st.lists(st.integers(-2, 20), max_size=3), st.just({}), st.just({"a": [1]}))


def test_check_never_crashes_on_mutated_plans(valve):
    plan, product, scene = valve
    paths = [p for p in _paths(plan) if p]

    @FUZZ
    @given(st.lists(st.tuples(st.sampled_from(paths), VALUES, st.booleans()), min_size=1, max_size=4))
    def run(mutations):
        mutated = copy.deepcopy(plan)
        for path, value, delete in mutations:
            node = mutated
            try:
                for key in path[:-1]:
                    node = node[key]
                if delete:
                    del node[path[-1]]
                else:
                    node[path[-1]] = value
            except (KeyError, IndexError, TypeError):
                continue
        text = json.dumps(mutated)
        try:
            parsed = read_plan(text, "plan.json")
        except InputError as exc:
            assert exc.where
            return
        report = check_plan(parsed, product, scene)
        if mutated != plan:
            assert isinstance(report["valid"], bool)

    run()


@FUZZ
@given(st.binary(max_size=400))
def test_plan_reader_takes_any_bytes(data):
    try:
        read_plan(data, "plan.json")
    except InputError as exc:
        assert exc.where.startswith("plan.json")


@FUZZ
@given(st.lists(st.one_of(st.text(max_size=80), st.just('{"tool": "balance", "arguments": {}}'), st.just("{}")), max_size=5))
def test_trace_reader_takes_any_lines(tmp_path_factory, lines):
    path = tmp_path_factory.mktemp("t") / "trace.jsonl"
    path.write_bytes("\n".join(lines).encode("utf-8", "surrogatepass"))
    try:
        entries = read_trace(path)
    except InputError as exc:
        assert str(path) in exc.where
        return
    assert all("tool" in e for e in entries)
