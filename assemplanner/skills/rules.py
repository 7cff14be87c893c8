"""The skill-mapping rules as data: loading, checking, inheritance and matching (paper §4.4, Stage 1).

The paper maps subtasks to robot skills with Cypher rules over its plan graph. Here the rules
are a JSON table (`skill_rules.json` beside this module, documented in it and in
docs/skills.md) that a process engineer can read and extend: a knowledge-base folder may hold
its own `skill_rules.json`, whose rules are tried first and whose skills add to or replace the
packaged ones. The same table is printed as Cypher `MATCH ... MERGE` statements by
`assemplanner.skills.cypher.rules_cypher`, so the two stay one definition.
"""

from __future__ import annotations

import copy
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from assemplanner.errors import InputError

RULES_FILE = Path(__file__).with_name("skill_rules.json")
RULES_NAME = RULES_FILE.name
PACKAGED = "assemplanner/skills/skill_rules.json"  # how rules name the packaged file (the same on every install)
ACTIONS = ("pick", "place", "process", "transfer")
OPS = ("mov", "grasp", "release", "press", "screw", "tool_change", "wait")
PLACES = ("source", "destination", "fixture", "tray", "tool_rack", "next_fixture")
OBJECTS = ("item", "part", "workpiece", "tool")
MATCH_KEYS = ("action", "kind", "op_type", "operation", "tool")
PHASES = ("start", "operation", "end")


@dataclass
class Rule:
    id: str
    skill: str
    match: dict[str, Any]
    source: str  # file the rule came from
    start: Optional[list] = None  # a rule may replace its skill's phases
    operation: Optional[list] = None
    end: Optional[list] = None
    defaults: dict[str, Any] = field(default_factory=dict)

    def matches(self, facts: dict[str, Any]) -> bool:
        """`facts`: action, kind, op_type, operation, tool of one subtask (None where it has none)."""
        for key, want in self.match.items():
            have = facts.get(key)
            if key in ("operation", "tool"):
                if have is None or not re.search(want, str(have), re.IGNORECASE):
                    return False
            elif isinstance(want, list):
                if have not in want:
                    return False
            elif have != want:
                return False
        return True

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"id": self.id, "skill": self.skill, "match": self.match, "source": self.source}
        if self.defaults:
            d["defaults"] = self.defaults
        return d


@dataclass
class Skill:
    name: str
    label: str
    family: str
    start: list
    operation: list
    end: list
    params: dict[str, dict[str, Any]]
    source: str

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "label": self.label, "family": self.family, "params": self.params,
                "start": self.start, "operation": self.operation, "end": self.end, "source": self.source}


@dataclass
class RuleSet:
    rules: list[Rule]
    skills: dict[str, Skill]
    templates: dict[str, list]
    patterns: dict[str, dict[str, Any]]
    part_params: dict[str, dict[str, Any]]
    approach_height: float
    home_tool: str
    sources: list[str]

    def find(self, facts: dict[str, Any]) -> Optional[Rule]:
        return next((r for r in self.rules if r.matches(facts)), None)

    def phases(self, rule: Rule) -> dict[str, list]:
        skill = self.skills[rule.skill]
        return {p: (getattr(rule, p) if getattr(rule, p) is not None else getattr(skill, p)) for p in PHASES}

    def param_specs(self, rule: Rule) -> dict[str, dict[str, Any]]:
        specs = copy.deepcopy(self.skills[rule.skill].params)
        for name, value in rule.defaults.items():
            specs.setdefault(name, {})["default"] = value
        return specs

    def to_dict(self) -> dict[str, Any]:
        return {"sources": self.sources, "approach_height": self.approach_height, "home_tool": self.home_tool,
                "rules": [r.to_dict() for r in self.rules],
                "skills": {k: s.to_dict() for k, s in self.skills.items()}}


