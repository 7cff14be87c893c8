"""Hand-made plans in the format of docs/plan-format.md, for the report tests.

`prv1_plan()` is the case-study valve as the planner would write it (the steps of kb/prv1.md,
the proven 240 s balance on the packaged valve cell), `blocked_plan()` the same product on a
scene that lacks a tool and a part, and `generated_plan(n)` a random line of n steps on a
generated scene. `build_plan` derives the subtasks from the steps and stations by the rules of
docs/plan-format.md; the tests at the bottom check the fixtures against those rules, so a
report test never renders a plan the format forbids.
"""

from __future__ import annotations

import math
import random
from typing import Any, Optional

from assemplanner.scene import load_scene
from assemplanner.scene.layout import Item, lay_out
from assemplanner.scene.model import Scene, item_key

# kb/prv1.md: (op code, operation, op type, tools, parts, seconds, after (op codes), line)
PRV1 = [
    ("10", "Install seat O-ring", "oring_fitting", ["O-ring tool"], [("p201", "O-ring", "assembly"), ("p202", "valve seat", "base")], 124, [], 9),
    ("20", "Press-fit valve seat", "press_fit", ["pressing tool"], [("p203", "valve body", "base"), ("p202", "valve seat", "assembly")], 82, ["10"], 10),
    ("30", "Install diaphragm", "place", ["general tool"], [("p204", "diaphragm", "assembly")], 71, ["120"], 11),
    ("40", "Install spring seat", "place", ["general tool"], [("p206", "pressure spring", "base"), ("p205", "spring seat", "assembly")], 94, [], 12),
    ("50", "Install spring assembly", "place", ["general tool"], [("p207", "bonnet", "assembly")], 72, ["30", "40"], 13),
    ("60", "Pre-tighten bonnet", "screw", ["thread tightening tool"], [], 67, ["50"], 14),
    ("70", "Apply torque", "screw", ["thread tightening tool"], [], 78, ["50"], 15),
    ("80", "Install stem O-ring", "oring_fitting", ["O-ring tool"], [("p208", "O-ring", "assembly"), ("p209", "valve stem", "base")], 102, [], 16),
    ("90", "Insert valve stem", "insert", ["general tool"], [("p210", "valve core", "base"), ("p209", "valve stem", "assembly")], 138, ["80"], 17),
    ("100", "Press-fit guide bushing", "press_fit", ["pressing tool"], [("p203", "valve body", "base"), ("p211", "guide bushing", "assembly")], 102, [], 18),
    ("110", "Install stem assembly", "insert", ["general tool"], [("p203", "valve body", "base")], 147, ["90", "100"], 19),
    ("120", "Tighten lock nut", "screw", ["thread tightening tool"], [("p212", "lock nut", "assembly")], 58, ["110"], 20),
]
# The proven optimum of `assemplanner balance prv1 --stations 5` (CT 240 s = lower bound).
PRV1_STATIONS = [[1, 8], [9, 10], [11, 12], [4, 3, 5], [2, 6, 7]]


def prv1_steps() -> list[dict[str, Any]]:
    by_code = {row[0]: i + 1 for i, row in enumerate(PRV1)}
    steps = []
    for i, (code, op, op_type, tools, parts, seconds, after, line) in enumerate(PRV1, start=1):
        steps.append({
            "index": i, "operation": op, "op_code": code, "op_type": op_type,
            "description": f"{op} (kb/prv1.md, op {code}).", "duration": seconds, "estimated": False,
            "predecessors": [by_code[a] for a in after], "tools": list(tools),
            "parts": [{"part_number": pn, "name": name, "quantity": 1, "role": role} for pn, name, role in parts],
            "source": f"prv1.md:{line}",
        })
    return steps


def _fetched(usage: dict[str, Any]) -> bool:
    return bool(usage.get("part_number")) and usage.get("role") != "product"


def _location(scene: Scene, item: str, kind: str) -> Optional[dict[str, Any]]:
    found = scene.locate(item, kind)
    if not found:
        return None
    loc = found[0]
    return {"room": loc.room, "shelf": loc.shelf, "slot": loc.slot, "position": list(loc.position)}


