"""`assemplanner check`: validate any plan (ours or one an LLM wrote) against the KB and the scene.

The rules are those of docs/plan-format.md. Every violation names the subtask it concerns (or
the step / station when the subtask is absent) and a category; the Table 4 figures of the
paper (§4.3) follow from them: a subtask is correct when no violation names it, Location and
Object accuracy count the subtasks labelled so, and a task is correct only when its whole plan
is (no violation at all).
"""

from __future__ import annotations

import math
from typing import Any, Optional

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product
from assemplanner.plan.resources import Need, fetched, needs
from assemplanner.plan.times import step_times
from assemplanner.scene.model import Scene, item_key

ACTIONS = ("pick", "place", "process", "transfer")
TOLERANCE = 0.01  # metres: a position this close to the scene's is the scene's
TIME_TOLERANCE = 1e-6


def read_plan(data: bytes | str, where: str) -> dict[str, Any]:
    """Parse a plan file; InputError (exit 2) naming file:line for what cannot be read at all."""
    import json

    if isinstance(data, bytes):
        try:
            data = data.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise InputError(f"not UTF-8 text (byte {exc.start})", where) from None
    if not data.strip():
        raise InputError("the plan file is empty", where)
    try:
        plan = json.loads(data)
    except json.JSONDecodeError as exc:
        raise InputError(f"not valid JSON: {exc.msg}", f"{where}:{exc.lineno}") from None
    except RecursionError:
        raise InputError("not valid JSON: nested too deeply", where) from None
    if not isinstance(plan, dict):
        raise InputError("a plan is a JSON object (see docs/plan-format.md)", where)
    for key, kind in (("product", str), ("stations", list), ("subtasks", list)):
        if not isinstance(plan.get(key), kind):
            raise InputError(f"the plan has no {key!r} {'string' if kind is str else 'list'} (see docs/plan-format.md)", where)
    return plan


def _expected_fetches(product: Product, allocation: list[list[int]]) -> dict[tuple[int, str, str], Need]:
    """(station, kind, item key) -> the need fetched there, from the rules of docs/plan-format.md.

    Written from the rules, not by calling the task-list builder, so that a fault in the
    builder is caught here instead of repeated.
    """
    by_item = {(n.kind, item_key(n.item)): n for n in needs(product)}
    steps = {s.index: s for s in product.steps}
    out: dict[tuple[int, str, str], Need] = {}
    first: dict[str, tuple[int, int]] = {}  # consumed part key -> (station, position) of first use
    for k, st in enumerate(allocation, start=1):
        for pos, i in enumerate(st):
            for tool in steps[i].tools:
                out[(k, "tool", item_key(tool))] = by_item[("tool", item_key(tool))]
            for u in steps[i].parts:
                if not fetched(u):
                    continue
                need = by_item[("part", item_key(u.part_number))]
                if not need.consumed:
                    out[(k, "part", item_key(u.part_number))] = need
                else:
                    first.setdefault(item_key(u.part_number), (k, pos))
    for key, (k, _pos) in first.items():
        out[(k, "part", key)] = by_item[("part", key)]
    return out


def _labels(s: Any) -> list[str]:
    labels = s.get("labels") if isinstance(s, dict) else None
    return [x for x in labels if isinstance(x, str)] if isinstance(labels, list) else []


def _sid(s: Any, k: int) -> str:
    return str(s.get("id", f"#{k + 1}")) if isinstance(s, dict) else f"#{k + 1}"


class _Report:
    def __init__(self) -> None:
        self.violations: list[dict[str, Any]] = []

    def add(self, category: str, message: str, subtask: Optional[str] = None, **where: Any) -> None:
        self.violations.append({"subtask": subtask, "category": category, "message": message, **where})


def _num(x: Any) -> Optional[float]:
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
        return None
    return float(x)


def _close(a: Any, b: Any) -> bool:
    try:
        return len(a) == 3 and all(abs(float(x) - float(y)) <= TOLERANCE for x, y in zip(a, b))
    except (TypeError, ValueError):
        return False