def _read(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError(f"cannot read the skill rules: {exc.strerror or exc}", str(path)) from None
    except ValueError as exc:
        line = getattr(exc, "lineno", None)
        raise InputError(f"the skill rules are not valid JSON: {exc}", f"{path}:{line}" if line else str(path)) from None
    if not isinstance(data, dict):
        raise InputError("the skill rules must be a JSON object with \"rules\" and \"skills\"", str(path))
    return data


def _check_templates(steps: Any, where: str, what: str, templates: dict[str, Any]) -> None:
    if not isinstance(steps, list):
        raise InputError(f"{what} must be a list of instruction templates", where)
    for t in steps:
        if not isinstance(t, dict):
            raise InputError(f"{what}: every instruction template is an object, got {t!r}", where)
        if "for_each" in t:
            if t["for_each"] != "new_parts":
                raise InputError(f"{what}: for_each must be \"new_parts\", got {t['for_each']!r}", where)
            body = t.get("do")
            if isinstance(body, str):
                if body not in templates:
                    raise InputError(f"{what}: for_each names the template {body!r}, which the rules do not define", where)
            else:
                _check_templates(body, where, what, templates)
            continue
        if t.get("op") not in OPS:
            raise InputError(f"{what}: op {t.get('op')!r} is not one of {', '.join(OPS)}", where)
        place = t.get("to", t.get("at"))
        if t["op"] == "mov" and place is None:
            raise InputError(f"{what}: a mov needs \"to\"", where)
        if place is not None and place not in PLACES:
            raise InputError(f"{what}: place {place!r} is not one of {', '.join(PLACES)}", where)
        if t.get("object") is not None and t["object"] not in OBJECTS:
            raise InputError(f"{what}: object {t['object']!r} is not one of {', '.join(OBJECTS)}", where)
        if t["op"] == "tool_change" and not t.get("tool"):
            raise InputError(f"{what}: a tool_change needs \"tool\" (a tool name, or \"step\" for the step's tool)", where)


def _without(templates: list, names: set) -> list:
    for t in templates:
        if "params" in t:
            t["params"] = [n for n in t["params"] if n not in names]
        if isinstance(t.get("do"), list):
            _without(t["do"], names)
    return templates


def load_rules(extra: Optional[Path] = None) -> RuleSet:
    """The packaged rules, with `extra` (a skill_rules.json, or a folder holding one) tried first."""
    paths: list[Path] = []
    if extra is not None:
        extra = Path(extra)
        if extra.is_dir():
            extra = extra / RULES_NAME
            if extra.is_file():
                paths.append(extra)
        elif extra.is_file():
            paths.append(extra)
        else:
            raise InputError("no such skill-rules file", str(extra))
    paths.append(RULES_FILE)
    raw_skills: dict[str, tuple[dict[str, Any], str]] = {}
    rules: list[Rule] = []
    templates: dict[str, list] = {}
    patterns: dict[str, dict[str, Any]] = {}
    part_params: dict[str, dict[str, Any]] = {}
    approach = None
    home = None
    # The packaged file is read last; entries already given by the user's file win.
    for path in paths:
        data = _read(path)
        where = PACKAGED if path == RULES_FILE else str(path)
        for name, spec in (data.get("skills") or {}).items():
            if not isinstance(spec, dict):
                raise InputError(f"skill {name!r} must be an object", where)
            raw_skills.setdefault(name, (spec, where))
        for name, body in (data.get("templates") or {}).items():
            templates.setdefault(name, body)
        for name, body in (data.get("patterns") or {}).items():
            patterns.setdefault(name, body)
        for name, body in (data.get("part_params") or {}).items():
            part_params.setdefault(name, body)
        if approach is None and "approach_height" in data:
            approach = data["approach_height"]
        if home is None and data.get("home_tool"):
            home = data["home_tool"]
        for k, r in enumerate(data.get("rules") or [], 1):
            if not isinstance(r, dict) or not r.get("id") or not r.get("skill") or not isinstance(r.get("match", {}), dict):
                raise InputError(f"rule {k} needs an \"id\", a \"skill\" and a \"match\" object", where)
            bad = [key for key in r.get("match", {}) if key not in MATCH_KEYS]
            if bad:
                raise InputError(f"rule {r['id']!r} matches on {bad[0]!r}; the keys are {', '.join(MATCH_KEYS)}", where)
            for key in ("operation", "tool"):
                if key in r.get("match", {}):
                    try:
                        re.compile(r["match"][key])
                    except re.error as exc:
                        raise InputError(f"rule {r['id']!r}: bad {key} pattern: {exc}", where) from None
            if r["match"].get("action", "process") not in ACTIONS:
                raise InputError(f"rule {r['id']!r}: action {r['match']['action']!r} is not one of {', '.join(ACTIONS)}", where)
            if any(x.id == r["id"] for x in rules):
                continue  # the user's rule of that id replaces the packaged one
            rules.append(Rule(id=r["id"], skill=r["skill"], match=dict(r.get("match", {})), source=where,
                              start=r.get("start"), operation=r.get("operation"), end=r.get("end"),
                              defaults=dict(r.get("defaults") or {})))

    skills: dict[str, Skill] = {}

    def resolve(name: str, chain: tuple[str, ...] = ()) -> Skill:
        if name in skills:
            return skills[name]
        if name not in raw_skills:
            raise InputError(f"the skill {name!r} is not defined", chain and raw_skills[chain[-1]][1] or None)
        if name in chain:
            raise InputError(f"skill {name!r} inherits from itself", raw_skills[name][1])
        spec, where = raw_skills[name]
        base = resolve(spec["base"], chain + (name,)) if spec.get("base") else None
        params = copy.deepcopy(base.params) if base else {}
        dropped = set()
        for key, value in (spec.get("params") or {}).items():
            if value is None:
                params.pop(key, None)  # null removes an inherited parameter, from the inherited instructions too
                dropped.add(key)
            else:
                params[key] = value
        phases = {}
        for p in PHASES:
            if p in spec:
                phases[p] = spec[p]
            elif base is not None:
                phases[p] = _without(copy.deepcopy(base.__dict__[p]), dropped)
            else:
                raise InputError(f"skill {name!r} has no {p!r} instructions (and no base skill)", where)
            _check_templates(phases[p], where, f"skill {name!r} {p}", templates)
        skills[name] = Skill(name=name, label=spec.get("label", name), family=spec.get("family", ""),
                             start=phases["start"], operation=phases["operation"], end=phases["end"],
                             params=params, source=where)
        return skills[name]

    for name in raw_skills:
        resolve(name)
    for r in rules:
        if r.skill not in skills:
            raise InputError(f"rule {r.id!r} names the skill {r.skill!r}, which the rules do not define", r.source)
        for p in PHASES:
            if getattr(r, p) is not None:
                _check_templates(getattr(r, p), r.source, f"rule {r.id!r} {p}", templates)
    for name, body in templates.items():
        _check_templates(body, str(RULES_FILE), f"template {name!r}", templates)
    for name, pat in patterns.items():
        try:
            re.compile(pat["regex"])
        except (KeyError, TypeError, re.error) as exc:
            raise InputError(f"value pattern {name!r} needs a valid \"regex\": {exc}", str(paths[0])) from None
    return RuleSet(rules=rules, skills=skills, templates=templates, patterns=patterns, part_params=part_params,
                   approach_height=float(approach if approach is not None else 0.1), home_tool=home or "gripper",
                   sources=[PACKAGED if p == RULES_FILE else str(p) for p in paths])
