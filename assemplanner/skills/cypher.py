"""The mapped plan as a Cypher script, and the mapping rules as Cypher (paper §4.4).

The paper keeps its plan in a graph database and maps subtasks to skills with Cypher rules.
`program_cypher` writes a program (assemplanner.skills.program) as a script that builds that
graph: the product, its workstations, subtasks, skills, instructions, the rules that mapped
them, and their order (`NEXT` between subtasks and between a station's instructions, `FIRST`
from a station to its first instruction). `rules_cypher` writes the rule table as
`MATCH ... MERGE` statements that map the `Subtask` nodes of such a graph to `Skill` nodes,
first rule first, as the mapper does.

Two dialects: `neo4j` (uniqueness constraints, then `MERGE`, so the script can be run again)
and `kuzu` (node and relationship tables first, as Kùzu and its fork LadybugDB need, then
`CREATE`). One statement per line, each ending with `;`: strings are single-quoted with
backslash escapes (`\\\\`, `\\'`, `\\n`, `\\r`, `\\t`, `\\uXXXX` for other control characters),
so no statement spans lines and any name survives; other characters are written as they are
(UTF-8). Parameters (`params`, `sources`) are JSON text in a string property, as a graph
property cannot hold a map in every engine.
"""

from __future__ import annotations

import json
import re
from typing import Any, Iterable, Optional

from assemplanner.errors import InputError

DIALECTS = ("neo4j", "kuzu")

# label -> ((property, kuzu type), ...); "key" is the primary key.
NODES: dict[str, tuple[tuple[str, str], ...]] = {
    "Product": (("key", "STRING"), ("id", "STRING"), ("kind", "STRING"), ("instruction", "STRING"),
                ("instructions", "INT64"), ("instructions_before", "INT64")),
    "Workstation": (("key", "STRING"), ("number", "INT64"), ("name", "STRING"), ("robot", "STRING"),
                    ("robot_model", "STRING"), ("instructions", "INT64"), ("instructions_before", "INT64")),
    "Subtask": (("key", "STRING"), ("id", "STRING"), ("seq", "INT64"), ("station", "INT64"), ("action", "STRING"),
                ("item", "STRING"), ("kind", "STRING"), ("step", "INT64"), ("op_type", "STRING"), ("operation", "STRING"),
                ("tool", "STRING"), ("reference", "STRING"), ("text", "STRING")),
    "Skill": (("key", "STRING"), ("name", "STRING"), ("label", "STRING"), ("family", "STRING")),
    "Rule": (("key", "STRING"), ("id", "STRING"), ("skill", "STRING"), ("condition", "STRING"), ("source", "STRING")),
    "Instruction": (("key", "STRING"), ("id", "STRING"), ("seq", "INT64"), ("station", "INT64"), ("subtask", "STRING"),
                    ("skill", "STRING"), ("phase", "STRING"), ("op", "STRING"), ("object", "STRING"),
                    ("position", "DOUBLE[]"), ("orientation", "DOUBLE[]"), ("params", "STRING"), ("sources", "STRING")),
}
# type -> ((from label, to label), ...)
RELS: dict[str, tuple[tuple[str, str], ...]] = {
    "HAS_STATION": (("Product", "Workstation"),),
    "HAS_SUBTASK": (("Workstation", "Subtask"),),
    "NEXT": (("Subtask", "Subtask"), ("Instruction", "Instruction")),
    "FIRST": (("Workstation", "Instruction"),),
    "HAS_INSTRUCTION": (("Subtask", "Instruction"),),
    "USES_SKILL": (("Subtask", "Skill"),),
    "MAPPED_BY": (("Subtask", "Rule"),),
    "YIELDS": (("Rule", "Skill"),),
}

_ESCAPES = {"\\": "\\\\", "'": "\\'", "\n": "\\n", "\r": "\\r", "\t": "\\t"}


