"""Hand-made plans in the plan JSON format (docs/plan-format.md) for the skill-mapping tests.

`make_plan` lays out subtasks the way the format prescribes (per station: pick and place of
each tool, then of each part, at its first use; a process per step; a transfer to the next
station), with `from` slots looked up in a real scene. It stands in for the planner's output
so the tests can build plans of any shape; the end-to-end tests use the planner itself.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Optional

PRV1_STATIONS = [[1, 2, 8], [9, 10, 11], [12, 3, 4], [5, 6], [7]]


def step(index: int, operation: str, op_type: str, tools=(), parts=(), duration: float = 10.0,
         description: str = "", predecessors=()) -> dict[str, Any]:
    """`parts`: (part_number, name, quantity, role) tuples."""
    return {"index": index, "operation": operation, "op_code": str(index * 10), "op_type": op_type,
            "description": description, "duration": duration, "estimated": False, "predecessors": list(predecessors),
            "tools": list(tools),
            "parts": [{"part_number": pn, "name": name, "quantity": q, "role": role} for pn, name, q, role in parts],
            "source": f"hand-made:{index}"}


def prv1_steps() -> list[dict[str, Any]]:
    """The packaged prv1 document's steps, read by the real reader."""
    from assemplanner.knowledge.ingest import read_document
    from assemplanner.knowledge.store import packaged_kb_dir

    doc, _ = read_document(packaged_kb_dir() / "prv1.md")
    product = doc.products[0]
    out = []
    for s in product.steps:
        out.append({"index": s.index, "operation": s.operation, "op_code": s.op_code, "op_type": s.op_type,
                    "description": s.description, "duration": s.duration, "estimated": False,
                    "predecessors": list(s.predecessors or []), "tools": list(s.tools),
                    "parts": [{"part_number": p.part_number, "name": p.name, "quantity": p.quantity, "role": p.role}
                              for p in s.parts],
                    "source": f"prv1.md:{s.line}"})
    return out


def make_plan(steps: list[dict[str, Any]], stations: list[list[int]], scene, product: str = "prv1",
              kind: str = "pressure reducing valve", scene_source: Optional[Path] = None) -> dict[str, Any]:
    by_index = {s["index"]: s for s in steps}
    subtasks: list[dict[str, Any]] = []
    seen_parts: set[str] = set()

    def add(**kw):
        kw["id"] = f"S{len(subtasks) + 1:03d}"
        subtasks.append(kw)

    def slot_of(item: str, kind_: str) -> dict[str, Any]:
        locs = scene.locate(item, kind_)
        if not locs:
            return {"room": None, "shelf": None, "slot": f"nowhere-{item}", "position": [0.0, 0.0, 0.0]}
        loc = locs[0]
        return {"room": loc.room, "shelf": loc.shelf, "slot": loc.slot, "position": list(loc.position)}

    station_rows = []
    for k, idxs in enumerate(stations, 1):
        ws = next((w for w in scene.workstations if w.index == k), None)
        tools: list[tuple[str, int]] = []
        parts: list[tuple[dict[str, Any], int]] = []
        for i in idxs:
            for t in by_index[i]["tools"]:
                if t not in [x for x, _ in tools]:
                    tools.append((t, i))
            for p in by_index[i]["parts"]:
                if p.get("part_number") and p.get("role") != "product" and p["part_number"] not in seen_parts:
                    seen_parts.add(p["part_number"])
                    parts.append((p, i))
        for item, kind_, qty, first in ([(t, "tool", 1, i) for t, i in tools]
                                        + [(p["part_number"], "part", p["quantity"], i) for p, i in parts]):
            src = slot_of(item, kind_)
            target = "tool_rack" if kind_ == "tool" else "tray"
            box = getattr(ws, target) if ws is not None else None
            to = {"station": k, "target": target, "position": list(box.top) if box is not None else None}
            for action, labels in (("pick", ["location", "object"]), ("place", ["location"])):
                add(station=k, action=action, item=item, kind=kind_, quantity=qty, **{"from": src}, to=to, step=first,
                    labels=labels, text=f"{action} {item} for station {k}")
        for i in idxs:
            s = by_index[i]
            add(station=k, action="process", item=None, kind=None, quantity=None, **{"from": None},
                to={"station": k, "target": "fixture", "position": list(ws.fixture.top) if ws is not None else None},
                step=i, tools=list(s["tools"]), parts=[p["part_number"] for p in s["parts"] if p.get("part_number")],
                labels=[], text=f"step {i}: {s['operation']}")
        if k < len(stations):
            nxt = next((w for w in scene.workstations if w.index == k + 1), None)
            add(station=k, action="transfer", item=product, kind="workpiece", quantity=1,
                **{"from": {"station": k, "position": list(ws.fixture.top) if ws is not None else None}},
                to={"station": k + 1, "target": "fixture", "position": list(nxt.fixture.top) if nxt is not None else None},
                step=None, labels=[], text=f"transfer {product} to station {k + 1}")
        load = sum(by_index[i]["duration"] for i in idxs)
        station_rows.append({"index": k, "steps": list(idxs), "load": load, "tools": [t for t, _ in tools],
                             "workstation": f"Workstation {k}", "robot": f"Robot {k}"})
    ct = max(r["load"] for r in station_rows)
    return {
        "format": "assemplanner-plan/1", "instruction": f"assemble one {product}", "product": product,
        "product_kind": kind, "quantity": 1, "status": "complete", "policy": "rules", "kb": None,
        "scene": {"name": scene.name, "source": str(scene_source or scene.source or ""), "workstations": len(scene.workstations)},
        "cycle_time": ct, "cycle_time_limit": None, "lower_bound": ct, "optimal": True,
        "flow_time": ct * len(stations), "total_time": ct * len(stations), "metrics": {}, "estimated_times": False,
        "steps": steps, "stations": station_rows, "subtasks": subtasks, "missing": [], "conflicts": [],
        "assumptions": [], "trace": {},
    }