def check_plan(plan: dict[str, Any], product: Product, scene: Optional[Scene]) -> dict[str, Any]:
    r = _Report()
    steps = {s.index: s for s in product.steps}
    times = step_times(product)
    # ------------------------------------------------------------ allocation
    allocation: list[list[int]] = []
    for k, st in enumerate(plan["stations"], start=1):
        if not isinstance(st, dict) or not isinstance(st.get("steps"), list):
            r.add("structure", f"station #{k} has no list of steps", station=k)
            allocation.append([])
            continue
        if st.get("index") != k:
            r.add("structure", f"station #{k} has index {st.get('index')!r}; stations are numbered 1, 2, ... in line order", station=k)
        allocation.append([i for i in st["steps"] if isinstance(i, int) and not isinstance(i, bool)])
        if len(allocation[-1]) != len(st["steps"]):
            r.add("structure", f"station {k} lists a step that is not a step number", station=k)
    where: dict[int, tuple[int, int]] = {}
    for k, st in enumerate(allocation, start=1):
        for pos, i in enumerate(st):
            if i not in steps:
                r.add("allocation", f"station {k} lists step {i}, which {product.id} does not have", station=k, step=i)
            elif i in where:
                r.add("allocation", f"step {i} is placed twice (stations {where[i][0]} and {k})", station=k, step=i)
            else:
                where[i] = (k, pos)
    for i in steps:
        if i not in where:
            r.add("allocation", f"step {i} ({steps[i].operation}) is on no station", step=i)
    for a, b in product.precedence():
        if a in where and b in where and where[a] >= where[b]:
            r.add("allocation", f"precedence broken: step {a} must come before step {b} "
                                f"(station {where[a][0]} position {where[a][1] + 1} vs station {where[b][0]} position {where[b][1] + 1})",
                  step=b)
    loads = [sum(times[i]["seconds"] for i in st if i in times) for st in allocation]
    ct = _num(plan.get("cycle_time"))
    for k, (st, load) in enumerate(zip(plan["stations"], loads), start=1):
        declared = _num(st.get("load")) if isinstance(st, dict) else None
        if declared is None or abs(declared - load) > TIME_TOLERANCE * max(1, load):
            r.add("allocation", f"station {k} declares load {st.get('load') if isinstance(st, dict) else None!r} s; its steps take {load:g} s", station=k)
        if ct is not None and load > ct + TIME_TOLERANCE:
            r.add("allocation", f"station {k} is overloaded: {load:g} s > cycle time {ct:g} s", station=k)
    if loads and (ct is None or abs(ct - max(loads)) > TIME_TOLERANCE * max(1, ct or 1)):
        r.add("allocation", f"the cycle time is {plan.get('cycle_time')!r}; the largest station load is {max(loads):g} s")
    limit = _num(plan.get("cycle_time_limit"))
    if limit is not None and loads and max(loads) > limit + TIME_TOLERANCE:
        r.add("allocation", f"the cycle time {max(loads):g} s exceeds the limit {limit:g} s the instruction set")
    if scene is not None and len(allocation) > len(scene.workstations):
        r.add("allocation", f"{len(allocation)} stations, but the scene has {len(scene.workstations)} workstations")
    if plan.get("status") not in ("complete", "blocked"):
        r.add("structure", f"status is {plan.get('status')!r} (expected complete or blocked)")
    if plan.get("status") == "blocked":
        r.add("structure", "the plan is blocked: " + "; ".join(
            [f"missing {m.get('kind')} {m.get('item')}" for m in plan.get("missing") or [] if isinstance(m, dict)]
            + [str(c) for c in plan.get("conflicts") or []]))

    # ------------------------------------------------------------ subtasks
    subtasks = [s for s in plan["subtasks"]]
    ids: set[str] = set()
    placed: dict[tuple[int, str, str], int] = {}  # (station, kind, key) -> position of place / hand-over
    picked: dict[tuple[int, str, str], int] = {}
    processed: dict[int, int] = {}
    last_station = 0
    expected = _expected_fetches(product, allocation) if len(where) == len(steps) else {}
    complete_allocation = len(where) == len(steps)
    n_ws = len(scene.workstations) if scene is not None else None
    for pos, s in enumerate(subtasks):
        if not isinstance(s, dict):
            r.add("structure", f"subtask #{pos + 1} is not an object")
            continue
        sid = _sid(s, pos)
        if sid in ids:
            r.add("structure", f"subtask id {sid} is used twice", sid)
        ids.add(sid)
        action, station = s.get("action"), s.get("station")
        if action not in ACTIONS:
            r.add("structure", f"action {action!r} (expected {', '.join(ACTIONS)})", sid)
            continue
        if not isinstance(station, int) or isinstance(station, bool) or not 1 <= station <= len(allocation):
            r.add("location", f"station {station!r} is not a station of this plan", sid)
            continue
        if station < last_station:
            r.add("order", f"station {station}'s subtask comes after station {last_station}'s: subtasks go in line order", sid)
        last_station = max(last_station, station)
        labels = s.get("labels")
        want_labels = {"pick": ["location", "object"], "place": ["location"], "process": [], "transfer": None}[action]
        if not isinstance(labels, list) or (want_labels is not None and sorted(_labels(s)) != sorted(want_labels)):
            r.add("structure", f"a {action} has labels {labels!r}; expected {want_labels}", sid)
        if action == "process":
            step = s.get("step")
            if not isinstance(step, int) or isinstance(step, bool) or step not in steps:
                r.add("allocation", f"process of step {step!r}, which {product.id} does not have", sid)
                continue
            if step in processed:
                r.add("allocation", f"step {step} is processed twice", sid, step=step)
                continue
            processed[step] = pos
            if where.get(step, (None,))[0] != station:
                r.add("allocation", f"step {step} is processed at station {station}, but allocated to station "
                                    f"{where.get(step, (None,))[0]}", sid, step=step)
            # Its tools and parts must be there already.
            for tool in steps[step].tools + [u.part_number for u in steps[step].parts if fetched(u) and u.role == "tooling"]:
                kind = "tool" if tool in steps[step].tools else "part"
                if (station, kind, item_key(tool)) not in placed:
                    r.add("object", f"step {step} needs {kind} {tool} at station {station}, which is never placed there before it",
                          sid, step=step)
            for u in steps[step].parts:
                if fetched(u) and u.role != "tooling":
                    key = item_key(u.part_number)
                    if not any((k, "part", key) in placed for k in range(1, station + 1)):
                        r.add("object", f"step {step} needs part {u.part_number}, which is never placed at this or an earlier station",
                              sid, step=step)
            continue
        kind, item = s.get("kind"), s.get("item")
        if action == "transfer" and kind == "workpiece":
            to = s.get("to") or {}
            if not isinstance(to, dict) or to.get("station") != station + 1:
                r.add("location", f"the work piece goes from station {station} to {to.get('station') if isinstance(to, dict) else to!r}; "
                                  "it moves to the next station", sid)
            continue
        if kind not in ("part", "tool") or not isinstance(item, str) or not item:
            r.add("object", f"a {action} of {kind!r} {item!r}: items are parts (by part number) or tools (by name)", sid)
            continue
        key = (station, kind, item_key(item))
        need = expected.get(key)
        if complete_allocation and need is None:
            r.add("object", f"{kind} {item} is fetched to station {station}, where no step needs it (extraneous)", sid)
        to = s.get("to")
        if not isinstance(to, dict) or to.get("station") != station:
            r.add("location", f"the {action} of {item} does not go to station {station}", sid)
        elif scene is not None and n_ws is not None and station <= n_ws:
            ws = scene.workstation(station)
            box = ws.tool_rack if (kind == "tool" or (need is not None and not need.consumed)) else ws.tray
            if box is not None and to.get("position") is not None and not _close(to.get("position"), box.top):
                r.add("location", f"the {action} of {item} targets {to.get('position')}, not the "
                                  f"{'tool rack' if box is ws.tool_rack else 'parts tray'} of {ws.name} at {list(box.top)}", sid)
        if action == "transfer":  # a tool handed over from an earlier station
            src = s.get("from") if isinstance(s.get("from"), dict) else {}
            if not any((k, kind, item_key(item)) in placed for k in range(1, station)) or not (isinstance(src.get("station"), int) and src.get("station") < station):
                r.add("location", f"{item} is handed over to station {station} from a station that never had it", sid)
            placed[key] = pos
            picked[key] = pos
            continue
        origin = s.get("from")
        if scene is not None:
            holders = scene.locate(item, kind)
            if not holders:
                r.add("object", f"the scene holds no {kind} {item}", sid)
            elif not isinstance(origin, dict) or not any(
                    origin.get("room") == h.room and origin.get("shelf") == h.shelf
                    and (origin.get("slot") in (None, h.slot)) and (origin.get("position") is None or _close(origin.get("position"), h.position))
                    for h in holders):
                h = holders[0]
                got = f"{origin.get('shelf')!r} in {origin.get('room')!r}" if isinstance(origin, dict) else repr(origin)
                r.add("location", f"{kind} {item} is taken from {got}; the scene keeps it on {h.shelf} in {h.room}", sid)
        if action == "pick":
            if key in picked:
                r.add("object", f"{kind} {item} is picked twice for station {station}", sid)
            picked[key] = pos
        else:
            if key not in picked:
                r.add("order", f"{kind} {item} is placed at station {station} before it is picked", sid)
            if key in placed:
                r.add("object", f"{kind} {item} is placed twice at station {station}", sid)
            placed[key] = pos
    # Tools and parts a station needs that never came, and fetches after the step that needs them.
    for (k, kind, key), need in expected.items():
        if (k, kind, key) not in placed:
            first = next((i for i in allocation[k - 1] if i in need.steps), None)
            r.add("object", f"{kind} {need.item} is never placed at station {k} (step {first} needs it)", None, station=k, step=first)
        else:
            first = next((i for i in allocation[k - 1] if i in need.steps), None)
            if first in processed and placed[(k, kind, key)] > processed[first]:
                r.add("order", f"{kind} {need.item} is placed at station {k} after step {first}, which needs it",
                      subtasks[placed[(k, kind, key)]].get("id"), station=k, step=first)
    for i in steps:
        if i not in processed:
            r.add("allocation", f"step {i} ({steps[i].operation}) has no process subtask", None, step=i)

    # ------------------------------------------------------------ scores (Table 4)
    named = {}
    for v in r.violations:
        if v["subtask"] is not None:
            named.setdefault(v["subtask"], set()).add(v["category"])
    absent = [v for v in r.violations if v["subtask"] is None and v["category"] in ("object", "allocation") and
              ("never placed" in v["message"] or "no process subtask" in v["message"])]
    absent_fetch = sum(1 for v in absent if "never placed" in v["message"])
    total = len(subtasks) + absent_fetch * 2 + (len(absent) - absent_fetch)
    listed = [(_sid(s, k), _labels(s)) for k, s in enumerate(subtasks)]
    ok = sum(1 for sid, _ in listed if sid not in named)
    loc_total = sum(1 for _, labels in listed if "location" in labels) + absent_fetch * 2
    loc_ok = sum(1 for sid, labels in listed if "location" in labels and "location" not in named.get(sid, set()))
    obj_total = sum(1 for _, labels in listed if "object" in labels) + absent_fetch
    obj_ok = sum(1 for sid, labels in listed if "object" in labels and "object" not in named.get(sid, set()))
    valid = not r.violations
    return {
        "valid": valid,
        "task": valid,
        "subtask": round(ok / total, 6) if total else (1.0 if valid else 0.0),
        "location": round(loc_ok / loc_total, 6) if loc_total else (1.0 if valid else 0.0),
        "object": round(obj_ok / obj_total, 6) if obj_total else (1.0 if valid else 0.0),
        "counts": {"subtasks": len(subtasks), "expected_missing": total - len(subtasks), "violations": len(r.violations),
                   "subtask": [ok, total], "location": [loc_ok, loc_total], "object": [obj_ok, obj_total]},
        "violations": r.violations,
    }
