"""Robot programs: a plan mapped to one instruction list per workstation (paper §4.4).

`map_plan` runs both stages (assemplanner.skills.mapping, .params) and returns the program as
a dict in the format `skills map -o PROGRAM.json` writes (docs/skills.md, "assemplanner-program/1";
the replay reads it: fields are added, never renamed). `to_text` renders it as a readable robot
program, one instruction per line (mov → grasp → mov → release, as in the paper's Fig. 6).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Optional

from assemplanner.errors import InputError
from assemplanner.scene.model import Scene
from assemplanner.skills.mapping import REMOVALS, expand, remove_redundant
from assemplanner.skills.params import Completer
from assemplanner.skills.rules import RuleSet, load_rules

PROGRAM_FORMAT = "assemplanner-program/1"
PLAN_FORMAT = "assemplanner-plan/1"


def read_json(path: Path, what: str) -> dict[str, Any]:
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError(f"cannot read the {what}: {exc.strerror or exc}", str(path)) from None
    except ValueError as exc:
        line = getattr(exc, "lineno", None)
        raise InputError(f"the {what} is not valid JSON: {exc}", f"{path}:{line}" if line else str(path)) from None
    if not isinstance(data, dict):
        raise InputError(f"the {what} must be a JSON object", str(path))
    return data


def check_plan(plan: dict[str, Any], where: Optional[str] = None) -> None:
    """The fields mapping needs (docs/plan-format.md); `assemplanner check` validates the rest."""
    from assemplanner.plan.schema import validate_plan

    fmt = plan.get("format") if isinstance(plan, dict) else None
    if fmt is not None and fmt != PLAN_FORMAT:
        raise InputError(f"this is not a plan (format {fmt!r}; expected {PLAN_FORMAT!r})", where)
    validate_plan(plan, where)  # the fields' presence and types; below, what a schema cannot say
    if plan.get("status") == "blocked":
        raise InputError("the plan is blocked (its scene lacks resources; see its \"missing\"): there is nothing to map", where)
    stations = {s.get("index") for s in plan["stations"]}
    for k, sub in enumerate(plan["subtasks"], 1):
        if not sub["id"]:
            raise InputError(f"subtask {k} needs an \"id\" and an \"action\" (pick, place, process, transfer)", where)
        if sub.get("station") not in stations:
            raise InputError(f"subtask {sub['id']} is at station {sub.get('station')!r}, which the plan's stations do not hold", where)


def scene_for(plan: dict[str, Any], scene: Optional[Path] = None) -> Scene:
    """The scene the plan ran in: `scene` if given, else the plan's scene.source, else the packaged cell."""
    from assemplanner.scene import load_scene

    info = plan.get("scene") or {}
    if scene is None and info.get("source") and Path(info["source"]).is_file():
        scene = Path(info["source"])
    loaded = load_scene(scene)
    if scene is None and info.get("name") and info["name"] != loaded.name:
        raise InputError(f"the plan ran in the scene {info['name']!r}, whose file {info.get('source')!r} is not here; "
                         "pass it with --scene", "--scene")
    return loaded


def rules_for(plan: dict[str, Any], rules: Optional[Path] = None) -> RuleSet:
    """`rules` if given, else the plan's knowledge-base folder's skill_rules.json (if any), on top of the packaged ones."""
    if rules is None:
        folder = kb_folder(plan)
        if folder is not None:
            return load_rules(folder)
    return load_rules(rules)


def kb_folder(plan: dict[str, Any]) -> Optional[Path]:
    """The plan's knowledge-base folder (its "kb" names the folder or the store inside it), if it is here."""
    kb = plan.get("kb")
    if not kb:
        return None
    path = Path(str(kb))
    if path.name == "store" and (path.parent / "skill_rules.json").is_file():
        return path.parent
    return path if path.is_dir() else None


