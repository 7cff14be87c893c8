"""Reading what the other layers write: the plan JSON, the robot programs, the replay report.

The report depends on no planner, skills or simulation code (no pybullet, no ortools): it
reads their JSON. The plan is read strictly enough to render it (docs/plan-format.md; a
file that is not a plan is an InputError naming the file and the field). The program
(`skills map`, issue 10) and the replay report (`replay --report`, issue 11) are read
defensively: the fields those issues name are looked for under the names they give and a
few obvious variants, and what is absent is simply not shown.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Optional

from assemplanner.errors import InputError

PLAN_FORMAT = "assemplanner-plan/"


def read_json(path: Path, what: str) -> Any:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"no such {what} file", str(path)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read the {what}: {exc}", str(path)) from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"the {what} is not valid JSON: {exc.msg}", f"{path}:{exc.lineno}") from None


def check_plan(plan: Any, where: str) -> dict[str, Any]:
    """The fields the report needs, with their types; everything else is optional."""
    if not isinstance(plan, dict):
        raise InputError("a plan is a JSON object (docs/plan-format.md)", where)
    fmt = plan.get("format")
    if not (isinstance(fmt, str) and fmt.startswith(PLAN_FORMAT)):
        raise InputError(f"not a plan: \"format\" is {fmt!r}, expected \"assemplanner-plan/1\"", f"{where}: format")
    steps = plan.get("steps")
    if not isinstance(steps, list):
        raise InputError("the plan has no \"steps\" list", f"{where}: steps")
    for n, s in enumerate(steps):
        if not isinstance(s, dict) or not isinstance(s.get("index"), int):
            raise InputError(f"step {n + 1} has no integer \"index\"", f"{where}: steps[{n}]")
        if not isinstance(s.get("predecessors", []) or [], list):
            raise InputError(f"step {s['index']}: \"predecessors\" is not a list", f"{where}: steps[{n}]")
    indices = [s["index"] for s in steps]
    known = set(indices)
    for n, s in enumerate(steps):
        for p in s.get("predecessors") or []:
            if p not in known:
                raise InputError(f"step {s['index']} follows step {p!r}, which the plan does not have",
                                 f"{where}: steps[{n}].predecessors")
    for key in ("stations", "subtasks", "missing", "conflicts", "assumptions"):
        value = plan.get(key)
        if value is not None and not isinstance(value, list):
            raise InputError(f"\"{key}\" is not a list", f"{where}: {key}")
    for n, st in enumerate(plan.get("stations") or []):
        if not isinstance(st, dict) or not isinstance(st.get("steps", []), list):
            raise InputError(f"station {n + 1} has no \"steps\" list", f"{where}: stations[{n}]")
    for n, t in enumerate(plan.get("subtasks") or []):
        if not isinstance(t, dict):
            raise InputError(f"subtask {n + 1} is not an object", f"{where}: subtasks[{n}]")
    return plan


def _first(d: dict[str, Any], *keys: str) -> Any:
    for k in keys:
        if k in d and d[k] is not None:
            return d[k]
    return None


def verdict(d: Any) -> Optional[bool]:
    """True (passed), False (failed) or None (not said) from the usual ways of saying it."""
    if isinstance(d, bool):
        return d
    if isinstance(d, str):
        word = d.strip().casefold()
        if word in ("pass", "passed", "ok", "success", "succeeded", "true", "valid"):
            return True
        if word in ("fail", "failed", "error", "false", "invalid", "unreachable", "collision"):
            return False
        return None
    if isinstance(d, dict):
        for key in ("passed", "ok", "success", "verdict", "status", "result"):
            if key in d:
                v = verdict(d[key])
                if v is not None:
                    return v
        if "failed" in d and isinstance(d["failed"], bool):
            return not d["failed"]
    return None


def program_view(data: Any, where: str) -> dict[str, Any]:
    """The robot programs (issue 10): stations with their instructions."""
    if not isinstance(data, dict):
        raise InputError("a program file is a JSON object with \"stations\"", where)
    stations = _first(data, "stations", "workstations", "programs")
    if not isinstance(stations, list):
        raise InputError("the program has no \"stations\" list", f"{where}: stations")
    out = []
    for n, st in enumerate(stations):
        if not isinstance(st, dict):
            continue
        ins = _first(st, "instructions", "program", "steps") or []
        rows = []
        for i in ins if isinstance(ins, list) else []:
            if not isinstance(i, dict):
                continue
            target = i.get("target") if isinstance(i.get("target"), dict) else {}
            rows.append({
                "id": i.get("id"), "subtask": i.get("subtask"), "skill": i.get("skill"), "phase": i.get("phase"),
                "op": i.get("op"),
                "position": target.get("position"), "orientation": target.get("orientation"),
                "object": i.get("object"), "params": i.get("params") if isinstance(i.get("params"), dict) else {},
            })
        out.append({"index": _first(st, "index", "station") or n + 1, "robot": st.get("robot"), "instructions": rows})
    redundancy = data.get("redundancy") if isinstance(data.get("redundancy"), dict) else {}
    skills = data.get("skills") if isinstance(data.get("skills"), dict) else {}
    labels = {k: str(v.get("label")) for k, v in skills.items() if isinstance(v, dict) and v.get("label")}
    return {"product": data.get("product"), "stations": out, "format": data.get("format"), "labels": labels,
            "before": redundancy.get("before"), "after": redundancy.get("after"),
            "removed": _first(redundancy, "saved") if redundancy else _first(data, "removed", "saved"),
            "removed_by": redundancy.get("removed") if isinstance(redundancy.get("removed"), dict) else {}}


def _checks(value: Any) -> list[dict[str, Any]]:
    if isinstance(value, dict):
        items = [{"name": k, **(v if isinstance(v, dict) else {"value": v})} for k, v in value.items()]
    elif isinstance(value, list):
        items = [v if isinstance(v, dict) else {"name": str(v)} for v in value]
    else:
        return []
    out = []
    for c in items:
        out.append({"name": _first(c, "name", "check", "kind") or "check", "passed": verdict(c),
                    "value": _first(c, "value", "measured", "error"), "tolerance": _first(c, "tolerance", "limit", "threshold"),
                    "unit": c.get("unit") if isinstance(c.get("unit"), str) else "",
                    "message": _first(c, "message", "reason", "detail")})
    return out


def replay_view(data: Any, where: str, base: Path) -> dict[str, Any]:
    """The replay report (issue 11): verdicts per instruction and station, frames, a GIF."""
    if not isinstance(data, dict):
        raise InputError("a replay report is a JSON object", where)
    instructions: list[dict[str, Any]] = []
    stations: list[dict[str, Any]] = []

    def take(ins: Any, station: Any, kind: str = "") -> None:
        for i in ins if isinstance(ins, list) else []:
            if not isinstance(i, dict):
                continue
            checks = _checks(_first(i, "checks", "results") or [])
            v = verdict(i)
            if v is None and checks and all(c["passed"] is not None for c in checks):
                v = all(c["passed"] for c in checks)
            status = i.get("status") if isinstance(i.get("status"), str) else ""
            skill = _first(i, "skill", "op")
            instructions.append({"id": _first(i, "id", "instruction"), "station": _first(i, "station", "workstation") or station,
                                 "subtask": i.get("subtask"), "skill": f"{kind}: {skill}" if kind and skill else kind or skill,
                                 "passed": v, "status": status, "object": i.get("object"),
                                 "checks": checks, "message": _first(i, "message", "reason", "failure", "error")})

    take(data.get("setup"), None, "carrier")  # issue 11's carrier moves that bring tools and parts
    take(data.get("instructions"), None)
    for n, st in enumerate(_first(data, "stations", "workstations") or []):
        if not isinstance(st, dict):
            continue
        index = _first(st, "index", "station") or n + 1
        take(st.get("instructions"), index)
        time_check = _checks([st["time_check"]]) if isinstance(st.get("time_check"), dict) else []
        note = _first(st, "message", "reason")
        if note is None and time_check and time_check[0]["message"]:
            note = time_check[0]["message"]
        stations.append({"index": index, "passed": verdict(st), "robot": st.get("robot"),
                         "simulated": _first(st, "simulated_time", "sim_time", "simulated", "time"),
                         "planned": _first(st, "planned_load", "planned", "load"),
                         "message": note})
    frames = []
    for f in _first(data, "frames", "snapshots") or []:
        if isinstance(f, str):
            frames.append({"path": f, "caption": Path(f).name})
        elif isinstance(f, dict) and _first(f, "path", "file", "png"):
            p = str(_first(f, "path", "file", "png"))
            caption = " ".join(str(x) for x in (f.get("subtask"), f.get("instruction"), f.get("caption")) if x) or Path(p).name
            frames.append({"path": p, "caption": caption})
    gif = _first(data, "gif", "animation")
    overall = verdict(data)
    if overall is None and instructions and all(i["passed"] is not None for i in instructions):
        overall = all(i["passed"] for i in instructions)
    message = _first(data, "message", "reason")
    first = data.get("first_failure")
    if message is None and isinstance(first, dict):
        message = (f"first failure: {first.get('id')} (station {first.get('station')}, {first.get('op')}): "
                   f"{first.get('check')}" + (f", {first['detail']}" if first.get("detail") else ""))
    notes = [str(n) for n in data.get("notes") or [] if isinstance(n, (str, int, float))]
    return {"passed": overall, "instructions": instructions, "stations": stations, "frames": frames,
            "gif": str(gif) if isinstance(gif, str) else None, "base": base,
            "real_time_factor": _first(data, "real_time_factor", "rtf"),
            "sim_time": data.get("sim_time"), "wall_time": data.get("wall_time"),
            "message": message, "notes": notes}