def literal(value: Any) -> str:
    """A Cypher literal for a string, number, bool, None or a list of numbers."""
    if value is None:
        return "NULL"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if value != value or value in (float("inf"), float("-inf")):
            raise InputError(f"a number in the program is not finite: {value!r}")
        return repr(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(literal(float(v) if isinstance(v, int) and not isinstance(v, bool) else v) for v in value) + "]"
    text = str(value)
    out = []
    for ch in text:
        if ch in _ESCAPES:
            out.append(_ESCAPES[ch])
        elif ord(ch) < 0x20 or ord(ch) == 0x7F or 0xD800 <= ord(ch) <= 0xDFFF or ch in "\u2028\u2029\x85":
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    return "'" + "".join(out) + "'"


def _props(label: str, values: dict[str, Any]) -> str:
    return ", ".join(f"`{name}`: {literal(values.get(name))}" for name, _t in NODES[label] if values.get(name) is not None)


def _match_key(var: str, label: str, key: str) -> str:
    return f"({var}:{label} {{key: {literal(key)}}})"


def schema(dialect: str) -> list[str]:
    if dialect == "kuzu":
        out = [f"CREATE NODE TABLE IF NOT EXISTS {label}(" + ", ".join(f"`{n}` {t}" for n, t in props) + ", PRIMARY KEY (`key`));"
               for label, props in NODES.items()]
        out += [f"CREATE REL TABLE IF NOT EXISTS {rel}(" + ", ".join(f"FROM {a} TO {b}" for a, b in pairs) + ");"
                for rel, pairs in RELS.items()]
        return out
    return [f"CREATE CONSTRAINT {label.lower()}_key IF NOT EXISTS FOR (n:{label}) REQUIRE n.key IS UNIQUE;"
            for label in NODES]


def graph(program: dict[str, Any]) -> tuple[list[tuple[str, dict[str, Any]]], list[tuple[str, str, str, str, str]]]:
    """Nodes (label, properties) and relationships (type, from label, from key, to label, to key) of a program."""
    product = str(program["product"])

    def k(*parts: Any) -> str:
        return "/".join([product, *[str(p) for p in parts]])

    nodes: list[tuple[str, dict[str, Any]]] = []
    rels: list[tuple[str, str, str, str, str]] = []
    red = program.get("redundancy") or {}
    nodes.append(("Product", {"key": product, "id": product, "kind": program.get("product_kind"),
                              "instruction": program.get("instruction"), "instructions": red.get("after"),
                              "instructions_before": red.get("before")}))
    for rule in program.get("rules") or []:
        nodes.append(("Rule", {"key": rule["id"], "id": rule["id"], "skill": rule["skill"],
                               "condition": json.dumps(rule.get("match") or {}, ensure_ascii=False, sort_keys=True),
                               "source": rule.get("source")}))
    for name, skill in sorted((program.get("skills") or {}).items()):
        nodes.append(("Skill", {"key": name, "name": name, "label": skill.get("label"), "family": skill.get("family")}))
    for rule in program.get("rules") or []:
        rels.append(("YIELDS", "Rule", rule["id"], "Skill", rule["skill"]))
    for st in program["stations"]:
        red = st.get("redundancy") or {}
        nodes.append(("Workstation", {"key": k(f"W{st['index']}"), "number": st["index"], "name": st.get("workstation"),
                                      "robot": st.get("robot"), "robot_model": st.get("robot_model"),
                                      "instructions": len(st["instructions"]), "instructions_before": red.get("before")}))
        rels.append(("HAS_STATION", "Product", product, "Workstation", k(f"W{st['index']}")))
    prev_sub = None
    for seq, sub in enumerate(program["subtasks"], 1):
        key = k(sub["id"])
        nodes.append(("Subtask", {"key": key, "id": sub["id"], "seq": seq, "station": sub["station"], "action": sub["action"],
                                  "item": sub.get("item"), "kind": sub.get("kind"), "step": sub.get("step"),
                                  "op_type": sub.get("op_type"), "operation": sub.get("operation"), "tool": sub.get("tool"),
                                  "reference": sub.get("reference"), "text": sub.get("text")}))
        rels.append(("HAS_SUBTASK", "Workstation", k(f"W{sub['station']}"), "Subtask", key))
        rels.append(("USES_SKILL", "Subtask", key, "Skill", sub["skill"]))
        rels.append(("MAPPED_BY", "Subtask", key, "Rule", sub["rule"]))
        if prev_sub is not None:
            rels.append(("NEXT", "Subtask", prev_sub, "Subtask", key))
        prev_sub = key
    seq = 0
    for st in program["stations"]:
        prev = None
        for ins in st["instructions"]:
            seq += 1
            key = k(ins["id"])
            nodes.append(("Instruction", {
                "key": key, "id": ins["id"], "seq": seq, "station": st["index"], "subtask": ins["subtask"],
                "skill": ins["skill"], "phase": ins.get("phase"), "op": ins["op"], "object": ins.get("object"),
                "position": [float(x) for x in ins["target"]["position"]],
                "orientation": [float(x) for x in ins["target"]["orientation"]],
                "params": json.dumps(ins.get("params") or {}, ensure_ascii=False, sort_keys=True),
                "sources": json.dumps(ins.get("sources") or {}, ensure_ascii=False, sort_keys=True)}))
            rels.append(("HAS_INSTRUCTION", "Subtask", k(ins["subtask"]), "Instruction", key))
            if prev is None:
                rels.append(("FIRST", "Workstation", k(f"W{st['index']}"), "Instruction", key))
            else:
                rels.append(("NEXT", "Instruction", prev, "Instruction", key))
            prev = key
    return nodes, rels


def program_cypher(program: dict[str, Any], dialect: str = "neo4j", with_schema: bool = True,
                   skills: bool = True) -> str:
    """The program as a Cypher script (see the module docstring). `skills=False` leaves out the
    USES_SKILL relationships, for a graph the rules (`rules_cypher`) are to map."""
    if dialect not in DIALECTS:
        raise InputError(f"unknown Cypher dialect {dialect!r} (choose {' or '.join(DIALECTS)})", "--dialect")
    nodes, rels = graph(program)
    lines = [f"// AssemPlanner robot program of {_comment(program['product'])} as a graph ({dialect} dialect): "
             f"{len(nodes)} nodes, {len(rels) if skills else sum(r[0] != 'USES_SKILL' for r in rels)} relationships"]
    if with_schema:
        lines += schema(dialect)
    verb = "MERGE" if dialect == "neo4j" else "CREATE"
    for label, values in nodes:
        if dialect == "neo4j":
            rest = {n: v for n, v in values.items() if n != "key" and v is not None}
            sets = ", ".join(f"n.`{n}` = {literal(v)}" for n, v in rest.items() if n in dict(NODES[label]))
            lines.append(f"MERGE (n:{label} {{key: {literal(values['key'])}}})" + (f" SET {sets}" if sets else "") + ";")
        else:
            lines.append(f"CREATE (:{label} {{{_props(label, values)}}});")
    for rel, la, ka, lb, kb in rels:
        if rel == "USES_SKILL" and not skills:
            continue
        lines.append(f"MATCH {_match_key('a', la, ka)}, {_match_key('b', lb, kb)} {verb} (a)-[:{rel}]->(b);")
    return "\n".join(lines) + "\n"


def _comment(text: Any) -> str:
    return re.sub(r"[\x00-\x1f\x7f\u2028\u2029\x85]", " ", str(text))


def _regex(pattern: str) -> str:
    # Python's re.search → a whole-string match in Neo4j (Java) and Kùzu (RE2), case-insensitive.
    return literal(f"(?i).*(?:{pattern}).*")


def rules_cypher(rules, dialect: str = "neo4j") -> str:
    """The rule table (a RuleSet) as Cypher: per rule, in order, a statement that links each
    still-unmapped Subtask it matches to its Skill (MERGE'd) and records the rule (MAPPED_BY)."""
    if dialect not in DIALECTS:
        raise InputError(f"unknown Cypher dialect {dialect!r} (choose {' or '.join(DIALECTS)})", "--dialect")
    lines = [f"// AssemPlanner skill-mapping rules ({dialect} dialect), first match wins: run them in this order "
             "on a plan graph (skills export --format cypher) whose subtasks have no USES_SKILL yet"]
    if dialect == "kuzu":
        lines += [s for s in schema("kuzu") if " Skill(" in s or " Rule(" in s or "USES_SKILL" in s
                  or "MAPPED_BY" in s or "YIELDS" in s]
    for rule in rules.rules:
        skill = rules.skills[rule.skill]
        conds = []
        for key, want in rule.match.items():
            if key in ("operation", "tool"):
                conds.append(f"s.{key} =~ {_regex(want)}")
            elif isinstance(want, list):
                conds.append(f"s.{key} IN [{', '.join(literal(w) for w in want)}]")
            else:
                conds.append(f"s.{key} = {literal(want)}")
        conds.append("NOT EXISTS { MATCH (s)-[:USES_SKILL]->(:Skill) }")
        match_json = json.dumps(rule.match, ensure_ascii=False, sort_keys=True)
        lines.append(
            f"MATCH (s:Subtask) WHERE {' AND '.join(conds)} "
            f"MERGE (k:Skill {{key: {literal(skill.name)}}}) "
            + (f"ON CREATE SET k.name = {literal(skill.name)}, k.label = {literal(skill.label)}, k.family = {literal(skill.family)} ")
            + f"MERGE (r:Rule {{key: {literal(rule.id)}}}) "
            + f"ON CREATE SET r.id = {literal(rule.id)}, r.skill = {literal(rule.skill)}, r.condition = {literal(match_json)}, "
              f"r.source = {literal(rule.source)} "
            + "MERGE (s)-[:USES_SKILL]->(k) MERGE (s)-[:MAPPED_BY]->(r) MERGE (r)-[:YIELDS]->(k);")
    return "\n".join(lines) + "\n"


def statements(script: str) -> Iterable[str]:
    """The statements of a script this module wrote: one a line, comments left out."""
    for line in script.splitlines():
        line = line.strip()
        if line and not line.startswith("//"):
            yield line


def load_into_kuzu(script: str, connection: Any) -> int:
    """Run a kuzu-dialect script on an open `ladybug` / `kuzu` Connection; the statement count."""
    n = 0
    for stmt in statements(script):
        connection.execute(stmt)
        n += 1
    return n


def open_engine(path: Optional[str] = None):
    """An embedded Cypher engine: LadybugDB (the maintained fork of Kùzu), else Kùzu. (database, connection)."""
    try:
        import ladybug as engine  # noqa: F401
    except ImportError:
        try:
            import kuzu as engine  # type: ignore[no-redef]
        except ImportError:
            raise InputError("no embedded Cypher engine: install ladybug (pip install ladybug) or kuzu") from None
    db = engine.Database(path or ":memory:")
    return db, engine.Connection(db)