def build_plan(steps: list[dict[str, Any]], stations: list[list[int]], scene: Scene, *, product: str,
               product_kind: str, instruction: str, lower_bound: float, optimal: bool,
               missing: Optional[list[dict[str, Any]]] = None) -> dict[str, Any]:
    """A plan in the format of docs/plan-format.md: stations, subtasks and metrics from the steps."""
    by_index = {s["index"]: s for s in steps}
    loads = [sum(by_index[i]["duration"] for i in st) for st in stations]
    ct = max(loads) if loads else None
    subtasks: list[dict[str, Any]] = []
    fetched_parts: set[str] = set()

    def add(**fields: Any) -> None:
        subtasks.append({"id": f"S{len(subtasks) + 1:03d}", **fields})

    station_rows = []
    tool_loads = 0
    for k, order in enumerate(stations, start=1):
        ws = scene.workstation(k)
        tools: list[tuple[str, int]] = []  # tools and tooling, first use
        parts: list[tuple[dict[str, Any], int]] = []
        current = None
        for i in order:
            step = by_index[i]
            for tool in step["tools"]:
                if tool not in [t for t, _ in tools]:
                    tools.append((tool, i))
                if tool != current:
                    tool_loads += 1
                    current = tool
            for usage in step["parts"]:
                if _fetched(usage) and item_key(usage["part_number"]) not in fetched_parts:
                    fetched_parts.add(item_key(usage["part_number"]))
                    parts.append((usage, i))
        for item, kind, qty, first, target, box in (
                [(t, "tool", 1, i, "tool_rack", ws.tool_rack) for t, i in tools]
                + [(u["part_number"], "part", u["quantity"], i, "tray", ws.tray) for u, i in parts]):
            src = _location(scene, item, kind)
            to = {"station": k, "target": target, "position": list(box.top)}
            name = item
            add(station=k, action="pick", item=item, kind=kind, quantity=qty, **{"from": src, "to": to}, step=first,
                labels=["location", "object"], text=f"Pick {kind} {name} from {src['slot'] if src else '?'} for station {k}.")
            add(station=k, action="place", item=item, kind=kind, quantity=qty, **{"from": src, "to": to}, step=first,
                labels=["location"], text=f"Place {kind} {name} on the {target.replace('_', ' ')} of station {k}.")
        for i in order:
            step = by_index[i]
            add(station=k, action="process", item=None, kind=None, quantity=None, **{"from": None},
                to={"station": k, "target": "fixture", "position": list(ws.fixture.top)}, step=i,
                tools=list(step["tools"]), parts=[u["part_number"] for u in step["parts"] if u.get("part_number")],
                labels=[], text=f"Station {k}: step {i}, {step['operation']}.")
        if k < len(stations):
            nxt = scene.workstation(k + 1)
            add(station=k, action="transfer", item=product, kind="workpiece", quantity=1,
                **{"from": {"station": k, "position": list(ws.fixture.top)}},
                to={"station": k + 1, "target": "fixture", "position": list(nxt.fixture.top)}, step=None,
                labels=[], text=f"Transfer the work piece from station {k} to station {k + 1}.")
        station_tools = []
        for i in order:
            for t in by_index[i]["tools"]:
                if t not in station_tools:
                    station_tools.append(t)
        station_rows.append({"index": k, "steps": list(order), "load": loads[k - 1], "tools": station_tools,
                             "workstation": ws.name, "robot": ws.robot.name if ws.robot else None})
    total = sum(loads)
    m = len(stations)
    metrics: dict[str, Any] = {}
    if ct:
        metrics = {"lbr": round(total / (m * ct), 4), "smoothness": round(math.sqrt(sum((ct - x) ** 2 for x in loads)), 2),
                   "tool_changes": tool_loads, "idle_time": m * ct - total, "stations": m}
    blocked = bool(missing)
    return {
        "format": "assemplanner-plan/1",
        "instruction": instruction,
        "product": product,
        "product_kind": product_kind,
        "quantity": 1,
        "status": "blocked" if blocked else "complete",
        "policy": "rules",
        "kb": "/tmp/kb",
        "scene": {"name": scene.name, "source": scene.source, "workstations": len(scene.workstations)},
        "cycle_time": None if blocked else ct,
        "cycle_time_limit": None,
        "lower_bound": lower_bound,
        "optimal": optimal and not blocked,
        "flow_time": None if blocked else m * ct,
        "total_time": None if blocked else m * ct,
        "metrics": {} if blocked else metrics,
        "estimated_times": any(s.get("estimated") for s in steps),
        "steps": steps,
        "stations": [] if blocked else station_rows,
        "subtasks": [] if blocked else subtasks,
        "missing": missing or [],
        "conflicts": [],
        "assumptions": [],
        "trace": {"steps": 7, "tool_calls": 6, "errors": 0},
    }


