"""Reading the skills library's programs (`assemplanner-program/1`, docs/skills.md) for the replay.

The skills programs are symbolic about places: a target is a place of the scene graph (a shelf
slot's resting point, the top face of a workstation's tray, tool rack or fixture, raised by
the approach clearance), every part goes "to the tray", every tool "to the rack". The replay
grounds them in two steps:

- statically (here): the instructions of pick, place and transfer subtasks are the carrier's
  work, not the arm's (a shelf is 5 m from the line, the next fixture 1.6 m away: no arm
  reaches them); each place subtask becomes a carrier move to a free spot of its tray or rack;
- at run time (`runner.Replay._ground`): a target that is a station's place becomes the pose
  of the object the instruction names: the spot where that part or tool lies, raised by its
  grasp height; for a held part at the fixture, the top of the work piece's stack there,
  raised by how the part hangs below the TCP; the clearance (height above the place) is kept.
  A target that names no place is used as it is.
"""

from __future__ import annotations

from typing import Any

from assemplanner.errors import InputError
from assemplanner.scene.model import Scene
from assemplanner.sim.program import Carry, Program, parse_program

PROGRAM_FORMAT = "assemplanner-program/1"
CARRIER_ACTIONS = ("pick", "place", "transfer")


def is_skills_program(data: Any) -> bool:
    return isinstance(data, dict) and data.get("format") == PROGRAM_FORMAT


def from_skills_program(data: dict[str, Any], scene: Scene, source: str) -> Program:
    subtasks = data.get("subtasks")
    if not isinstance(subtasks, list):
        raise InputError("a skills program needs its 'subtasks' list (format assemplanner-program/1)", source)
    action = {str(s.get("id")): s.get("action") for s in subtasks if isinstance(s, dict)}
    program = parse_program(data, source)
    setup: list[Carry] = []
    for s in subtasks:
        if not isinstance(s, dict) or s.get("action") != "place":
            continue
        kind = s.get("kind") or "part"
        setup.append(Carry(id=str(s.get("id")), station=int(s["station"]), item=str(s.get("item")), kind=kind,
                           target="tool_rack" if kind == "tool" else "tray", subtask=str(s.get("id"))))
    carried = 0
    for st in program.stations:
        kept = []
        for ins in st.instructions:
            if action.get(str(ins.subtask)) in CARRIER_ACTIONS:
                carried += 1
                continue
            kept.append(ins)
        st.instructions = kept
    program.setup = setup
    program.grounding = True
    program.merge_steps = True
    program.home_tool = str(data.get("home_tool") or "gripper")
    loads = data.get("loads")
    del loads
    program.notes.append(f"{carried} instructions of pick, place and transfer subtasks ran as carrier moves "
                         f"({len(setup)} deliveries and the work piece's transfers)")
    return program
