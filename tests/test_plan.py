"""SchedAgent end to end on real stores and real scenes: policies, conflicts, parsing, check."""

from __future__ import annotations

import copy
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from assemplanner.errors import InputError
from assemplanner.knowledge.store import open_knowledge_base
from assemplanner.plan.agent import Refusal, Request
from assemplanner.plan.checker import check_plan, read_plan
from assemplanner.plan.instruction import parse
from assemplanner.plan.planner import make_plan
from assemplanner.plan.scenes import generate_scene
from assemplanner.scene import load_scene
from assemplanner.scene.model import Stock

CLI = str(Path(sys.executable).with_name("assemplanner"))


@pytest.fixture(scope="module")
def home(tmp_path_factory):
    path = tmp_path_factory.mktemp("home")
    old = os.environ.get("ASSEMPLANNER_HOME")
    os.environ["ASSEMPLANNER_HOME"] = str(path)
    yield path
    if old is None:
        os.environ.pop("ASSEMPLANNER_HOME", None)
    else:
        os.environ["ASSEMPLANNER_HOME"] = old


@pytest.fixture(scope="module")
def kb(home):
    with open_knowledge_base() as base:
        yield base


@pytest.fixture(scope="module")
def valve_plan(kb):
    return make_plan(Request("assemble one valve"), kb, load_scene())


def tools_of(outcome):
    return [e.tool for e in outcome.trace]


# ---------------------------------------------------------------------------- the main job


def test_valve_plan_is_complete_optimal_and_checked(valve_plan):
    plan = valve_plan.plan
    assert plan["product"] == "prv1" and plan["status"] == "complete"
    assert plan["cycle_time"] == 240 and plan["lower_bound"] == 240 and plan["optimal"] is True
    assert len(plan["stations"]) == 5
    assert sorted(i for st in plan["stations"] for i in st["steps"]) == list(range(1, 13))
    assert plan["check"]["valid"] and plan["check"]["task"]
    assert {"instruction", "product", "quantity", "status", "cycle_time", "lower_bound", "optimal", "stations",
            "subtasks", "missing", "assumptions"} <= set(plan)
    for s in plan["subtasks"]:
        assert {"id", "station", "action", "item", "kind", "from", "to", "step", "labels", "text"} <= set(s)


def test_rules_policy_follows_algorithm_1(valve_plan):
    seq = tools_of(valve_plan)
    assert seq[:4] == ["find_product", "get_process", "workstations", "balance"]
    assert seq[4] == "get_resources" and seq[-1] == "finish"
    assert set(seq[5:-1]) == {"locate"} and len(seq[5:-1]) == 16  # 4 tools + 12 parts, one call each
    assert not any(e.error for e in valve_plan.trace)


def test_subtasks_fetch_each_tool_per_station_and_each_part_once(valve_plan):
    plan = valve_plan.plan
    picks = [s for s in plan["subtasks"] if s["action"] == "pick"]
    parts = [s["item"] for s in picks if s["kind"] == "part"]
    assert sorted(parts) == sorted(set(parts)) and len(parts) == 12
    for st in plan["stations"]:
        tools = {s["item"] for s in picks if s["kind"] == "tool" and s["station"] == st["index"]}
        assert tools == set(st["tools"])
    # every pick is followed by its place, before the process of the step that needs it
    order = {s["id"]: k for k, s in enumerate(plan["subtasks"])}
    for s in picks:
        place = next(p for p in plan["subtasks"] if p["action"] == "place" and p["item"] == s["item"] and p["station"] == s["station"])
        proc = next(p for p in plan["subtasks"] if p["action"] == "process" and p["step"] == s["step"])
        assert order[s["id"]] < order[place["id"]] < order[proc["id"]]
        assert s["labels"] == ["location", "object"] and place["labels"] == ["location"]


def test_trace_replay_reproduces_the_plan(kb, tmp_path):
    trace = tmp_path / "t.jsonl"
    first = make_plan(Request("prv1"), kb, load_scene(), trace_path=trace)
    lines = [json.loads(x) for x in trace.read_text().splitlines()]
    assert [x["tool"] for x in lines] == tools_of(first)
    assert {"step", "thought", "tool", "arguments", "observation", "time", "tokens"} <= set(lines[0])
    again = make_plan(Request("prv1"), kb, load_scene(), replay_trace=trace)
    strip = lambda p: {k: v for k, v in p.items() if k not in ("policy",)}  # noqa: E731
    assert strip(again.plan) == strip(first.plan)


# ---------------------------------------------------------------------------- instructions