def prv1_plan() -> dict[str, Any]:
    return build_plan(prv1_steps(), PRV1_STATIONS, load_scene(), product="prv1", product_kind="pressure reducing valve",
                      instruction="assemble one valve", lower_bound=240, optimal=True)


def blocked_plan() -> dict[str, Any]:
    """prv1 on a scene without the thread tightening tool and the lock nut."""
    scene = load_scene()
    scene.stock = [s for s in scene.stock if item_key(s.item) not in {"thread tightening tool", "p212"}]
    missing = [
        {"item": "thread tightening tool", "kind": "tool", "steps": [6, 7, 12], "needed": 1, "available": 0,
         "reason": "the scene valve_cell holds no tool thread tightening tool"},
        {"item": "p212", "kind": "part", "steps": [12], "needed": 1, "available": 0,
         "reason": "the scene valve_cell holds no part p212"},
    ]
    plan = build_plan(prv1_steps(), [], scene, product="prv1", product_kind="pressure reducing valve",
                      instruction="assemble one valve", lower_bound=240, optimal=False, missing=missing)
    plan["conflicts"] = [{"kind": "missing resource", "text": "2 resources missing: the plan stops before balancing"}]
    return plan


TOOLS = ["O-ring tool", "pressing tool", "general tool", "thread tightening tool", "screwdriver", "torque wrench",
         "riveting tool", "laser marker", "soldering iron", "air blower"]
OPS = [("Install O-ring", "oring_fitting"), ("Press-fit bushing", "press_fit"), ("Place cover", "place"),
       ("Tighten screw", "screw"), ("Insert pin", "insert"), ("Inspect seal", "inspect"), ("Rivet bracket", "riveting")]


def generated_plan(n: int = 300, seed: int = 7, stations: Optional[int] = None) -> dict[str, Any]:
    """A random line of `n` steps: a sparse DAG, 1-3 parts and one tool per step, balanced greedily."""
    rng = random.Random(seed)
    steps = []
    for i in range(1, n + 1):
        window = list(range(max(1, i - 25), i))
        preds = sorted(rng.sample(window, min(len(window), rng.choice((0, 1, 1, 1, 2, 2, 3)))))
        op, op_type = OPS[rng.randrange(len(OPS))]
        parts = [{"part_number": f"p{1000 + rng.randrange(4 * n)}", "name": f"part {j}", "quantity": rng.choice((1, 1, 2)),
                  "role": "assembly"} for j in range(rng.randint(1, 3))]
        steps.append({"index": i, "operation": f"{op} {i}", "op_code": str(10 * i), "op_type": op_type,
                      "description": f"Generated step {i}.", "duration": rng.randint(20, 140), "estimated": i % 17 == 0,
                      "predecessors": preds, "tools": [TOOLS[rng.randrange(len(TOOLS))]], "parts": parts,
                      "source": f"line{n}.md:{i + 8}"})
    total = sum(s["duration"] for s in steps)
    # Greedy in index order (a topological order): fill each station up to the target.
    target = math.ceil(total / stations) if stations else 1200
    order: list[list[int]] = [[]]
    load = 0
    for s in steps:
        if load + s["duration"] > target and order[-1]:
            order.append([])
            load = 0
        order[-1].append(s["index"])
        load += s["duration"]
    items: dict[str, Item] = {}
    for s in steps:
        for t in s["tools"]:
            items.setdefault(t, Item(t, "tool", len(order)))
        for u in s["parts"]:
            items.setdefault(u["part_number"], Item(u["part_number"], "part", 10, u["name"]))
    scene = lay_out(f"line{n}", f"generated {n}-step line", len(order), list(items.values()))
    scene.source = f"line{n}.ttl"
    _SCENES[scene.name] = scene
    lb = max(max(s["duration"] for s in steps), math.ceil(total / len(order)))
    return build_plan(steps, order, scene, product=f"gen{n}", product_kind="generated product",
                      instruction=f"assemble one gen{n}", lower_bound=lb, optimal=False)


