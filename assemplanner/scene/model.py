"""The scene model: the physical cell a plan runs in (paper §3.2, the scene graph of Fig. 2).

A scene holds rooms, shelves with slots, workstations (each a table with a fixture, a parts
tray, a tool rack and a robot arm) and stock: how many of which part or tool lie in which
slot. Everything physical has a position and a size so that the physics replay can build the
cell from it.

Frame: right-handed, metres, z up, origin on the floor at the start of the line; the line
runs along +x, the storage rooms lie at +y behind it. `position` is the centre of an
object's bounding box and `size` its full extents (x, y, z); a slot's `position` is the
point where a stored item rests (on the shelf board, centred in the slot). A workstation's
fixture, tray and tool rack are boxes on its table top; items are placed on their top face
(`Box.top`).

Items are named as the knowledge base writes them: a part by its part number ("p201"), a
tool by its name ("pressing tool"); `item_key` is the normalisation both sides use.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field
from typing import Any, Optional

from assemplanner.errors import InputError

Vec = tuple[float, float, float]
KINDS = ("part", "tool")


def item_key(name: str) -> str:
    """Case-, width- and separator-insensitive key for a part number or a tool name."""
    text = unicodedata.normalize("NFKC", name).casefold().strip()
    return re.sub(r"[\s_\-]+", " ", text)


def _vec(v: Any, what: str) -> Vec:
    if not isinstance(v, (list, tuple)) or len(v) != 3 or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v):
        raise InputError(f"{what} must be three numbers [x, y, z], got {v!r}")
    return (float(v[0]), float(v[1]), float(v[2]))


def _r(v: Vec) -> list[float]:
    return [round(x, 4) for x in v]


@dataclass
class Box:
    """A rigid box: centre and full extents, metres."""

    id: str
    name: str
    position: Vec
    size: Vec

    @property
    def top(self) -> Vec:
        """Centre of the top face: where an item placed on the box rests."""
        x, y, z = self.position
        return (x, y, round(z + self.size[2] / 2, 6))

    def to_dict(self) -> dict[str, Any]:
        return {"id": self.id, "name": self.name, "position": _r(self.position), "size": _r(self.size)}


@dataclass
class Room(Box):
    pass


@dataclass
class Shelf(Box):
    room: str = ""  # Room.id

    def to_dict(self) -> dict[str, Any]:
        return {**super().to_dict(), "room": self.room}


@dataclass
class Slot:
    id: str
    shelf: str  # Shelf.id
    level: int  # 1 = lowest board
    position: Vec  # where a stored item rests

    def to_dict(self) -> dict[str, Any]:
        return {"id": self.id, "shelf": self.shelf, "level": self.level, "position": _r(self.position)}


@dataclass
class Robot:
    id: str
    name: str
    model: str  # a URDF path inside pybullet_data, e.g. "franka_panda/panda.urdf"
    position: Vec  # base
    yaw: float = 0.0  # degrees about +z; 0 = the arm faces +x

    def to_dict(self) -> dict[str, Any]:
        return {"id": self.id, "name": self.name, "model": self.model, "position": _r(self.position), "yaw": self.yaw}


@dataclass
class Workstation(Box):
    index: int = 0  # 1-based position along the line
    fixture: Optional[Box] = None  # holds the work piece
    tray: Optional[Box] = None  # parts are placed here
    tool_rack: Optional[Box] = None  # tools are placed here
    robot: Optional[Robot] = None

    def to_dict(self) -> dict[str, Any]:
        d = {**super().to_dict(), "index": self.index}
        for key in ("fixture", "tray", "tool_rack", "robot"):
            value = getattr(self, key)
            d[key] = value.to_dict() if value is not None else None
        return d


@dataclass
class Stock:
    """`quantity` units of one item in one slot; None = the scene does not say how many."""

    item: str  # part number or tool name, as the knowledge base writes it
    kind: str  # part | tool
    slot: str  # Slot.id
    quantity: Optional[int] = None
    name: str = ""  # a readable name ("O-ring"), for parts


@dataclass
class Location:
    """Where one item is stored: the answer of `Scene.locate` and of `scene locate --json`."""

    item: str
    kind: str
    room: str  # room name
    shelf: str  # shelf name
    slot: str
    position: Vec
    quantity: Optional[int]

    def to_dict(self) -> dict[str, Any]:
        return {"item": self.item, "kind": self.kind, "room": self.room, "shelf": self.shelf, "slot": self.slot,
                "position": _r(self.position), "quantity": self.quantity}


@dataclass
class Scene:
    name: str
    title: str = ""
    source: str = ""
    rooms: list[Room] = field(default_factory=list)
    shelves: list[Shelf] = field(default_factory=list)
    slots: list[Slot] = field(default_factory=list)
    workstations: list[Workstation] = field(default_factory=list)
    stock: list[Stock] = field(default_factory=list)

    # ------------------------------------------------------------------ look-ups
    def room(self, room_id: str) -> Room:
        return next(r for r in self.rooms if r.id == room_id)

    def shelf(self, shelf_id: str) -> Shelf:
        return next(s for s in self.shelves if s.id == shelf_id)

    def slot(self, slot_id: str) -> Slot:
        return next(s for s in self.slots if s.id == slot_id)

    def workstation(self, index: int) -> Workstation:
        for w in self.workstations:
            if w.index == index:
                return w
        raise InputError(f"the scene {self.name} has no workstation {index} (it has {len(self.workstations)})")

    def locate(self, item: str, kind: Optional[str] = None) -> list[Location]:
        """Every slot that holds `item` (a part number or tool name), in slot order."""
        key = item_key(item)
        out = []
        for s in self.stock:
            if item_key(s.item) == key and (kind is None or s.kind == kind):
                slot = self.slot(s.slot)
                shelf = self.shelf(slot.shelf)
                out.append(Location(item=s.item, kind=s.kind, room=self.room(shelf.room).name, shelf=shelf.name,
                                    slot=slot.id, position=slot.position, quantity=s.quantity))
        return out

    def quantity(self, item: str, kind: Optional[str] = None) -> Optional[int]:
        """Units of `item` in the scene: 0 when absent, None when a slot holds it in an unknown number."""
        found = self.locate(item, kind)
        if any(loc.quantity is None for loc in found):
            return None
        return sum(loc.quantity or 0 for loc in found)

    def items(self, kind: Optional[str] = None) -> list[str]:
        seen: dict[str, str] = {}
        for s in self.stock:
            if kind is None or s.kind == kind:
                seen.setdefault(item_key(s.item), s.item)
        return list(seen.values())

    # ------------------------------------------------------------------ checks and JSON
    def check(self) -> None:
        """Raise InputError for a scene that references what it does not define."""
        where = self.source or None
        ids = [x.id for x in (*self.rooms, *self.shelves, *self.slots, *self.workstations)]
        dup = next((i for i in ids if ids.count(i) > 1), None)
        if dup:
            raise InputError(f"the scene defines {dup!r} twice", where)
        rooms = {r.id for r in self.rooms}
        shelves = {s.id for s in self.shelves}
        slots = {s.id for s in self.slots}
        for s in self.shelves:
            if s.room not in rooms:
                raise InputError(f"shelf {s.name!r} is in room {s.room!r}, which the scene does not define", where)
        for s in self.slots:
            if s.shelf not in shelves:
                raise InputError(f"slot {s.id!r} is on shelf {s.shelf!r}, which the scene does not define", where)
        indices = sorted(w.index for w in self.workstations)
        if indices != list(range(1, len(indices) + 1)):
            raise InputError(f"workstations must be numbered 1..{len(indices)}, got {indices}", where)
        for st in self.stock:
            if st.kind not in KINDS:
                raise InputError(f"stock of {st.item!r} has kind {st.kind!r} (expected part or tool)", where)
            if st.slot not in slots:
                raise InputError(f"stock of {st.item!r} lies in slot {st.slot!r}, which the scene does not define", where)
            if st.quantity is not None and st.quantity < 0:
                raise InputError(f"stock of {st.item!r} has a negative quantity", where)
        for box in (*self.rooms, *self.shelves, *self.workstations):
            if min(box.size) <= 0:
                raise InputError(f"{box.name!r} has a size that is not positive: {list(box.size)}", where)

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "title": self.title,
            "source": self.source,
            "frame": "right-handed, metres, z up; position = bounding-box centre, size = full extents",
            "rooms": [r.to_dict() for r in self.rooms],
            "shelves": [s.to_dict() for s in self.shelves],
            "slots": [s.to_dict() for s in self.slots],
            "workstations": [w.to_dict() for w in self.workstations],
            "stock": [{"item": s.item, "kind": s.kind, "slot": s.slot, "quantity": s.quantity, "name": s.name}
                      for s in self.stock],
        }