def map_plan(plan: dict[str, Any], scene: Scene, rules: Optional[RuleSet] = None, where: Optional[str] = None) -> dict[str, Any]:
    """The robot program of `plan` (a plan dict, docs/plan-format.md) in `scene`."""
    rules = rules or load_rules()
    check_plan(plan, where)
    mapped = expand(plan, rules, where)
    before: dict[int, int] = {}
    for m in mapped:
        before[int(m.subtask["station"])] = before.get(int(m.subtask["station"]), 0) + len(m.raws)
    removed = remove_redundant(mapped, rules.home_tool)
    completer = Completer(plan, scene, rules, where)
    by_station: dict[int, list[dict[str, Any]]] = {int(s["index"]): [] for s in plan["stations"]}
    subtasks = []
    n = 0
    for m in mapped:
        ids = []
        for r in m.raws:
            n += 1
            params, sources = completer.params(m, r)
            ins = {"id": f"I{n:04d}", "subtask": m.subtask["id"], "skill": m.rule.skill, "phase": r.phase, "op": r.op,
                   "target": completer.pose(m, r), "object": r.object, "params": params, "sources": sources}
            by_station[int(m.subtask["station"])].append(ins)
            ids.append(ins["id"])
        subtasks.append({"id": m.subtask["id"], "station": int(m.subtask["station"]), "action": m.subtask.get("action"),
                         "item": m.subtask.get("item"), "kind": m.subtask.get("kind"), "step": m.subtask.get("step"),
                         "op_type": (m.step or {}).get("op_type") if m.subtask.get("action") == "process" else None,
                         "operation": (m.step or {}).get("operation") if m.subtask.get("action") == "process" else None,
                         "tool": ((m.step or {}).get("tools") or [None])[0] if m.subtask.get("action") == "process" else None,
                         "reference": m.reference, "skill": m.rule.skill, "rule": m.rule.id,
                         "text": m.subtask.get("text"), "instructions": ids})
    stations = []
    total = {k: 0 for k in REMOVALS}
    for st in plan["stations"]:
        index = int(st["index"])
        ws = next((w for w in scene.workstations if w.index == index), None)
        robot = ws.robot if ws is not None else None
        gone = removed.get(index, {k: 0 for k in REMOVALS})
        for k in REMOVALS:
            total[k] += gone[k]
        stations.append({
            "index": index,
            "workstation": st.get("workstation") or (ws.name if ws else f"Workstation {index}"),
            "robot": st.get("robot") or (robot.name if robot else None),
            "robot_model": robot.model if robot else None,
            "robot_base": {"position": [round(x, 4) for x in robot.position], "yaw": robot.yaw} if robot else None,
            "instructions": by_station[index],
            "redundancy": {"before": before.get(index, 0), "after": len(by_station[index]), "removed": gone},
        })
    used = sorted({m.rule.skill for m in mapped})
    used_rules = list(dict.fromkeys(m.rule.id for m in mapped))
    info = plan.get("scene") or {}
    return {
        "format": PROGRAM_FORMAT,
        "product": plan["product"],
        "product_kind": plan.get("product_kind"),
        "instruction": plan.get("instruction"),
        "plan": where,
        "scene": {"name": scene.name, "source": scene.source or info.get("source")},
        "rule_files": rules.sources,
        "approach_height": rules.approach_height,
        "home_tool": rules.home_tool,
        "stations": stations,
        "subtasks": subtasks,
        "skills": {k: {"label": rules.skills[k].label, "family": rules.skills[k].family} for k in used},
        "rules": [next(r for r in rules.rules if r.id == rid).to_dict() for rid in used_rules],
        "redundancy": {"before": sum(before.values()), "after": n, "saved": sum(before.values()) - n, "removed": total},
    }


def map_plan_file(plan_path: Path, scene: Optional[Path] = None, rules: Optional[Path] = None) -> dict[str, Any]:
    plan = read_json(plan_path, "plan")
    check_plan(plan, str(plan_path))
    return map_plan(plan, scene_for(plan, scene), rules_for(plan, rules), where=str(plan_path))


def read_program(path: Path) -> dict[str, Any]:
    data = read_json(path, "program")
    if data.get("format") != PROGRAM_FORMAT:
        raise InputError(f"this is not a robot program (format {data.get('format')!r}; expected {PROGRAM_FORMAT!r})", str(path))
    return data


def load_mapped(path: Path, scene: Optional[Path] = None, rules: Optional[Path] = None) -> dict[str, Any]:
    """A program from PROGRAM.json, or mapped on the fly from PLAN.json."""
    data = read_json(path, "plan or program")
    if data.get("format") == PROGRAM_FORMAT:
        return data
    check_plan(data, str(path))
    return map_plan(data, scene_for(data, scene), rules_for(data, rules), where=str(path))


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:g}"
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    return json.dumps(v, ensure_ascii=False)


def to_text(program: dict[str, Any]) -> str:
    """A readable robot program: per station, per subtask, one instruction a line."""
    red = program["redundancy"]
    lines = [f"; robot program for {program['product']} ({program.get('product_kind') or 'product'}), scene {program['scene']['name']}",
             f"; {red['after']} instructions ({red['before']} before redundancy removal: "
             + ", ".join(f"{v} {k.replace('_', ' ')}" for k, v in red["removed"].items()) + ")"]
    subtasks = {s["id"]: s for s in program["subtasks"]}
    for st in program["stations"]:
        lines.append("")
        lines.append(f"STATION {st['index']}  {st['workstation']}  robot {st['robot']} ({st.get('robot_model')})  "
                     f"{st['redundancy']['after']} instructions")
        current = None
        for ins in st["instructions"]:
            if ins["subtask"] != current:
                current = ins["subtask"]
                sub = subtasks.get(current, {})
                lines.append(f"  ; {current} {sub.get('text') or sub.get('action')}  [{ins['skill']}, rule {sub.get('rule')}]")
            pos = ", ".join(f"{x:g}" for x in ins["target"]["position"])
            quat = ", ".join(f"{x:g}" for x in ins["target"]["orientation"])
            args = " ".join(f"{k}={_fmt(v)}" for k, v in ins["params"].items())
            obj = f" {_fmt(ins['object'])}" if ins.get("object") is not None else ""
            lines.append(f"  {ins['id']}  {ins['op']:<11} ({pos}) q({quat}){obj}{'  ' + args if args else ''}")
    return "\n".join(lines) + "\n"
