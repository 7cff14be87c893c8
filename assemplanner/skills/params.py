"""Stage 2 of the low-level planner (paper §4.4): parameter completion.

Poses come from the scene graph (assemplanner.scene): a shelf slot's resting point, the top
face of a workstation's fixture, parts tray or tool rack (`Box.top`), raised by the rules'
`approach_height` for an approach pose. Orientations are quaternions (qx, qy, qz, qw) of the
gripper in the scene frame: at a workstation the gripper points down (rotation of pi about x),
at a shelf it reaches in horizontally, towards +y (the shelves stand behind the line, see
assemplanner.scene.layout).

Values come from the plan's step, which carries the knowledge graph's text for it (operation
name and description: "Tighten to 25 N-m"), from the step's fields (its duration), from the
subtask or the part usage (quantities), and else from the skill's documented default
(skill_rules.json, docs/skills.md). A value that none of them gives is an error naming the
subtask and the parameter, never a silent zero. Each instruction records where each of its
values came from (`sources`).
"""

from __future__ import annotations

import re
from typing import Any, Optional

from assemplanner.errors import InputError
from assemplanner.scene.model import Scene
from assemplanner.skills.mapping import Mapped, Raw, describe
from assemplanner.skills.rules import RuleSet

DOWN = [1.0, 0.0, 0.0, 0.0]  # gripper z axis along -z
INTO_SHELF = [-0.7071068, 0.0, 0.0, 0.7071068]  # gripper z axis along +y


def step_text(step: Optional[dict[str, Any]]) -> str:
    if not step:
        return ""
    return ". ".join(str(step.get(k) or "") for k in ("operation", "description") if step.get(k))


def extract(pattern: dict[str, Any], text: str) -> Optional[float]:
    """The first value `pattern` (an entry of the rules' `patterns`) finds in `text`, in its unit."""
    m = re.search(pattern["regex"], text, re.IGNORECASE)
    if not m:
        return None
    number = float(m.group(1).replace(",", "."))
    units = pattern.get("units")
    if units and m.lastindex and m.lastindex >= 2:
        unit = m.group(2)
        scale = next((v for k, v in units.items() if k.casefold() == unit.casefold() and k == unit), None)
        if scale is None:
            scale = next((v for k, v in units.items() if k.casefold() == unit.casefold()), 1.0)
    else:
        scale = pattern.get("scale", 1.0)
    value = number * scale
    if pattern.get("integer"):
        return int(round(value))
    return round(value, 6)


def _number(v: Any) -> Any:
    if isinstance(v, float) and v.is_integer():
        return int(v) if abs(v) < 1e15 else v
    return v


class Completer:
    def __init__(self, plan: dict[str, Any], scene: Scene, rules: RuleSet, where: Optional[str]):
        self.plan, self.scene, self.rules, self.where = plan, scene, rules, where

    def missing(self, m: Mapped, name: str, why: str) -> InputError:
        return InputError(f"{describe(m.subtask, m.step)}: the {m.rule.skill} skill needs the parameter {name!r}, "
                          f"and {why}", self.where)

    # ---------------------------------------------------------------- poses
    def pose(self, m: Mapped, r: Raw) -> dict[str, list[float]]:
        place = r.place if r.op != "tool_change" else ("tool_rack", r.station)
        if place is None:
            raise self.missing(m, "target", f"its {r.op} instruction names no place")
        kind, key = place
        if kind == "slot":
            slot = next((s for s in self.scene.slots if s.id == key), None)
            if slot is None:
                raise self.missing(m, "target", f"the scene {self.scene.name!r} has no slot {key!r} (the pick's from.slot)")
            pos, orient = slot.position, INTO_SHELF
        else:
            ws = next((w for w in self.scene.workstations if w.index == key), None)
            if ws is None:
                raise self.missing(m, "target", f"the scene {self.scene.name!r} has no workstation {key}")
            box = getattr(ws, kind, None)
            if box is None:
                raise self.missing(m, "target", f"workstation {key} of the scene {self.scene.name!r} has no {kind.replace('_', ' ')}")
            pos, orient = box.top, DOWN
        x, y, z = pos
        if r.approach:
            z += self.rules.approach_height
        return {"position": [round(x, 4), round(y, 4), round(z, 4)], "orientation": list(orient)}

    # ---------------------------------------------------------------- values
    def value(self, m: Mapped, r: Raw, name: str, spec: dict[str, Any]) -> tuple[Any, Optional[str]]:
        for source in spec.get("from") or []:
            v = None
            if source == "text":
                pattern = self.rules.patterns.get(spec.get("pattern", name))
                if pattern is None:
                    raise InputError(f"the parameter {name!r} of the {m.rule.skill} skill reads the text with the pattern "
                                     f"{spec.get('pattern', name)!r}, which the rules do not define", self.rules.sources[0])
                v = extract(pattern, step_text(m.step))
            elif source.startswith("step."):
                v = (m.step or {}).get(source[5:])
            elif source.startswith("subtask."):
                v = m.subtask.get(source[8:])
            elif source.startswith("part."):
                v = (r.part or {}).get(source[5:])
            if v is not None:
                return _number(v), source
        if spec.get("default") is not None:
            return _number(spec["default"]), "default"
        return None, None

    def params(self, m: Mapped, r: Raw) -> tuple[dict[str, Any], dict[str, str]]:
        out: dict[str, Any] = {}
        src: dict[str, str] = {}
        if r.op == "tool_change":
            out["tool"] = r.tool
            src["tool"] = "step.tools" if r.tool in ((m.step or {}).get("tools") or []) else "rule"
        if r.op == "mov" and r.approach:
            out["clearance"] = self.rules.approach_height
            src["clearance"] = "rules"
        specs = self.rules.param_specs(m.rule)
        for name in r.params:
            spec = self.rules.part_params.get(name) if r.part is not None and name in self.rules.part_params else specs.get(name)
            if spec is None:
                raise InputError(f"the {m.rule.skill} skill's {r.op} instruction names the parameter {name!r}, "
                                 "which the skill does not define", self.rules.skills[m.rule.skill].source)
            value, source = self.value(m, r, name, spec)
            if value is None:
                if spec.get("optional") and not spec.get("required"):
                    continue
                froms = ", ".join(spec.get("from") or []) or "no source"
                raise self.missing(m, name, f"neither the plan's step nor the knowledge base gives it ({froms}) "
                                            "and the skill has no default")
            out[name] = value
            src[name] = source
        return out, src