CATALOGUE = [{"id": "prv1", "kind": "pressure reducing valve"}, {"id": "cn1", "kind": "check valve"},
             {"id": "cn2", "kind": "check valve"}, {"id": "cm3", "kind": "connector"}, {"id": "bv40", "kind": "ball valve"}]


@pytest.mark.parametrize("text,product,qty,stations,ct", [
    ("assemble a pressure reducing valve", "prv1", 1, None, None),
    ("prv1", "prv1", 1, None, None),
    ("connector cm3", "cm3", 1, None, None),
    ("the ball valve BV40", "bv40", 1, None, None),
    ("2 valves prv1", "prv1", 2, None, None),
    ("20 units of cm3 on 6 stations", "cm3", 20, 6, None),
    ("assemble cm3, cycle time 250 s", "cm3", 1, None, 250.0),
    ("three check valves cn2 with a takt time of 2 min", "cn2", 3, None, 120.0),
    ("a dozen prv1 on four stations", "prv1", 12, 4, None),
    ("assemble cm3, takt 90 s", "cm3", 1, None, 90.0),
    ("assemble a connector cm3 for a customer", "cm3", 1, None, None),
])
def test_instruction_parsing(text, product, qty, stations, ct):
    inst = parse(text, CATALOGUE)
    assert (inst.product, inst.quantity, inst.stations, inst.cycle_time) == (product, qty, stations, ct)


@pytest.mark.parametrize("text,words", [
    ("assemble one valve", ["could mean", "prv1", "cn1", "bv40"]),
    ("a check valve", ["could mean", "cn1", "cn2"]),
    ("assemble a gate valve", ["no product"]),
    ("build the widget W7", ["no product 'W7'"]),
    ("", ["empty"]),
])
def test_ambiguous_and_unknown_products_are_refused_with_candidates(text, words):
    with pytest.raises(InputError) as err:
        parse(text, CATALOGUE)
    for w in words:
        assert w in str(err.value)


@pytest.mark.parametrize("text,words", [
    ("assemble one prv1 in 100 s", ["'in 100 s' is a time", "cycle time"]),
    ("assemble prv1 within 2 minutes", ["'within 2 minutes' is a time"]),
    ("build pressure reducing valves in 100 s", ["'in 100 s' is a time"]),  # never 100 units
    ("assemble 3 prv1 by 17", ["the number 17"]),
])
def test_numbers_the_planner_cannot_place_are_refused_not_ignored(text, words):
    with pytest.raises(InputError) as err:
        parse(text, CATALOGUE)
    for w in words:
        assert w in str(err.value)


def test_a_blocked_plan_prints_why_and_no_empty_tables(home):
    r = subprocess.run([CLI, "plan", "assemble one valve with a cycle time of 100 s"], capture_output=True, text=True)
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert "blocked, no cycle time" in r.stdout and "cycle time 0 s" not in r.stdout
    assert "infeasible" in r.stdout and "nothing to execute" in r.stdout and "Station allocation" not in r.stdout


def test_unknown_product_is_exit_2_with_candidates(home):
    r = subprocess.run([CLI, "plan", "assemble the gearbox GB9"], capture_output=True, text=True)
    assert r.returncode == 2 and "GB9" in r.stderr and "prv1" in r.stderr and "Traceback" not in r.stderr


# ---------------------------------------------------------------------------- conflicts (Fig. 2)


def test_cycle_time_infeasible_backtracks_to_more_stations(kb):
    out = make_plan(Request("prv1 on 4 stations", cycle_time=250), kb, load_scene())
    plan = out.plan
    assert plan["status"] == "complete" and len(plan["stations"]) == 5 and plan["cycle_time"] <= 250
    assert any("backtracked" in c for c in plan["conflicts"])
    assert [e.arguments.get("max_stations") for e in out.trace if e.tool == "balance"] == [4, 5]


def test_a_cycle_time_limit_gives_the_fewest_stations_then_the_shortest_cycle_time(kb):
    """Under 300 s prv1 needs 5 stations (4 take 308 s); on 5 the proven optimum is 240 s, not
    the first 5-station plan under the limit (295 s, one station full and the others idle)."""
    plan = make_plan(Request("prv1, cycle time 300 s"), kb, load_scene()).plan
    assert plan["status"] == "complete" and plan["check"]["valid"]
    assert len(plan["stations"]) == 5 and plan["cycle_time"] == 240 and plan["lower_bound"] == 240 and plan["optimal"]
    assert max(st["load"] for st in plan["stations"]) == 240


