"""Stage 1 of the low-level planner (paper §4.4): subtasks → skills → Start / Operation / End
instructions, then the removal of redundant instructions.

Each subtask of the plan (docs/plan-format.md) takes the first rule of the rule table that
matches it (assemplanner.skills.rules); the rule's skill expands into instruction templates
with symbolic places ("the fixture of station 2", "above slot shelf-3-slot-1"). No rule is an
error naming the step. Redundancy removal then works per station, in three passes, each
counted:

- `tool_change`: a tool change to the tool the arm already holds;
- `end_start`: the End of one skill and the Start of the next on the same reference part (the
  step's base part, else the work piece) at one station, when the End retreats to the very
  pose the Start approaches and nothing else lies between them: the arm goes on directly;
- `same_pose`: a move to the pose the arm is already at.

Stage 2 (assemplanner.skills.params) turns the symbolic places into poses and fills in values.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional

from assemplanner.errors import InputError
from assemplanner.skills.rules import Rule, RuleSet

PART_ROLES = (None, "base", "assembly")  # parts a step brings into the work piece; tooling and product do not


@dataclass
class Raw:
    """One instruction before its pose and values are filled in."""

    op: str
    station: int
    subtask: str
    skill: str
    rule: str
    phase: str
    place: Optional[tuple] = None  # (kind, station-or-slot): ("slot", id) | ("fixture"|"tray"|"tool_rack", station)
    approach: bool = False
    object: Optional[str] = None
    tool: Optional[str] = None  # tool_change
    params: list[str] = field(default_factory=list)
    part: Optional[dict[str, Any]] = None  # the part of a for_each
    reference: Optional[str] = None

    @property
    def pose_key(self) -> Optional[tuple]:
        if self.op == "tool_change":
            return ("tool_rack", self.station, False)
        if self.op == "mov" and self.place is not None:
            return (*self.place, self.approach)
        return None


@dataclass
class Mapped:
    """One subtask, its rule and skill, and its instructions (before and after removal)."""

    subtask: dict[str, Any]
    step: Optional[dict[str, Any]]
    rule: Rule
    raws: list[Raw]
    reference: Optional[str]


def step_facts(subtask: dict[str, Any], step: Optional[dict[str, Any]]) -> dict[str, Any]:
    tools = (step or {}).get("tools") or []
    return {"action": subtask.get("action"), "kind": subtask.get("kind"),
            "op_type": (step or {}).get("op_type") if subtask.get("action") == "process" else None,
            "operation": (step or {}).get("operation") if subtask.get("action") == "process" else None,
            "tool": tools[0] if tools and subtask.get("action") == "process" else None}


def describe(subtask: dict[str, Any], step: Optional[dict[str, Any]]) -> str:
    """How an error names a subtask: its id, and the step it works on."""
    sid = subtask.get("id", "?")
    if subtask.get("action") == "process" and step is not None:
        return f"subtask {sid} (step {step.get('index')} {step.get('operation')!r})"
    if subtask.get("item") is not None:
        return f"subtask {sid} ({subtask.get('action')} {subtask.get('item')!r})"
    return f"subtask {sid} ({subtask.get('action')})"


def expand(plan: dict[str, Any], rules: RuleSet, where: Optional[str] = None) -> list[Mapped]:
    """Every subtask of the plan with its rule and raw instructions, in the plan's order."""
    steps = {s.get("index"): s for s in plan.get("steps") or []}
    product = plan.get("product")
    in_workpiece: set[str] = set()
    out: list[Mapped] = []
    for sub in plan.get("subtasks") or []:
        step = steps.get(sub.get("step")) if sub.get("step") is not None else None
        if sub.get("action") == "process" and step is None:
            raise InputError(f"{describe(sub, None)} names step {sub.get('step')!r}, which the plan's steps do not hold", where)
        facts = step_facts(sub, step)
        rule = rules.find(facts)
        if rule is None:
            what = (f"operation type {facts['op_type']!r}" if sub.get("action") == "process"
                    else f"action {sub.get('action')!r} of kind {sub.get('kind')!r}")
            raise InputError(f"{describe(sub, step)}: no skill rule maps {what}; add a rule to skill_rules.json "
                             "(the packaged table, or one in the knowledge-base folder)", where)
        station = int(sub.get("station"))
        reference = None
        new_parts: list[dict[str, Any]] = []
        if sub.get("action") == "process":
            parts = [p for p in step.get("parts") or [] if p.get("part_number") and p.get("role") in PART_ROLES]
            base = next((p["part_number"] for p in parts if p.get("role") == "base"), None)
            reference = base or product
            parts.sort(key=lambda p: p.get("role") != "base")
            for p in parts:
                if p["part_number"] not in in_workpiece and p["part_number"] not in {q["part_number"] for q in new_parts}:
                    new_parts.append(p)
            in_workpiece.update(p["part_number"] for p in parts)
        elif sub.get("action") == "transfer":
            reference = product
        phases = rules.phases(rule)
        raws: list[Raw] = []
        ctx = _Context(plan, sub, step, rule, rules, station, reference)
        for phase in ("start", "operation", "end"):
            for t in phases[phase]:
                if "for_each" in t:
                    body = t["do"] if isinstance(t["do"], list) else rules.templates[t["do"]]
                    for part in new_parts:
                        for inner in body:
                            raws.append(ctx.raw(inner, phase, part))
                else:
                    raws.append(ctx.raw(t, phase, None))
        out.append(Mapped(subtask=sub, step=step, rule=rule, raws=raws, reference=reference))
    return out