def process_plan(steps, product="w1", stations=None):
    """A plan of process subtasks only (no fetching): what the mapping of the steps alone gives."""
    stations = stations or [[s["index"] for s in steps]]
    subtasks = []
    for k, idxs in enumerate(stations, 1):
        for i in idxs:
            subtasks.append({"id": f"S{len(subtasks) + 1:03d}", "station": k, "action": "process", "item": None,
                             "kind": None, "quantity": None, "from": None, "to": {"station": k, "target": "fixture"},
                             "step": i, "labels": [], "text": f"step {i}"})
    return {"format": "assemplanner-plan/1", "product": product, "product_kind": "widget", "status": "complete",
            "scene": {"name": "valve_cell"}, "steps": steps,
            "stations": [{"index": k, "steps": idxs} for k, idxs in enumerate(stations, 1)], "subtasks": subtasks}


FAMILIES = [
    # (operation, description, op_type, tool, expected skill, expected core op, expected params)
    ("Press-fit bushing", "Press the bushing in with 2 kN to a depth of 3.5 mm.", "press_fit", "pressing tool",
     "press_fit", "press", {"force": 2000, "depth": 3.5}),
    ("Rivet cover", "Set the rivets.", "press_fit", "riveting tool", "rivet", "press", {"force": 2000}),
    ("Apply torque", "Tighten the bonnet to 25 N-m.", "screw_tightening", "thread tightening tool", "screw", "screw",
     {"torque": 25, "speed": 200, "quantity": 1}),
    ("Install screws", "Drive 4 screws at 300 rpm to 1,2 Nm.", "screw_tightening", "electric screwdriver", "screw", "screw",
     {"torque": 1.2, "speed": 300, "quantity": 4}),
    ("Pre-tighten bonnet", "Pre-tighten the bonnet.", "screw_tightening", "thread tightening tool", "pre_tighten", "screw",
     {"torque": 1.5}),
    ("Install O-ring", "Push the O-ring into the groove.", "oring_fitting", "O-ring tool", "rubber_ring_assembly", "press",
     {"force": 30}),
    ("Snap-fit cover", "Snap the cover on.", "snap_fit", None, "snap_fit", "press", {"force": 50}),
    ("Insert pin", "Insert the pin.", "insertion", "general tool", "insert", "press", {"force": 20}),
    ("Install nut", "Fit the nut with the wrench.", "insertion", "socket wrench", "screw", "screw", {"torque": 5}),
    ("Soldering", "Solder the wires at 370 °C.", "soldering", "soldering iron", "solder", "wait",
     {"process": "solder", "duration": 12, "temperature": 370}),
    ("CCD inspection", "Inspect the pins.", "inspection", "CCD camera", "inspect", "wait", {"process": "inspect", "duration": 12}),
    ("Withstand voltage test", "Test at 1.5 kV.", "inspection", "tester", "test", "wait",
     {"process": "test", "duration": 12, "voltage": 1500}),
    ("Laser marking", "Mark the housing.", "laser_marking", "laser marker", "laser_mark", "wait", {"process": "laser_mark"}),
    ("High-pressure air blow", "Blow at 0.6 MPa.", "air_blow", "air gun", "air_blow", "wait", {"pressure": 6}),
    ("Immerse in electronic oil", "Dip the contacts.", "lubrication", None, "lubricate", "wait", {"process": "lubricate"}),
    ("Apply heat shrink tube", "Shrink the tube.", "heat_shrink", "heat gun", "heat_shrink", "wait", {"temperature": 120}),
    ("Carrier tape break-off", "Break the carrier tape off.", "separation", None, "break_off", "release", {}),
    ("Tool change", "Change to the pressing tool.", "insertion", "pressing tool", "tool_change", "tool_change",
     {"tool": "pressing tool"}),
]