_SCENES: dict[str, Scene] = {}


def generated_scene(plan: dict[str, Any]) -> Scene:
    """The scene `generated_plan` laid out for `plan`."""
    return _SCENES[plan["scene"]["name"]]


def write_generated(folder, n: int = 300, seed: int = 7) -> dict[str, Any]:
    """A generated plan with its scene file and its source document written beside it."""
    import json
    from pathlib import Path

    from assemplanner.scene.rdf import write

    folder = Path(folder)
    plan = generated_plan(n, seed)
    scene_file = folder / f"line{n}.ttl"
    scene = generated_scene(plan)
    write(scene, scene_file)
    plan["scene"]["source"] = str(scene_file)
    plan["kb"] = str(folder)
    lines = [f"# Assembly process for generated product gen{n}", "", "A generated line for the report tests.", "", "", "",
             "| Op | Operation | Tools | Time (s) | After |", "|----|-----------|-------|----------|-------|"]
    for st in plan["steps"]:
        lines.append(f"| {st['op_code']} | {st['operation']} | {', '.join(st['tools'])} | {st['duration']} | "
                     f"{', '.join(str(10 * p) for p in st['predecessors'])} |")
    (folder / f"line{n}.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    plan_file = folder / f"line{n}.json"
    plan_file.write_text(json.dumps(plan), encoding="utf-8")
    return {"plan": plan_file, "scene": scene_file, "data": plan}


# ------------------------------------------------------------------ the fixtures follow the format

def _check_format(plan: dict[str, Any]) -> None:
    by_index = {s["index"]: s for s in plan["steps"]}
    placed = [i for st in plan["stations"] for i in st["steps"]]
    assert sorted(placed) == sorted(by_index)
    where = {i: (k, pos) for k, st in enumerate(plan["stations"]) for pos, i in enumerate(st["steps"])}
    for s in plan["steps"]:
        for p in s["predecessors"]:
            assert where[p] < where[s["index"]], (p, s["index"])
    for st in plan["stations"]:
        assert st["load"] == sum(by_index[i]["duration"] for i in st["steps"])
        assert st["load"] <= plan["cycle_time"]
    assert plan["cycle_time"] == max(st["load"] for st in plan["stations"])
    ids = [t["id"] for t in plan["subtasks"]]
    assert ids == [f"S{k:03d}" for k in range(1, len(ids) + 1)]
    stations = [t["station"] for t in plan["subtasks"]]
    assert stations == sorted(stations)
    processed: set[int] = set()
    placed_items: set[tuple[int, str]] = set()
    for t in plan["subtasks"]:
        if t["action"] == "place":
            placed_items.add((t["station"], item_key(t["item"])))
            assert t["from"] is not None, t
        if t["action"] == "process":
            for tool in t["tools"]:
                assert (t["station"], item_key(tool)) in placed_items
            processed.add(t["step"])
    assert processed == set(by_index)


def test_prv1_fixture_follows_the_plan_format():
    plan = prv1_plan()
    _check_format(plan)
    assert plan["cycle_time"] == 240 and plan["lower_bound"] == 240
    assert plan["metrics"]["tool_changes"] == 8


def test_generated_fixture_follows_the_plan_format():
    plan = generated_plan(300)
    _check_format(plan)
    assert len(plan["steps"]) == 300 and len(plan["stations"]) > 10


def test_blocked_fixture_names_what_is_missing():
    plan = blocked_plan()
    assert plan["status"] == "blocked" and {m["item"] for m in plan["missing"]} == {"thread tightening tool", "p212"}
