"""Importing the paper's scene layout (its React/scene_graph.json) into a scene.

The paper's released scene graph (§4.3) is a JSON node-link graph: `nodes` with an id, a
type (Room, shelves, Tool, Part) and a name, and `edges` "X located_in Y" (a shelf in a room,
an item on a shelf and, again, in its room) plus "X is room" (a room is a room). It has no
positions, quantities or workstations, two rooms share each name, and its items are named
by kind ("O-ring", "Press Tool"), not by part number.

The import keeps the paper's structure (which item lies on which shelf in which room) and
adds what it lacks from `layout`'s geometry: positions and sizes for rooms, shelves and
slots, and `stations` workstations in a row. Quantities stay unknown (None). Room names
that repeat get a number ("Tool Storage 1", "Tool Storage 2"), so that a location names one
room.

Names are mapped to the knowledge base's items through a catalogue the caller passes in
(`CatalogueEntry`: item, kind, name; this layer does not read the knowledge base): first by
normalised name (case, width, separators and a final plural "s" ignored), then by the
synonyms kept as data (`synonyms.json` beside this module, extendable). A name that matches
one KB item is mapped; one that matches several (the paper's "O-ring" is a dozen part
numbers) is reported as ambiguous with its candidates; one that matches none is reported as
unmapped with the nearest catalogue names as hints. Nothing is guessed: only mapped items
are stocked in the scene.
"""

from __future__ import annotations

import difflib
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Optional, Sequence

from assemplanner.errors import InputError
from assemplanner.scene import layout
from assemplanner.scene.model import KINDS, Scene, Slot, Stock, item_key

SYNONYMS_FILE = Path(__file__).with_name("synonyms.json")
# A knowledge-base folder's own additions live beside its scenes (DIR/scenes/), where neither
# the store's first-read seeding nor `kb ingest DIR` takes them for process documents.
KB_SYNONYMS = "scenes/synonyms.json"
DEFAULT_STATIONS = 5  # the paper's valve line

_TYPES = {"room": "room", "rooms": "room", "shelf": "shelf", "shelves": "shelf", "tool": "tool", "tools": "tool",
          "part": "part", "parts": "part"}


@dataclass(frozen=True)
class CatalogueEntry:
    """One name under which the knowledge base knows an item: a part number with a part name, or a tool."""

    item: str  # part number or tool name, as the knowledge base writes it
    kind: str  # part | tool
    name: str  # a part's name as a document writes it; a tool's name
    products: tuple[str, ...] = ()  # products that use it (for the report)


def name_key(name: str) -> str:
    """`item_key`, and a final plural "s" dropped ("Set Screws" = "set screw"; "press" stays)."""
    key = item_key(name)
    return re.sub(r"(?<=[^\ss])s$", "", key) if len(key) > 3 else key


# ---------------------------------------------------------------------------- synonyms


def load_synonyms(extra: Iterable[Path] = ()) -> dict[str, dict[str, list[str]]]:
    """kind -> normalised scene name -> KB names: the packaged table, then each extra file in order."""
    table: dict[str, dict[str, list[str]]] = {k: {} for k in KINDS}
    for path in (SYNONYMS_FILE, *extra):
        path = Path(path)
        try:
            text = path.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise InputError("no such synonyms file", str(path)) from None
        except (OSError, UnicodeDecodeError) as exc:
            raise InputError(f"cannot read the synonyms file ({exc})", str(path)) from None
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise InputError(f"not valid JSON: {exc.msg}", f"{path}:{exc.lineno}") from None
        if not isinstance(data, dict):
            raise InputError('a synonyms file is an object {"tool": {...}, "part": {...}}', str(path))
        for kind, entries in data.items():
            if kind.startswith("_"):
                continue
            if kind not in KINDS or not isinstance(entries, dict):
                raise InputError(f"synonyms: {kind!r} must be \"tool\" or \"part\", mapping names to lists of names", str(path))
            for name, targets in entries.items():
                if isinstance(targets, str):
                    targets = [targets]
                if not isinstance(targets, list) or not all(isinstance(t, str) and t.strip() for t in targets):
                    raise InputError(f"synonyms: {kind} {name!r} must map to a list of names", str(path))
                mine = table[kind].setdefault(name_key(name), [])
                mine.extend(t for t in targets if t not in mine)
    return table


# ---------------------------------------------------------------------------- name mapping


