"""Laying out a storage cell deterministically: `scene generate` and the shipped valve cell.

The layout follows the paper's scene (§4.3, its released scene graph): tool-storage rooms and
parts-storage rooms behind a straight line of workstations, shelves in the rooms, items on
the shelves. Unlike the paper's graph every room has its own name, and every object has a
position and a size (frame: see assemplanner.scene.model).

Geometry (metres): workstation k stands at x = 1.0 + 1.6 (k - 1) on y = 0, a 1.2 x 0.8 x 0.75
table with a fixture at its centre-back, a parts tray to the right, a tool rack to the left
and a robot arm at the front edge facing +y. Storage rooms are 2.8 x 2.5 x 3.0 at y = 4; each
holds up to two shelves (1.0 x 0.4 x 1.8) against its back wall; a shelf has three boards and
four slots per board. Tools fill the tool shelves and parts the part shelves in the order
given, one item per slot.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

from assemplanner.errors import InputError
from assemplanner.scene.model import Box, Robot, Room, Scene, Shelf, Slot, Stock, Workstation

TABLE = (1.2, 0.8, 0.75)
PITCH = 1.6
ROOM = (2.8, 2.5, 3.0)
ROOM_Y = 4.0
SHELF = (1.0, 0.4, 1.8)
BOARDS = (0.35, 0.85, 1.35)  # board-top heights
SLOT_X = (-0.36, -0.12, 0.12, 0.36)
SHELVES_PER_ROOM = 2
SHELF_PITCH = 1.2  # centre-to-centre distance of shelves side by side in a room
ROOM_GAP = 0.2  # between neighbouring rooms
SLOT_SPAN = 0.96  # the part of a shelf board's width that slots use
ROBOT_MODEL = "franka_panda/panda.urdf"
MAX_STATIONS = 100


@dataclass
class Item:
    item: str  # part number or tool name
    kind: str  # part | tool
    quantity: Optional[int]
    name: str = ""


def workstation(index: int) -> Workstation:
    x = round(1.0 + PITCH * (index - 1), 4)
    top = TABLE[2]
    w = f"ws{index}"
    return Workstation(
        id=w, name=f"Workstation {index}", index=index, position=(x, 0.0, top / 2), size=TABLE,
        fixture=Box(f"{w}-fixture", f"Workstation {index} fixture", (x, 0.15, top + 0.04), (0.16, 0.16, 0.08)),
        tray=Box(f"{w}-tray", f"Workstation {index} parts tray", (round(x + 0.32, 4), 0.2, top + 0.015), (0.3, 0.2, 0.03)),
        tool_rack=Box(f"{w}-rack", f"Workstation {index} tool rack", (round(x - 0.32, 4), 0.22, top + 0.03), (0.3, 0.12, 0.06)),
        robot=Robot(f"{w}-robot", f"Robot {index}", ROBOT_MODEL, (x, -0.25, top), yaw=90.0),
    )


def room_box(room_id: str, name: str, left: float, n_shelves: int = SHELVES_PER_ROOM) -> Room:
    """A storage room whose -x wall stands at x = `left`; wide enough for `n_shelves` side by side."""
    width = max(ROOM[0], round(SHELF_PITCH * n_shelves + 0.4, 4))
    return Room(room_id, name, (round(left + width / 2, 4), ROOM_Y, ROOM[2] / 2), (width, ROOM[1], ROOM[2]))


def next_room_left(room: Room) -> float:
    """Where the next room's -x wall stands."""
    return round(room.position[0] + room.size[0] / 2 + ROOM_GAP, 4)


def shelf_box(room: Room, j: int, n_shelves: int, shelf_id: str, name: str) -> Shelf:
    """Shelf `j` (0-based) of `n_shelves` standing side by side against the room's back (+y) wall."""
    rx, ry = room.position[0], room.position[1]
    sx = round(rx + SHELF_PITCH * (j - (n_shelves - 1) / 2), 4)
    sy = round(ry + room.size[1] / 2 - SHELF[1] / 2 - 0.05, 4)
    return Shelf(shelf_id, name, (sx, sy, SHELF[2] / 2), SHELF, room=room.id)


