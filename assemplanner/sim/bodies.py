"""The simple bodies that stand for parts, tools and the work piece in the replay.

The knowledge base names parts and tools but gives them no geometry, so the replay gives each
a box sized by its kind (the table below, documented in docs/replay.md). A part's name may
pick a finer row ("O-ring" is a flat ring-sized box, "valve body" a larger block); everything
else falls back to its kind's row. Every body is small enough for the Panda gripper (opening
8 cm) and light enough for its payload (3 kg).

Frame of a body: its reference point is the centre of its bottom face, the point the scene
calls "where an item rests" (a slot's position, `Box.top`). pybullet's base frame is the
box centre, so `centre = rest + (0, 0, height / 2)`.
"""

from __future__ import annotations

from dataclasses import dataclass

from assemplanner.scene.model import item_key


@dataclass(frozen=True)
class BodyKind:
    name: str
    size: tuple[float, float, float]  # full extents, metres
    mass: float  # kg
    color: tuple[float, float, float, float]

    @property
    def height(self) -> float:
        return self.size[2]


# kind -> body; the first matching keyword row wins for parts, else the kind's default row.
PART = BodyKind("part", (0.03, 0.03, 0.03), 0.05, (0.85, 0.55, 0.15, 1.0))
TOOL = BodyKind("tool", (0.03, 0.03, 0.06), 0.3, (0.2, 0.45, 0.85, 1.0))
WORKPIECE = BodyKind("workpiece", (0.10, 0.10, 0.02), 0.4, (0.55, 0.55, 0.6, 1.0))
PART_ROWS: tuple[tuple[str, BodyKind], ...] = (
    ("o ring", BodyKind("o-ring", (0.03, 0.03, 0.008), 0.005, (0.1, 0.1, 0.1, 1.0))),
    ("ring", BodyKind("ring", (0.03, 0.03, 0.008), 0.005, (0.1, 0.1, 0.1, 1.0))),
    ("spring", BodyKind("spring", (0.03, 0.03, 0.04), 0.03, (0.7, 0.7, 0.2, 1.0))),
    ("body", BodyKind("body", (0.04, 0.04, 0.04), 0.2, (0.6, 0.3, 0.2, 1.0))),
    ("bonnet", BodyKind("bonnet", (0.04, 0.04, 0.03), 0.15, (0.5, 0.35, 0.25, 1.0))),
    ("nut", BodyKind("nut", (0.02, 0.02, 0.012), 0.01, (0.75, 0.75, 0.75, 1.0))),
    ("stem", BodyKind("stem", (0.015, 0.015, 0.05), 0.03, (0.8, 0.8, 0.85, 1.0))),
)


def body_kind(kind: str, name: str = "") -> BodyKind:
    """The body for an item of `kind` ("part", "tool", "workpiece") with a readable `name`."""
    if kind == "tool":
        return TOOL
    if kind == "workpiece":
        return WORKPIECE
    key = item_key(name)
    for word, row in PART_ROWS:
        if word in key:
            return row
    return PART


def table() -> list[dict]:
    """The size table as data (for the report and docs)."""
    rows = [("part (default)", PART), ("tool", TOOL), ("workpiece", WORKPIECE)]
    rows += [(f"part named '*{w}*'", r) for w, r in PART_ROWS]
    return [{"kind": k, "size": list(r.size), "mass": r.mass} for k, r in rows]
