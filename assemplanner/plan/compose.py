"""The plan JSON (docs/plan-format.md) from a policy's final allocation.

Composition is deterministic code, whichever policy chose the allocation: the knowledge base
gives the process, the scene the locations, `tasklist` the subtasks. What cannot be
satisfied is written down (`missing`, `conflicts`) and makes the plan `blocked`.
"""

from __future__ import annotations

from typing import Any

from assemplanner.errors import InputError
from assemplanner.plan.agent import Request, TraceEntry
from assemplanner.plan.resources import fetched, needs
from assemplanner.plan.tasklist import build_subtasks
from assemplanner.plan.times import step_times
from assemplanner.plan.tools import Context
from assemplanner.scene.model import item_key

FORMAT = "assemplanner-plan/1"


def _num(v: Any) -> Any:
    if isinstance(v, float):
        r = round(v, 6)
        return int(r) if r.is_integer() else r
    return v


def compose(request: Request, ctx: Context, policy: str, final: dict[str, Any], trace: list[TraceEntry]) -> dict[str, Any]:
    product = ctx.product(final["product"])
    document = next((p.get("document") or "" for p in ctx.catalogue() if p["id"] == product.id), "")
    times = step_times(product, ctx.kb_dir)
    steps = {s.index: s for s in product.steps}
    allocation = [list(st) for st in final.get("stations") or []]
    conflicts = list(final.get("conflicts") or [])
    assumptions = list(final.get("assumptions") or [])
    quantity = int(final.get("quantity") or request.quantity or 1)
    scene = ctx.scene if ctx.use_scene else None

    # Resources: where each is, what is missing.
    missing = []
    locations: dict[tuple[str, str], Any] = {}
    for need in needs(product):
        key = (need.kind, item_key(need.item))
        found = scene.locate(need.item, need.kind) if scene is not None else []
        locations[key] = found[0] if found else None
        needed = _num(need.quantity * quantity) if need.consumed else 1
        if not found:
            missing.append({"item": need.item, "kind": need.kind, "steps": need.steps, "needed": needed, "available": 0,
                            "reason": "no scene" if scene is None else f"the scene {scene.name} holds no {need.kind} {need.item}"})
        elif need.consumed and all(f.quantity is not None for f in found):
            have = sum(f.quantity or 0 for f in found)
            if have < need.quantity * quantity:
                missing.append({"item": need.item, "kind": need.kind, "steps": need.steps, "needed": needed,
                                "available": have,
                                "reason": f"the scene holds {have}; {needed} are needed for {quantity} unit(s)"})
    if any(loc is not None and loc.quantity is None for loc in locations.values()):
        note = "the scene does not give the quantity of some items; assumed sufficient"
        if note not in assumptions:
            assumptions.append(note)
    estimated = [i for i, t in times.items() if t["estimated"]]
    if estimated:
        assumptions.append(f"{len(estimated)} of {len(steps)} step times are standard-time estimates "
                           "(the document gives none): " + ", ".join(str(i) for i in estimated))
    if quantity > 1:
        consumed = [n for n in needs(product) if n.consumed]
        if consumed:
            assumptions.append(f"{quantity} units: every part is fetched once per unit; the subtasks describe one cycle")

    # Stations.
    n_ws = len(scene.workstations) if scene is not None else None
    if n_ws is not None and len(allocation) > n_ws:
        conflicts.append(f"the allocation uses {len(allocation)} stations; the scene has {n_ws} workstations")
    load = {k: sum(times[i]["seconds"] for i in st if i in times) for k, st in enumerate(allocation, start=1)}
    cycle_time = max(load.values()) if load else None
    balance_obs = _matching_balance(trace, allocation)
    lower_bound = None
    if balance_obs is not None:
        lower_bound = balance_obs.get("cycle_time_bound")
    stations_out = []
    for k, st in enumerate(allocation, start=1):
        tools: list[str] = []
        for i in st:
            for t in (steps[i].tools if i in steps else []):
                if t not in tools:
                    tools.append(t)
        ws = scene.workstations[k - 1] if scene is not None and k <= len(scene.workstations) else None
        stations_out.append({"index": k, "steps": st, "load": _num(load[k]), "tools": tools,
                             "workstation": ws.name if ws else None,
                             "robot": ws.robot.name if ws and ws.robot else None})
    subtasks: list[dict[str, Any]] = []
    if scene is not None and allocation and not (n_ws is not None and len(allocation) > n_ws):
        known = set(steps)
        if all(i in known for st in allocation for i in st):
            handover = {item_key(t): [] for t in final.get("handover") or []}
            if handover:
                for key in handover:
                    users = [k for k, st in enumerate(allocation, start=1)
                             if any(item_key(t) == key for i in st for t in steps[i].tools)]
                    copies = scene.quantity(next(t for i in steps for t in steps[i].tools if item_key(t) == key), "tool") or 0
                    handover[key] = users[max(1, copies):]
            subtasks = build_subtasks(product, allocation, scene, locations, handover)
    if not allocation and not conflicts:
        conflicts.append("no allocation")
    status = "blocked" if (missing or conflicts and not _resolved(conflicts)) or not allocation else "complete"
    flow = cycle_time * len(allocation) if cycle_time is not None else None
    metrics = dict(balance_obs.get("metrics", {})) if balance_obs else {}
    plan: dict[str, Any] = {
        "format": FORMAT,
        "instruction": request.instruction,
        "product": product.id,
        "product_kind": product.kind,
        "quantity": quantity,
        "status": status,
        "policy": policy,
        "kb": _kb_location(ctx.kb),
        "scene": ({"name": scene.name, "source": scene.source, "workstations": len(scene.workstations)}
                  if scene is not None else None),
        "cycle_time": _num(cycle_time) if cycle_time is not None else None,
        "cycle_time_limit": final.get("cycle_time_limit"),
        "lower_bound": _num(lower_bound) if lower_bound is not None else None,
        "optimal": bool(lower_bound is not None and cycle_time is not None and abs(cycle_time - lower_bound) < 1e-9
                        and balance_obs.get("optimal")),
        "flow_time": _num(flow) if flow is not None else None,
        "total_time": _num(flow + (quantity - 1) * cycle_time) if flow is not None else None,
        "metrics": metrics,
        "estimated_times": bool(estimated),
        "steps": [{
            "index": s.index, "operation": s.operation, "op_code": s.op_code, "op_type": s.op_type,
            "description": s.description, "duration": _num(times[s.index]["seconds"]),
            "estimated": times[s.index]["estimated"],
            "predecessors": sorted({a for a, b in product.precedence() if b == s.index}),
            "tools": list(s.tools),
            "parts": [{"part_number": u.part_number, "name": u.name, "quantity": _num(u.quantity or 1), "role": u.role,
                       "fetched": fetched(u)} for u in s.parts],
            "source": _source(document, s.line),
        } for s in product.steps],
        "stations": stations_out,
        "subtasks": subtasks,
        "missing": missing,
        "conflicts": conflicts,
        "assumptions": assumptions,
        "trace": {"steps": len(trace), "tool_calls": sum(1 for e in trace if e.tool != "refuse"),
                  "errors": sum(1 for e in trace if e.error)},
    }
    return plan


def _resolved(conflicts: list[str]) -> bool:
    """Conflicts the planner resolved (backtracked, rebalanced, handed over) leave the plan complete."""
    return all(("backtracked" in c or "rebalanced" in c or "handed over" in c) for c in conflicts)


def _matching_balance(trace: list[TraceEntry], allocation: list[list[int]]) -> dict[str, Any] | None:
    for e in reversed(trace):
        if e.tool == "balance" and not e.error and e.observation.get("stations"):
            if [st["steps"] for st in e.observation["stations"]] == allocation:
                return e.observation
    return None


def _source(document: str, line: Any) -> str | None:
    """Where the step is written: "prv1.md:9" (the document's name in the knowledge base)."""
    if not line:
        return document or None
    return f"{document}:{line}" if document else f"line {line}"


def _kb_location(kb: Any) -> str:
    """The knowledge base as the user names it: the folder (not its store inside) or the endpoint."""
    from pathlib import Path

    location = str(getattr(kb, "location", "") or "")
    path = Path(location)
    return str(path.parent) if path.name == "store" else location