def slot_positions(shelf: Shelf, count: int) -> list[tuple[int, tuple[float, float, float]]]:
    """(level, resting point) of `count` slots filled board by board, left to right.

    Four slots per board (`SLOT_X`) while three boards hold the items; a fuller shelf gets
    more, narrower slots per board.
    """
    cols = max(len(SLOT_X), -(-count // len(BOARDS)))
    step = SLOT_SPAN / cols
    offsets = [round(-SLOT_SPAN / 2 + step * (c + 0.5), 4) for c in range(cols)]
    sx, sy = shelf.position[0], shelf.position[1]
    out = []
    for n in range(count):
        level, col = divmod(n, cols)
        out.append((level + 1, (round(sx + offsets[col], 4), sy, BOARDS[level])))
    return out


def lay_out(name: str, title: str, stations: int, items: Sequence[Item], *,
            tool_rooms: int = 1, part_rooms: int = 1, shelves: Optional[Sequence[int]] = None) -> Scene:
    """A scene with `stations` workstations and storage that holds `items`.

    Rooms and shelves are added as the items need them; `tool_rooms` / `part_rooms` are the
    minimum numbers of rooms of each kind and `shelves` (optional) the shelves per room in
    order (tool rooms first), as in the paper's layout of 1, 1, 1, 2.
    """
    if not 1 <= stations <= MAX_STATIONS:
        raise InputError(f"a scene has 1 to {MAX_STATIONS} workstations, got {stations}", "--stations")
    scene = Scene(name=name, title=title)
    scene.workstations = [workstation(k) for k in range(1, stations + 1)]
    per_shelf = len(BOARDS) * len(SLOT_X)
    plan: list[tuple[str, list[Item]]] = []
    for kind, minimum in (("tool", tool_rooms), ("part", part_rooms)):
        mine = [i for i in items if i.kind == kind]
        plan.append((kind, mine))
    shelf_counts = list(shelves or [])
    room_no = {"tool": 0, "part": 0}
    left = round(1.5 - ROOM[0] / 2, 4)
    for kind, mine in plan:
        minimum = tool_rooms if kind == "tool" else part_rooms
        need_shelves = max(1, -(-len(mine) // per_shelf))
        rooms_here: list[int] = []
        while len(rooms_here) < minimum or sum(rooms_here) < need_shelves:
            wanted = shelf_counts.pop(0) if shelf_counts else SHELVES_PER_ROOM
            rooms_here.append(max(1, min(SHELVES_PER_ROOM, wanted)))
        # Spread the items evenly over the shelves (as the paper's rooms share their tools).
        total_shelves = sum(rooms_here)
        chunks = [mine[k::total_shelves] for k in range(total_shelves)] if mine else [[] for _ in range(total_shelves)]
        chunks = [sorted(c, key=mine.index) for c in chunks]
        k_shelf = 0
        for n_shelves in rooms_here:
            room_no[kind] += 1
            label = "Tool Storage" if kind == "tool" else "Parts Storage"
            room = room_box(f"{kind}-room-{room_no[kind]}", f"{label} {room_no[kind]}", left)
            left = next_room_left(room)
            scene.rooms.append(room)
            for j in range(n_shelves):
                shelf = shelf_box(room, j, n_shelves, f"shelf-{len(scene.shelves) + 1}", f"Shelf {len(scene.shelves) + 1}")
                scene.shelves.append(shelf)
                chunk = chunks[k_shelf] if k_shelf < len(chunks) else []
                k_shelf += 1
                for n, (item, (level, position)) in enumerate(zip(chunk, slot_positions(shelf, len(chunk)))):
                    slot = Slot(f"{shelf.id}-slot-{n + 1}", shelf.id, level, position)
                    scene.slots.append(slot)
                    scene.stock.append(Stock(item=item.item, kind=item.kind, slot=slot.id, quantity=item.quantity,
                                             name=item.name))
    scene.check()
    return scene