@dataclass
class Match:
    status: str  # mapped | ambiguous | unmapped
    items: list[str] = field(default_factory=list)  # mapped: one; ambiguous: the candidates
    by: str = ""  # name | part number | synonym
    near: list[str] = field(default_factory=list)  # unmapped: the nearest catalogue names (hints, not used)


class Mapper:
    """Maps names to catalogue items: exact normalised name, then synonyms; never a guess."""

    def __init__(self, catalogue: Sequence[CatalogueEntry], synonyms: Optional[dict[str, dict[str, list[str]]]] = None):
        self.catalogue = list(catalogue)
        self.synonyms = synonyms if synonyms is not None else load_synonyms()
        self.by_name: dict[tuple[str, str], list[str]] = {}
        self.by_item: dict[tuple[str, str], str] = {}
        self.products: dict[tuple[str, str], list[str]] = {}
        self.names: dict[tuple[str, str], list[str]] = {}
        for e in self.catalogue:
            if e.kind not in KINDS:
                raise InputError(f"catalogue entry {e.item!r} has kind {e.kind!r} (expected part or tool)")
            ik = (e.kind, item_key(e.item))
            self.by_item.setdefault(ik, e.item)
            for key in {name_key(e.name), name_key(e.item)}:
                items = self.by_name.setdefault((e.kind, key), [])
                if e.item not in items:
                    items.append(e.item)
            prods = self.products.setdefault(ik, [])
            prods.extend(p for p in e.products if p not in prods)
            names = self.names.setdefault(ik, [])
            if e.name not in names:
                names.append(e.name)

    def _lookup(self, kind: str, name: str) -> list[str]:
        return list(self.by_name.get((kind, name_key(name)), []))

    def match(self, name: str, kind: str) -> Match:
        found = self._lookup(kind, name)
        by = "name"
        if not found:
            exact = self.by_item.get((kind, item_key(name)))
            if exact:
                found, by = [exact], "part number" if kind == "part" else "name"
        if not found:
            for target in self.synonyms.get(kind, {}).get(name_key(name), []):
                found += [i for i in self._lookup(kind, target) if i not in found]
            by = "synonym"
        if len(found) == 1:
            return Match("mapped", found, by)
        if found:
            return Match("ambiguous", sorted(found, key=_natural), by)
        pool = sorted({e.name for e in self.catalogue if e.kind == kind})
        keys = {name_key(n): n for n in pool}
        near = [keys[k] for k in difflib.get_close_matches(name_key(name), list(keys), n=3, cutoff=0.6)]
        # A name that is a word of catalogue names ("Spring" in "pressure spring") is a hint too.
        words = set(name_key(name).split())
        near += [n for n in pool if words and words <= set(name_key(n).split()) and n not in near][: max(0, 5 - len(near))]
        return Match("unmapped", [], "", near)

    def describe(self, kind: str, item: str) -> dict[str, Any]:
        ik = (kind, item_key(item))
        return {"item": item, "names": self.names.get(ik, []), "products": self.products.get(ik, [])}


# ---------------------------------------------------------------------------- the paper's JSON


@dataclass
class ImportReport:
    source: str
    scene: str
    stations: int
    mapped: list[dict[str, Any]] = field(default_factory=list)
    ambiguous: list[dict[str, Any]] = field(default_factory=list)
    unmapped: list[dict[str, Any]] = field(default_factory=list)
    renamed: list[dict[str, Any]] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {"source": self.source, "scene": self.scene, "stations": self.stations,
                "counts": {"mapped": len(self.mapped), "ambiguous": len(self.ambiguous), "unmapped": len(self.unmapped)},
                "mapped": self.mapped, "ambiguous": self.ambiguous, "unmapped": self.unmapped,
                "renamed": self.renamed, "notes": self.notes}


def read_json(path: Path) -> Any:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise InputError("no such scene layout file", str(path)) from None
    except IsADirectoryError:
        raise InputError("is a folder, expected a JSON file", str(path)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read the scene layout ({exc})", str(path)) from None
    if not text.strip():
        raise InputError("the scene layout file is empty", str(path))
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"not valid JSON: {exc.msg}", f"{path}:{exc.lineno}") from None


