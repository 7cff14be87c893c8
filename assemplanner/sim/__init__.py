"""Physical validation: the robot programs replayed in pybullet, with a verdict per instruction (issue 11).

The paper validates its plans on a physical line (§4.4, Fig. 7); we validate them in a physics
simulation anyone can run offline. `cell` builds the scene graph in pybullet, `arm` is the
controller (IK, checked joint paths, grasps), `runner` executes programs and checks them,
`checks` holds the tolerances and the report, `program` reads the program JSON of issue 10,
`direct` reads a plan's subtasks as programs when no skills mapping is at hand, `render` draws
frames. pybullet is imported only inside functions.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Optional

from assemplanner.errors import InputError
from assemplanner.sim.checks import Report
from assemplanner.sim.program import Program, parse_program, read_program_file
from assemplanner.sim.runner import Options, Replay

__all__ = ["Options", "Program", "Report", "load_input", "replay", "replay_file"]


def is_plan(data: Any) -> bool:
    return isinstance(data, dict) and (str(data.get("format", "")).startswith("assemplanner-plan") or
                                       ("subtasks" in data and "steps" in data))


def program_for_plan(plan: dict[str, Any], scene, source: str, mapping: str = "skills") -> tuple[Program, str]:
    """Programs for a plan: mapped by the skills library (issue 10), or by the replay's direct reading."""
    if mapping == "direct":
        from assemplanner.sim.direct import program_from_plan

        return program_from_plan(plan, scene, source), "direct"
    from assemplanner.sim.ground import from_skills_program
    from assemplanner.skills.program import map_plan, rules_for

    return from_skills_program(map_plan(plan, scene, rules_for(plan), where=source), scene, source), "skills"


def load_input(path: Path, scene, mapping: str = "skills") -> tuple[Program, str, str, dict[int, float]]:
    """(program, input kind, mapping, planned loads) for a PROGRAM.json or a PLAN.json."""
    data = read_program_file(path)
    if is_plan(data):
        from assemplanner.plan.schema import validate_plan

        validate_plan(data, str(path))
        if data.get("status") == "blocked":
            raise InputError("the plan is blocked (see its 'missing' and 'conflicts'); nothing to replay", str(path))
        program, mapping = program_for_plan(data, scene, str(path), mapping)
        loads = {int(s["index"]): float(s["load"]) for s in data.get("stations") or []
                 if isinstance(s, dict) and isinstance(s.get("load"), (int, float))}
        return program, "plan", mapping, loads
    from assemplanner.sim.ground import from_skills_program, is_skills_program

    if is_skills_program(data):
        return from_skills_program(data, scene, str(path)), "program", "", _plan_loads(data)
    return parse_program(data, str(path)), "program", "", {}


def _plan_loads(program: dict[str, Any]) -> dict[int, float]:
    """Planned loads for a skills program: from the plan it names, when that file is here."""
    import json

    plan = program.get("plan")
    if not plan or not Path(str(plan)).is_file():
        return {}
    try:
        data = json.loads(Path(str(plan)).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return {int(s["index"]): float(s["load"]) for s in data.get("stations") or []
            if isinstance(s, dict) and isinstance(s.get("load"), (int, float))}


def replay(program: Program, scene, options: Optional[Options] = None, **kw) -> Report:
    return Replay(scene, program, options, **kw).run()


def replay_file(path: Path, scene=None, options: Optional[Options] = None, mapping: str = "skills") -> Report:
    """Replay a PROGRAM.json or PLAN.json in `scene` (default: the plan's scene, else the packaged cell)."""
    from assemplanner.scene import load_scene

    data = read_program_file(path)
    if scene is None:
        src = (data.get("scene") or {}).get("source") if isinstance(data, dict) and isinstance(data.get("scene"), dict) else None
        scene = load_scene(Path(src)) if src and Path(src).is_file() else load_scene()
        named = (data.get("scene") or {}).get("name") if isinstance(data.get("scene"), dict) else None
        if named and named != scene.name:
            raise InputError(f"{path.name} ran in the scene {named!r}, whose file {src!r} is not here; pass it with "
                             "--scene", "--scene")
    program, kind, mapping, loads = load_input(path, scene, mapping)
    return Replay(scene, program, options, loads=loads, input_kind=kind, mapping=mapping).run()
