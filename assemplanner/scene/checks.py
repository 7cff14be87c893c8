"""A scene's own consistency beyond its references (`Scene.check`): what `scene validate` reports.

Errors make a scene unusable for planning or replay: two rooms with one name (a location
would name two places), two shelves with one name in a room, a slot outside its shelf, a
shelf outside its room, workstations that overlap each other or a room. Warnings are what a
plan can live with but a person should see: a workstation without a tray, tool rack,
fixture or robot, two items in one slot, stock of zero units, quantities the scene does not
know.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from assemplanner.scene.model import Box, Scene, item_key

TOLERANCE = 1e-6


@dataclass
class Finding:
    level: str  # error | warning
    message: str

    def to_dict(self) -> dict[str, Any]:
        return {"level": self.level, "message": self.message}


def _inside(point: tuple[float, float, float], box: Box) -> bool:
    return all(abs(p - c) <= s / 2 + TOLERANCE for p, c, s in zip(point, box.position, box.size))


def _box_inside(inner: Box, outer: Box) -> bool:
    return all(abs(ci - co) + si / 2 <= so / 2 + TOLERANCE
               for ci, co, si, so in zip(inner.position, outer.position, inner.size, outer.size))


def _overlap(a: Box, b: Box) -> bool:
    return all(abs(ca - cb) < (sa + sb) / 2 - TOLERANCE for ca, cb, sa, sb in zip(a.position, b.position, a.size, b.size))


def consistency(scene: Scene) -> list[Finding]:
    out: list[Finding] = []
    err = lambda m: out.append(Finding("error", m))  # noqa: E731
    warn = lambda m: out.append(Finding("warning", m))  # noqa: E731

    names: dict[str, str] = {}
    for r in scene.rooms:
        key = item_key(r.name)
        if key in names:
            err(f"rooms {names[key]} and {r.id} are both named {r.name!r}: a location would name two rooms")
        names.setdefault(key, r.id)
    per_room: dict[tuple[str, str], str] = {}
    for s in scene.shelves:
        key = (s.room, item_key(s.name))
        if key in per_room:
            err(f"shelves {per_room[key]} and {s.id} in room {scene.room(s.room).name!r} are both named {s.name!r}")
        per_room.setdefault(key, s.id)
        if not _box_inside(s, scene.room(s.room)):
            err(f"shelf {s.name!r} ({s.id}) does not fit inside its room {scene.room(s.room).name!r}")
    for slot in scene.slots:
        shelf = scene.shelf(slot.shelf)
        if not _inside(slot.position, shelf):
            err(f"slot {slot.id} rests at {list(slot.position)}, outside its shelf {shelf.name!r}")
    for k, a in enumerate(scene.workstations):
        for b in scene.workstations[k + 1:]:
            if _overlap(a, b):
                err(f"{a.name!r} and {b.name!r} overlap")
        for r in scene.rooms:
            if _overlap(a, r):
                err(f"{a.name!r} stands inside room {r.name!r}")
        for key, what in (("fixture", "fixture"), ("tray", "parts tray"), ("tool_rack", "tool rack"), ("robot", "robot")):
            if getattr(a, key) is None:
                warn(f"{a.name!r} has no {what}")
    held: dict[str, list[str]] = {}
    for st in scene.stock:
        held.setdefault(st.slot, []).append(st.item)
        if st.quantity == 0:
            warn(f"slot {st.slot} holds 0 units of {st.kind} {st.item}")
    for slot, items in held.items():
        if len(items) > 1:
            warn(f"slot {slot} holds {len(items)} items ({', '.join(items)})")
    unknown = [st.item for st in scene.stock if st.quantity is None]
    if unknown:
        warn(f"the scene does not say how many it holds of {len(unknown)} item(s): {', '.join(unknown[:8])}"
             + (" ..." if len(unknown) > 8 else ""))
    return out
