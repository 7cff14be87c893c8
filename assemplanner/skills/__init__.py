"""Skill mapping: the low-level planner of the paper (§4.4).

A plan's subtasks become robot skills by rules kept as data (`rules`, `skill_rules.json`),
each skill its Start / Operation / End instructions with redundancy removed (`mapping`), its
parameters completed from the scene and the knowledge graph (`params`), one program per
workstation (`program`), and the whole as a Cypher script (`cypher`). Sits above `plan`,
`scene` and `knowledge`; never imports `sim`, `report` or `cli`.
"""

from __future__ import annotations

from assemplanner.skills.program import (  # noqa: F401  (the layer's API)
    PROGRAM_FORMAT,
    load_mapped,
    map_plan,
    map_plan_file,
    read_program,
    to_text,
)
from assemplanner.skills.rules import load_rules  # noqa: F401