def test_cycle_time_infeasible_on_the_whole_line_reports_the_bound(kb):
    out = make_plan(Request("prv1", cycle_time=150), kb, load_scene())
    plan = out.plan
    assert plan["status"] == "blocked"
    assert any("150" in c for c in plan["conflicts"])
    last = [e for e in out.trace if e.tool == "balance"][-1]
    assert "max_stations" not in last.arguments  # asked how many stations it would take


def test_missing_resource_blocks_the_plan_and_names_the_steps(kb):
    scene = load_scene()
    scene.stock = [s for s in scene.stock if s.item != "pressing tool"]
    plan = make_plan(Request("prv1"), kb, scene).plan
    assert plan["status"] == "blocked"
    miss = [m for m in plan["missing"] if m["item"] == "pressing tool"]
    assert miss and miss[0]["steps"] == [2, 10]
    r = subprocess.run([CLI, "plan", "prv1", "--json"], capture_output=True, text=True)
    assert r.returncode == 0


def test_standard_times_when_the_document_gives_none(tmp_path):
    doc = tmp_path / "valve.txt"
    doc.write_text("Assembly Process for check valve cn1\n\n"
                   "1. Install O-ring: fit O-ring p175 into plug p111. Tool: O-ring tool. Part: 1 O-ring p175, 1 plug p111.\n"
                   "2. Install spring: place spring p115 inside. Tool: general tool. Part: 1 spring p115.\n"
                   "3. Apply torque: apply torque to product. Tool: thread tightening tool.\n", encoding="utf-8")
    with open_knowledge_base(kb_dir=tmp_path) as base:
        product = base.load_product("cn1")
        scene = generate_scene([product], 2, "t")
        plan = make_plan(Request("cn1"), base, scene).plan
    assert plan["status"] == "complete" and plan["check"]["valid"]
    assert plan["estimated_times"] and all(s["estimated"] for s in plan["steps"])
    assert any("standard-time estimates" in a for a in plan["assumptions"])


def test_too_few_tool_copies_rebalances_with_the_tool_limited(kb):
    scene = load_scene()
    for s in scene.stock:
        if s.item == "pressing tool":
            s.quantity = 1
    out = make_plan(Request("prv1"), kb, scene)
    plan = out.plan
    balances = [e for e in out.trace if e.tool == "balance"]
    assert len(balances) == 2 and balances[1].arguments["tool_copies"]["pressing tool"] == 1
    assert plan["status"] == "complete" and plan["check"]["valid"]
    users = [st["index"] for st in plan["stations"] if "pressing tool" in st["tools"]]
    assert len(users) == 1 and plan["cycle_time"] > 240
    assert any("rebalanced" in c for c in plan["conflicts"])


def test_more_stations_than_the_scene_has_is_blocked(kb):
    plan = make_plan(Request("prv1 on 7 stations"), kb, load_scene()).plan
    assert plan["status"] == "blocked" and any("7 stations" in c for c in plan["conflicts"])


# ---------------------------------------------------------------------------- check rejects


def _broken(valve_plan, change):
    plan = copy.deepcopy(valve_plan.plan)
    change(plan)
    return check_plan(plan, valve_plan_product(), load_scene())


_PRODUCT = {}


def valve_plan_product():
    return _PRODUCT["prv1"]


@pytest.fixture(autouse=True, scope="module")
def _product(kb):
    _PRODUCT["prv1"] = kb.load_product("prv1")


def _drop_step(plan):
    plan["stations"][0]["steps"].remove(8)


def _swap_precedence(plan):
    plan["stations"][0]["steps"], plan["stations"][4]["steps"] = plan["stations"][4]["steps"], plan["stations"][0]["steps"]


def _overload(plan):
    plan["cycle_time"] = 200


def _wrong_shelf(plan):
    s = next(s for s in plan["subtasks"] if s["action"] == "pick" and s["kind"] == "part")
    s["from"]["shelf"] = "Shelf 1"


def _tool_never_placed(plan):
    plan["subtasks"] = [s for s in plan["subtasks"] if not (s["action"] in ("pick", "place") and s["item"] == "O-ring tool")]


def _extraneous(plan):
    pick = copy.deepcopy(next(s for s in plan["subtasks"] if s["action"] == "pick" and s["item"] == "pressing tool"))
    pick["station"] = 1
    pick["id"] = "X1"
    plan["subtasks"].insert(0, pick)


