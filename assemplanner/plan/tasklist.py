"""The task list: a balanced allocation turned into atomic subtasks (docs/plan-format.md).

Per station, in order: pick and place every tool (and tooling part) the station's steps use
and every part whose first use on the line is there; a `process` per step in the station's
execution order; a `transfer` of the work piece to the next station. One cycle of the line
(one unit) is described; parts are fetched once per unit at the station of first use, tools
once per station that uses them. A tool with fewer copies than the stations that need it is
handed over between stations (`transfer` of the tool) when the planner asks for it.
"""

from __future__ import annotations

from typing import Any, Optional, Sequence

from assemplanner.knowledge.model import Product
from assemplanner.plan.resources import Need, fetched, needs
from assemplanner.scene.model import Location, Scene, Workstation, item_key


def _fmt(x: float) -> str:
    return f"{x:g}"


def _pos(v: Sequence[float]) -> list[float]:
    return [round(float(c), 4) for c in v]


def station_items(product: Product, stations: Sequence[Sequence[int]]) -> list[list[Need]]:
    """For each station (in line order) the needs fetched to it, tools first, in order of first use."""
    all_needs = needs(product)
    by_key = {(n.kind, item_key(n.item)): n for n in all_needs}
    steps = {s.index: s for s in product.steps}
    first_station: dict[tuple[str, str], int] = {}
    for k, st in enumerate(stations):
        for index in st:
            for usage in steps[index].parts:
                if fetched(usage):
                    first_station.setdefault(("part", item_key(usage.part_number)), k)
    out: list[list[Need]] = []
    for k, st in enumerate(stations):
        tools: list[Need] = []
        parts: list[Need] = []
        for index in st:
            step = steps[index]
            for tool in step.tools:
                need = by_key[("tool", item_key(tool))]
                if need not in tools:
                    tools.append(need)
            for usage in step.parts:
                if not fetched(usage):
                    continue
                need = by_key[("part", item_key(usage.part_number))]
                if need.consumed:
                    if first_station[("part", item_key(need.item))] == k and need not in parts:
                        parts.append(need)
                elif need not in tools:
                    tools.append(need)
        out.append(tools + parts)
    return out


def first_use(product: Product, station_steps: Sequence[int], need: Need) -> int:
    for index in station_steps:
        if index in need.steps:
            return index
    raise ValueError(f"{need.item} is not used at this station")  # station_items guarantees it


def build_subtasks(
    product: Product,
    stations: Sequence[Sequence[int]],
    scene: Scene,
    locations: dict[tuple[str, str], Optional[Location]],
    handover: Optional[dict[str, list[int]]] = None,
) -> list[dict[str, Any]]:
    """Subtasks for one unit. `locations` maps (kind, item_key) to the slot to fetch from (None: missing).

    `handover` maps a tool's item_key to the 1-based stations that receive it from the
    previous station using it instead of from its shelf.
    """
    handover = handover or {}
    steps = {s.index: s for s in product.steps}
    out: list[dict[str, Any]] = []

    def add(**fields: Any) -> None:
        fields = {"id": f"S{len(out) + 1:03d}", **fields}
        out.append(fields)

    per_station = station_items(product, stations)
    holder: dict[str, int] = {}  # tool key -> last station that holds it (for hand-overs)
    for k, (st, items) in enumerate(zip(stations, per_station), start=1):
        ws: Workstation = scene.workstation(k)
        for need in items:
            key = item_key(need.item)
            step = first_use(product, st, need)
            target = "tool_rack" if (need.kind == "tool" or not need.consumed) else "tray"
            box = ws.tool_rack if target == "tool_rack" else ws.tray
            to = {"station": k, "target": target, "position": _pos(box.top if box else ws.position)}
            label = need.item if need.kind == "tool" else f"{need.name} {need.item}".strip()
            qty = need.quantity if need.consumed else 1
            if need.kind == "tool" and k in handover.get(key, []) and key in holder:
                src = scene.workstation(holder[key])
                add(station=k, action="transfer", item=need.item, kind=need.kind, quantity=1,
                    **{"from": {"station": holder[key], "target": "tool_rack",
                                "position": _pos(src.tool_rack.top if src.tool_rack else src.position)}},
                    to=to, step=step, labels=["location", "object"],
                    text=f"Hand the {label} over from {src.name} to {ws.name} (the scene has too few copies)")
                holder[key] = k
                continue
            loc = locations.get((need.kind, key))
            if loc is None:
                continue  # missing from the scene: listed in the plan's `missing`, nothing to fetch
            origin = {"room": loc.room, "shelf": loc.shelf, "slot": loc.slot, "position": _pos(loc.position)}
            count = f"{_fmt(qty)} x " if qty != 1 else ""
            add(station=k, action="pick", item=need.item, kind=need.kind, quantity=qty, **{"from": origin}, to=to,
                step=step, labels=["location", "object"],
                text=f"Pick {count}{label} from {loc.shelf} in {loc.room} for step {step}")
            where = "tool rack" if target == "tool_rack" else "parts tray"
            add(station=k, action="place", item=need.item, kind=need.kind, quantity=qty, **{"from": origin}, to=to,
                step=step, labels=["location"], text=f"Place {count}{label} on the {where} of {ws.name}")
            if need.kind == "tool":
                holder[key] = k
        fixture = _pos(ws.fixture.top if ws.fixture else ws.position)
        for index in st:
            step = steps[index]
            tools = list(step.tools)
            parts = [u.part_number for u in step.parts if fetched(u)]
            code = ""
            if step.op_code:
                code = f" ({step.op_code})" if step.op_code.lower().startswith("op") else f" (op {step.op_code})"
            what = step.description or step.operation
            extras = []
            if tools:
                extras.append("tools: " + ", ".join(tools))
            if parts:
                extras.append("parts: " + ", ".join(parts))
            add(station=k, action="process", item=None, kind=None, quantity=None, **{"from": None},
                to={"station": k, "target": "fixture", "position": fixture}, step=index, tools=tools, parts=parts,
                labels=[], text=f"Step {index}{code} {step.operation}: {what}" + (f" ({'; '.join(extras)})" if extras else ""))
        if k < len(stations):
            nxt = scene.workstation(k + 1)
            add(station=k, action="transfer", item=product.id, kind="workpiece", quantity=1,
                **{"from": {"station": k, "target": "fixture", "position": fixture}},
                to={"station": k + 1, "target": "fixture", "position": _pos(nxt.fixture.top if nxt.fixture else nxt.position)},
                step=None, labels=[], text=f"Pass the work piece from {ws.name} to {nxt.name}")
    return out