def import_layout(data: Any, catalogue: Sequence[CatalogueEntry], *, where: str = "scene layout",
                  name: str = "imported", title: str = "", stations: int = DEFAULT_STATIONS,
                  synonyms: Optional[dict[str, dict[str, list[str]]]] = None) -> tuple[Scene, ImportReport]:
    """The scene the paper's node-link JSON describes, and the report of how its names mapped."""
    nodes, edges = _nodes_and_edges(data, where)
    mapper = Mapper(catalogue, synonyms)
    report = ImportReport(source=where, scene=name, stations=stations)

    by_id: dict[str, dict[str, Any]] = {}
    for k, node in enumerate(nodes):
        if not isinstance(node, dict) or not isinstance(node.get("id"), (str, int)) or isinstance(node.get("id"), bool):
            raise InputError(f"nodes[{k}] must be an object with an \"id\"", where)
        nid = str(node["id"])
        if nid in by_id:
            raise InputError(f"nodes[{k}]: the id {nid!r} is used twice", where)
        kind = _TYPES.get(str(node.get("type", "")).strip().casefold())
        label = node.get("name", nid)
        if not isinstance(label, (str, int)) or not str(label).strip():
            raise InputError(f"nodes[{k}] ({nid}): \"name\" must be a non-empty string", where)
        by_id[nid] = {"id": nid, "kind": kind, "name": str(label).strip(), "type": node.get("type"), "k": k}
        if kind is None:
            report.notes.append(f"node {nid} has type {node.get('type')!r}, which a scene does not hold; ignored")

    located: dict[str, list[str]] = {}
    categories: set[str] = set()
    for k, edge in enumerate(edges):
        if not isinstance(edge, dict):
            raise InputError(f"edges[{k}] must be an object with source, target and relation", where)
        src, dst, rel = (str(edge.get(x, "")) for x in ("source", "target", "relation"))
        for end in (src, dst):
            if end not in by_id:
                raise InputError(f"edges[{k}] names the node {end!r}, which the nodes do not define", where)
        rel = rel.strip().casefold().replace(" ", "_")
        if rel == "is":
            categories.add(dst)  # "room1 is room": `room` is the category, not a place
        elif rel == "located_in":
            located.setdefault(src, []).append(dst)
        else:
            report.notes.append(f"edges[{k}]: relation {edge.get('relation')!r} ignored (a scene reads located_in and is)")

    rooms = [n for n in by_id.values() if n["kind"] == "room" and n["id"] not in categories]
    for c in sorted(categories, key=lambda c: by_id[c]["k"]):
        report.notes.append(f"node {c} ({by_id[c]['name']!r}) is a category (the target of \"is\" edges), not a place")
    room_ids = {r["id"] for r in rooms}
    shelves = [n for n in by_id.values() if n["kind"] == "shelf"]
    shelf_room: dict[str, str] = {}
    for s in shelves:
        inside = [t for t in located.get(s["id"], []) if t in room_ids]
        if not inside:
            report.notes.append(f"shelf {s['id']} ({s['name']!r}) is in no room; it and what it holds are left out")
            continue
        if len(set(inside)) > 1:
            raise InputError(f"shelf {s['id']} is located in several rooms ({', '.join(sorted(set(inside)))})", where)
        shelf_room[s["id"]] = inside[0]

    # Names: a repeated room name is numbered in file order ("Tool Storage 1", "Tool Storage 2").
    counts: dict[str, int] = {}
    for r in rooms:
        counts[item_key(r["name"])] = counts.get(item_key(r["name"]), 0) + 1
    seen: dict[str, int] = {}
    for r in rooms:
        key = item_key(r["name"])
        if counts[key] > 1:
            seen[key] = seen.get(key, 0) + 1
            new = f"{r['name']} {seen[key]}"
            report.renamed.append({"node": r["id"], "name": r["name"], "as": new})
            r["name"] = new

    if not 0 <= stations <= layout.MAX_STATIONS:
        raise InputError(f"a scene has 0 to {layout.MAX_STATIONS} workstations, got {stations}", "--stations")
    scene = Scene(name=name, title=title or f"Imported from {Path(where).name}: {stations} workstations")
    scene.workstations = [layout.workstation(k) for k in range(1, stations + 1)]

    items = [n for n in by_id.values() if n["kind"] in KINDS]
    on_shelf: dict[str, list[dict[str, Any]]] = {}
    for it in items:
        targets = located.get(it["id"], [])
        its_shelves = [t for t in dict.fromkeys(targets) if t in shelf_room]
        its_rooms = [t for t in dict.fromkeys(targets) if t in room_ids]
        if not its_shelves:
            where_ = f"in room {by_id[its_rooms[0]]['name']!r} but on no shelf" if its_rooms else "in no room and on no shelf"
            report.notes.append(f"{it['kind']} {it['id']} ({it['name']!r}) is {where_}; not stocked")
            it["unplaced"] = True
        for r in its_rooms:
            if all(shelf_room[s] != r for s in its_shelves) and its_shelves:
                report.notes.append(f"{it['kind']} {it['id']} ({it['name']!r}) is said to be in room {by_id[r]['name']!r} "
                                    f"but lies on a shelf of another room; the shelf wins")
        for s in its_shelves:
            on_shelf.setdefault(s, []).append(it)

    left = round(1.5 - layout.ROOM[0] / 2, 4)
    slot_of: dict[tuple[str, str], Slot] = {}
    for r in rooms:
        mine = [s for s in shelves if shelf_room.get(s["id"]) == r["id"]]
        room = layout.room_box(_safe_id(r["id"]), r["name"], left, max(1, len(mine)))
        left = layout.next_room_left(room)
        scene.rooms.append(room)
        for j, s in enumerate(mine):
            shelf = layout.shelf_box(room, j, len(mine), _safe_id(s["id"]), s["name"])
            scene.shelves.append(shelf)
            held = on_shelf.get(s["id"], [])
            for n, (it, (level, position)) in enumerate(zip(held, layout.slot_positions(shelf, len(held))), start=1):
                slot = Slot(f"{shelf.id}-slot-{n}", shelf.id, level, position)
                scene.slots.append(slot)
                slot_of[(it["id"], s["id"])] = slot
    # Rooms' labels must name one room each, also after numbering ("Shelf 1" twice is fine: shelves are per room).
    names = [item_key(r.name) for r in scene.rooms]
    dup = next((r.name for r in scene.rooms if names.count(item_key(r.name)) > 1), None)
    if dup:
        raise InputError(f"two rooms are named {dup!r} even after numbering repeated names; rename one", where)

    for it in items:
        placed = [(sid, slot) for (iid, sid), slot in slot_of.items() if iid == it["id"]]
        m = mapper.match(it["name"], it["kind"])
        where_ = [{"room": scene.room(scene.shelf(slot.shelf).room).name, "shelf": scene.shelf(slot.shelf).name,
                   "slot": slot.id} for _sid, slot in placed]
        entry: dict[str, Any] = {"node": it["id"], "name": it["name"], "kind": it["kind"], "locations": where_}
        if m.status == "mapped":
            entry.update({"item": m.items[0], "by": m.by, "products": mapper.describe(it["kind"], m.items[0])["products"]})
            report.mapped.append(entry)
            for _sid, slot in placed:
                label = it["name"] if it["kind"] == "part" else ""
                scene.stock.append(Stock(item=m.items[0], kind=it["kind"], slot=slot.id, quantity=None, name=label))
        elif m.status == "ambiguous":
            entry.update({"by": m.by, "candidates": [mapper.describe(it["kind"], i) for i in m.items]})
            report.ambiguous.append(entry)
        else:
            entry["near"] = m.near
            report.unmapped.append(entry)
    scene.check()
    # The reader's normal form (object order), so that writing and reading it back changes nothing.
    from assemplanner.scene.rdf import from_turtle, to_turtle

    scene = from_turtle(to_turtle(scene), where)
    scene.source = ""
    return scene, report


def import_file(path: Path, catalogue: Sequence[CatalogueEntry], **kw: Any) -> tuple[Scene, ImportReport]:
    return import_layout(read_json(path), catalogue, where=str(path), **kw)


def _nodes_and_edges(data: Any, where: str) -> tuple[list[Any], list[Any]]:
    if not isinstance(data, dict):
        raise InputError('a scene layout is a JSON object {"nodes": [...], "edges": [...]}', where)
    nodes, edges = data.get("nodes"), data.get("edges", data.get("links"))
    if not isinstance(nodes, list) or not nodes:
        raise InputError('the scene layout has no "nodes" list', where)
    if not isinstance(edges, list):
        raise InputError('the scene layout has no "edges" list', where)
    return nodes, edges


def _safe_id(node_id: str) -> str:
    """A node id as an IRI-safe local name (the writer percent-encodes the rest)."""
    return re.sub(r"\s+", "-", node_id.strip()) or "node"


def _natural(text: str) -> tuple:
    return tuple(int(t) if t.isdigit() else t for t in re.split(r"(\d+)", text))