@pytest.mark.parametrize("change,words", [
    (_drop_step, "step 8"), (_swap_precedence, "precedence"), (_overload, "overloaded"),
    (_wrong_shelf, "Shelf 1"), (_tool_never_placed, "never placed"), (_extraneous, "extraneous"),
])
def test_check_rejects_broken_plans(valve_plan, change, words):
    report = _broken(valve_plan, change)
    assert not report["valid"] and not report["task"]
    assert any(words in v["message"] for v in report["violations"]), report["violations"][:3]
    if change is _wrong_shelf:
        assert report["location"] < 1 and report["violations"][0]["subtask"] == "S003"
    if change is _extraneous:
        assert any(v["subtask"] == "X1" for v in report["violations"])


def test_check_cli_exit_codes(valve_plan, tmp_path, home):
    good = tmp_path / "plan.json"
    good.write_text(json.dumps(valve_plan.plan))
    r = subprocess.run([CLI, "check", str(good), "--json"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["task"] is True
    bad = copy.deepcopy(valve_plan.plan)
    _wrong_shelf(bad)
    (tmp_path / "bad.json").write_text(json.dumps(bad))
    r = subprocess.run([CLI, "check", str(tmp_path / "bad.json")], capture_output=True, text=True)
    assert r.returncode == 1 and "S003" in r.stdout
    (tmp_path / "broken.json").write_text('{"product": "prv1",\n "stations": [}')
    r = subprocess.run([CLI, "check", str(tmp_path / "broken.json")], capture_output=True, text=True)
    assert r.returncode == 2 and "broken.json:2" in r.stderr
    for text in ("", "[]", '{"product": 3}'):
        (tmp_path / "x.json").write_text(text)
        r = subprocess.run([CLI, "check", str(tmp_path / "x.json")], capture_output=True, text=True)
        assert r.returncode == 2 and "Traceback" not in r.stderr


def test_read_plan_refuses_non_plans():
    for text in ("", "null", "[1]", '{"product": "prv1"}'):
        with pytest.raises(InputError):
            read_plan(text, "p.json")


def test_plan_cli_writes_json_and_markdown(home, tmp_path):
    out = tmp_path / "p.json"
    r = subprocess.run([CLI, "plan", "assemble one valve", "-o", str(out), "--markdown"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert json.loads(out.read_text())["cycle_time"] == 240
    assert "## Station 1" in r.stdout and "| S001 | pick |" in r.stdout


def test_no_balance_fits_the_tool_copies_so_the_tool_is_handed_over(kb):
    scene = load_scene()
    for s in scene.stock:
        if s.item == "general tool":
            s.quantity = 1
    out = make_plan(Request("prv1", cycle_time=300), kb, scene)
    plan = out.plan
    limited = [e for e in out.trace if e.tool == "balance" and e.arguments.get("tool_copies")]
    assert limited and limited[-1].observation["status"] == "infeasible"
    assert plan["status"] == "complete" and plan["check"]["valid"]
    handed = [s for s in plan["subtasks"] if s["action"] == "transfer" and s["item"] == "general tool"]
    picked = [s for s in plan["subtasks"] if s["action"] == "pick" and s["item"] == "general tool"]
    assert len(picked) == 1 and handed and all(s["from"]["station"] < s["station"] for s in handed)
    assert any("handed over" in c for c in plan["conflicts"])


def test_quantity_carries_into_the_plan_times(kb):
    plan = make_plan(Request("assemble 20 units of prv1"), kb, load_scene()).plan
    assert plan["quantity"] == 20 and plan["flow_time"] == 5 * 240
    assert plan["total_time"] == 5 * 240 + 19 * 240


def test_bench_plan_scores_every_product(home, tmp_path):
    from assemplanner.bench.plan import run

    data = Path(__file__).resolve().parents[1] / "benchmarks" / "data" / "assemplanner-paper"
    result = run(data, ablations=False, work=tmp_path / "kb")
    row = result.rows[0]
    assert row["products"] == 39 and row["task"] == 1.0 and row["refusals_right"] == row["refusals"] == 3
    assert row["optimal"] == 1.0
    prv1 = next(c for c in result.cases["full"] if c.name == "prv1")
    assert prv1.plan["cycle_time"] == 240
    # the valves on the paper's own (imported) scene: every plan blocked names what it lacks
    paper = result.paper_scene
    assert len(paper["plans"]) == 20
    assert all(p["missing"] for p in paper["plans"] if p["status"] == "blocked")


def test_tools_validate_every_call_and_answer_errors_as_observations(kb):
    from assemplanner.plan.tools import Context, call, openai_tools

    ctx = Context(kb=kb, scene=load_scene())
    names = {t["function"]["name"] for t in openai_tools(ctx)}
    assert {"find_product", "get_process", "standard_times", "get_resources", "ask_knowledge", "balance", "locate",
            "scene_contents", "workstations", "finish"} == names
    obs, failed = call(ctx, "teleport", {})
    assert failed and "unknown tool" in obs["error"]
    obs, failed = call(ctx, "balance", {"product": "prv1", "stations": "five"})
    assert failed and "stations" in obs["error"]
    obs, failed = call(ctx, "get_process", {"product": "prv9"})
    assert failed and "prv9" in obs["error"]
    obs, failed = call(ctx, "ask_knowledge", {"question": "Which tools does prv1 need?"})
    assert not failed and "pressing tool" in obs["answer"]
    obs, failed = call(ctx, "locate", {"item": "P201", "kind": "part"})
    assert not failed and obs["locations"][0]["shelf"] and obs["quantity"] == 40
    obs, failed = call(ctx, "locate", {"item": "p999"})
    assert not failed and obs["locations"] == [] and obs["quantity"] == 0
    ablated = Context(kb=kb, scene=load_scene(), use_scene=False)
    assert "locate" not in {t["function"]["name"] for t in openai_tools(ablated)}


@pytest.mark.parametrize("args,where", [
    (["prv1", "--trace", "/nonexistent/t.jsonl"], "--trace"),
    (["prv1", "-o", "/"], "--output"),
    (["prv1 cycle time 1e400 s"], "INSTRUCTION"),
    (["prv1", "--kb", "/nonexistent"], "--kb"),
    (["prv1", "--cycle-time", "nan"], "--cycle-time"),
    (["prv1", "--stations", "0"], "--stations"),
    (["prv1", "--shots", "5"], "--shots"),
    (["x" * 5000], "INSTRUCTION"),
])
def test_plan_bad_input_is_one_line_and_exit_2(home, args, where):
    r = subprocess.run([CLI, "plan", *args], capture_output=True, text=True)
    assert r.returncode == 2 and where in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test_too_few_parts_for_the_quantity_blocks_with_counts(kb):
    plan = make_plan(Request("assemble 50 units of prv1"), kb, load_scene()).plan  # the cell stocks 40 of each part
    assert plan["status"] == "blocked"
    m = next(m for m in plan["missing"] if m["item"] == "p201")
    assert m["needed"] == 50 and m["available"] == 40 and m["steps"] == [1]


def test_plan_names_the_source_document_line(valve_plan):
    first = valve_plan.plan["steps"][0]
    assert first["source"] == "prv1.md:9"
    assert not valve_plan.plan["kb"].endswith("store")


def test_a_kb_folder_keeps_its_scene_in_scenes_and_ingest_leaves_it_alone(tmp_path):
    from assemplanner.knowledge.ingest import expand_paths
    from assemplanner.knowledge.store import packaged_kb_dir
    from assemplanner.scene import rdf as scene_rdf

    (tmp_path / "prv1.md").write_bytes((packaged_kb_dir() / "prv1.md").read_bytes())
    (tmp_path / "scenes").mkdir()
    scene_rdf.write(load_scene(), tmp_path / "scenes" / "cell.ttl")
    assert expand_paths([tmp_path]) == [tmp_path / "prv1.md"]
    r = subprocess.run([CLI, "plan", "prv1", "--kb", str(tmp_path), "--json"], capture_output=True, text=True,
                       env={**os.environ, "ASSEMPLANNER_HOME": str(tmp_path / "home")})
    assert r.returncode == 0, r.stderr
    plan = json.loads(r.stdout)
    assert plan["scene"]["source"].endswith("cell.ttl") and plan["cycle_time"] == 240


# ---------------------------------------------------------------------------- the plan's structure for its readers


@pytest.mark.parametrize("path,value,message", [
    (("subtasks",), 0, "subtasks must be a list, not 0"),
    (("subtasks", 2, "station"), "1", "subtasks[2].station must be an integer, not \"1\""),
    (("stations", 0, "steps"), [1, "8"], "stations[0].steps[1] must be an integer"),
    (("subtasks", 0, "action"), "fly", "subtasks[0].action is \"fly\"; expected one of"),
    (("subtasks", 0, "to", "position"), [1, 2], "subtasks[0].to.position must hold 3 numbers"),
    (("steps", 0, "index"), None, "steps[0].index must be an integer, not null"),
])
def test_a_plan_with_a_wrong_type_is_one_error_naming_the_field(valve_plan, path, value, message):
    import copy

    from assemplanner.plan.schema import validate_plan

    validate_plan(valve_plan.plan, "plan.json")  # the planner's own plans fit the format
    bad = copy.deepcopy(valve_plan.plan)
    node = bad
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    with pytest.raises(InputError) as err:
        validate_plan(bad, "plan.json")
    assert message in str(err.value) and err.value.where == "plan.json"