class _Context:
    def __init__(self, plan, sub, step, rule, rules, station, reference):
        self.plan, self.sub, self.step, self.rule, self.rules = plan, sub, step, rule, rules
        self.station, self.reference = station, reference

    def place(self, name: Optional[str]) -> Optional[tuple]:
        sub, st = self.sub, self.station
        if name is None:
            return None
        if name == "source":
            slot = (sub.get("from") or {}).get("slot")
            return ("slot", slot)
        if name == "destination":
            to = sub.get("to") or {}
            if sub.get("action") == "transfer":
                return ("fixture", int(to.get("station", st + 1)))
            target = to.get("target") or ("tool_rack" if sub.get("kind") == "tool" else "tray")
            return (target, int(to.get("station", st)))
        if name == "next_fixture":
            return ("fixture", int((sub.get("to") or {}).get("station", st + 1)))
        return (name, st)

    def obj(self, name: Optional[str], part: Optional[dict]) -> Optional[str]:
        if name == "item":
            return self.sub.get("item")
        if name == "part":
            return part["part_number"] if part else None
        if name == "workpiece":
            return self.plan.get("product")
        if name == "tool":
            return self.tool("step")
        return None

    def tool(self, name: str) -> str:
        if name != "step":
            return name
        tools = (self.step or {}).get("tools") or []
        return tools[0] if tools else self.rules.home_tool

    def raw(self, t: dict[str, Any], phase: str, part: Optional[dict]) -> Raw:
        op = t["op"]
        tool = self.tool(t["tool"]) if op == "tool_change" else None
        return Raw(op=op, station=self.station, subtask=self.sub.get("id"), skill=self.rule.skill, rule=self.rule.id,
                   phase=phase, place=self.place(t.get("to", t.get("at"))), approach=bool(t.get("approach")),
                   object=tool if op == "tool_change" else self.obj(t.get("object"), part), tool=tool,
                   params=list(t.get("params") or []), part=part, reference=self.reference)


REMOVALS = ("tool_change", "end_start", "same_pose")


def remove_redundant(mapped: list[Mapped], home_tool: str) -> dict[int, dict[str, int]]:
    """Drop redundant instructions in place; per station, how many of each kind went."""
    counts: dict[int, dict[str, int]] = {}
    by_station: dict[int, list[Mapped]] = {}
    for m in mapped:
        by_station.setdefault(int(m.subtask["station"]), []).append(m)
    for station, ms in by_station.items():
        c = counts.setdefault(station, {k: 0 for k in REMOVALS})
        # 1. tool changes to the tool already held
        held = home_tool
        for m in ms:
            keep = []
            for r in m.raws:
                if r.op == "tool_change":
                    if r.tool == held:
                        c["tool_change"] += 1
                        continue
                    held = r.tool
                keep.append(r)
            m.raws = keep
        # 2. a retreat (End) and the re-approach (Start) to the same pose on the same reference part
        for a, b in zip(ms, ms[1:]):
            end = [r for r in a.raws if r.phase == "end"]
            start = [r for r in b.raws if r.phase == "start"]
            if (end and start and a.reference is not None and a.reference == b.reference
                    and all(r.op == "mov" for r in end + start) and end[-1].pose_key == start[0].pose_key):
                a.raws = [r for r in a.raws if r.phase != "end"]
                b.raws = [r for r in b.raws if r.phase != "start"]
                c["end_start"] += len(end) + len(start)
        # 3. moves to where the arm already is
        at = None
        for m in ms:
            keep = []
            for r in m.raws:
                key = r.pose_key
                if r.op == "mov" and key == at:
                    c["same_pose"] += 1
                    continue
                if key is not None:
                    at = key
                keep.append(r)
            m.raws = keep
    return counts
