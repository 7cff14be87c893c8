"""Scenes as RDF (Turtle): the writer and the reader (vocabulary: scene.ttl beside this module).

A scene is one named graph in the `ap:` vocabulary, so that one SPARQL query can join the
process (parts by `ap:partNumber`, tools by `rdfs:label`) with the scene (stock by
`ap:itemLabel`). Positions and sizes are plain `xsd:decimal` triples (`ap:x`, `ap:y`, `ap:z`,
`ap:sizeX`, ...), which SPARQL filters and sorts directly.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Optional
from urllib.parse import quote

from assemplanner.errors import InputError
from assemplanner.scene.model import Box, Robot, Room, Scene, Shelf, Slot, Stock, Workstation

NS = "https://assemplanner.org/ns#"
RDF_TYPE = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type"
LABEL = "http://www.w3.org/2000/01/rdf-schema#label"
SCENE_BASE = "https://assemplanner.org/id/scene/"
GRAPH_BASE = "https://assemplanner.org/graph/scene/"


def scene_iri(name: str) -> str:
    return SCENE_BASE + quote(name, safe="-._~")


def graph_iri(name: str) -> str:
    """The named graph a scene occupies in a knowledge-base store."""
    return GRAPH_BASE + quote(name, safe="-._~")


# ---------------------------------------------------------------------------- writer

_ESC = {"\\": "\\\\", '"': '\\"', "\n": "\\n", "\r": "\\r", "\t": "\\t"}


def _lit(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        text = f"{value:.4f}".rstrip("0")
        return text + "0" if text.endswith(".") else text
    text = re.sub(r'[\\"\n\r\t]', lambda m: _ESC[m.group(0)], str(value))
    text = re.sub(r"[\x00-\x1f\x7f]", lambda m: f"\\u{ord(m.group(0)):04X}", text)
    return f'"{text}"'


def _node(base: str, local: str) -> str:
    return f"<{base}/{quote(local, safe='-._~')}>"


def to_turtle(scene: Scene) -> str:
    """Deterministic Turtle for a scene (one subject block per object)."""
    base = scene_iri(scene.name)
    out = [
        f"# Scene {scene.name}: written by assemplanner. Frame: right-handed, metres, z up;",
        "# ap:x/y/z = bounding-box centre (a slot: where an item rests), ap:sizeX/Y/Z = full extents.",
        "@prefix ap: <https://assemplanner.org/ns#> .",
        "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .",
        "",
        f"<{base}> a ap:Scene ;",
        f"    ap:sceneName {_lit(scene.name)} ;",
        f"    rdfs:label {_lit(scene.title or scene.name)} .",
        "",
    ]

    def block(subject: str, cls: str, props: list[tuple[str, str]]) -> None:
        lines = [f"{subject} a ap:{cls} ;"]
        lines += [f"    {p} {o} ;" for p, o in props]
        lines[-1] = lines[-1][:-2] + " ."
        out.extend(lines + [""])

    def geometry(box: Box) -> list[tuple[str, str]]:
        (x, y, z), (sx, sy, sz) = box.position, box.size
        return [("rdfs:label", _lit(box.name)), ("ap:x", _lit(x)), ("ap:y", _lit(y)), ("ap:z", _lit(z)),
                ("ap:sizeX", _lit(sx)), ("ap:sizeY", _lit(sy)), ("ap:sizeZ", _lit(sz))]

    for r in scene.rooms:
        block(_node(base, r.id), "Room", [("ap:inScene", f"<{base}>")] + geometry(r))
    for s in scene.shelves:
        block(_node(base, s.id), "Shelf", [("ap:inRoom", _node(base, s.room))] + geometry(s))
    for s in scene.slots:
        x, y, z = s.position
        block(_node(base, s.id), "ShelfSlot", [("ap:onShelf", _node(base, s.shelf)), ("ap:level", _lit(s.level)),
                                                ("ap:x", _lit(x)), ("ap:y", _lit(y)), ("ap:z", _lit(z))])
    for w in scene.workstations:
        props = [("ap:inScene", f"<{base}>"), ("ap:stationIndex", _lit(w.index))] + geometry(w)
        for prop, cls, box in (("ap:fixture", "Fixture", w.fixture), ("ap:tray", "Tray", w.tray),
                               ("ap:toolRack", "ToolRack", w.tool_rack)):
            if box is not None:
                props.append((prop, _node(base, box.id)))
        if w.robot is not None:
            props.append(("ap:robot", _node(base, w.robot.id)))
        block(_node(base, w.id), "Workstation", props)
        for cls, box in (("Fixture", w.fixture), ("Tray", w.tray), ("ToolRack", w.tool_rack)):
            if box is not None:
                block(_node(base, box.id), cls, geometry(box))
        if w.robot is not None:
            r = w.robot
            x, y, z = r.position
            block(_node(base, r.id), "Robot", [("rdfs:label", _lit(r.name)), ("ap:robotModel", _lit(r.model)),
                                               ("ap:x", _lit(x)), ("ap:y", _lit(y)), ("ap:z", _lit(z)),
                                               ("ap:yaw", _lit(float(r.yaw)))])
    for k, st in enumerate(scene.stock, start=1):
        props = [("ap:itemLabel", _lit(st.item)), ("ap:itemKind", _lit(st.kind)), ("ap:inSlot", _node(base, st.slot))]
        if st.quantity is not None:
            props.append(("ap:quantity", _lit(int(st.quantity))))
        if st.name:
            props.append(("ap:itemName", _lit(st.name)))
        block(_node(base, f"stock-{k}"), "Stock", props)
    return "\n".join(out).rstrip() + "\n"


def write(scene: Scene, path: Path) -> None:
    """Write atomically: a scene file is never left half-written."""
    import os
    import tempfile

    path = Path(path)
    text = to_turtle(scene)
    fd, tmp = tempfile.mkstemp(dir=path.parent if str(path.parent) else ".", prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


# ---------------------------------------------------------------------------- reader


def from_turtle(data: bytes | str, where: str) -> Scene:
    """Parse a scene from Turtle; InputError with file:line for syntax errors and broken references."""
    import pyoxigraph as ox

    if isinstance(data, str):
        data = data.encode("utf-8")
    if not data.strip():
        raise InputError("the scene file is empty", where)
    try:
        triples = list(ox.parse(data, format=ox.RdfFormat.TURTLE))
    except SyntaxError as exc:
        raise InputError(f"not valid Turtle: {_syntax_message(exc)}", _syntax_where(exc, where)) from None
    except (ValueError, OSError) as exc:
        raise InputError(f"not valid Turtle: {exc}", where) from None
    subjects: dict[str, dict[str, list[Any]]] = {}
    for t in triples:
        s = t.subject.value if hasattr(t, "subject") else t[0].value
        p = t.predicate.value
        o = t.object
        subjects.setdefault(s, {}).setdefault(p, []).append(o)
    return _build(subjects, where, _locator(data, where))


def _locator(data: bytes, where: str):
    """subject IRI -> 'file:line' of the line that starts its description (or first names it)."""
    text = data.decode("utf-8", "replace")
    lines = text.splitlines()
    prefixes = re.findall(r"(?im)^\s*@?prefix\s+([A-Za-z][\w.-]*|):\s*<([^>]*)>", text)

    def at(iri: str) -> str:
        names = [f"<{iri}>"] + [f"{p}:{iri[len(ns):]}" for p, ns in prefixes if ns and iri.startswith(ns)]
        hit = None
        for k, line in enumerate(lines, start=1):
            stripped = line.lstrip()
            if stripped.startswith("#"):
                continue
            for name in names:
                if stripped.startswith(name) and stripped[len(name):len(name) + 1] in ("", " ", "\t", ";"):
                    return f"{where}:{k}"
                if hit is None and name in line:
                    hit = k
        return f"{where}:{hit}" if hit else where

    return at


def read(path: Path) -> Scene:
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise InputError("no such scene file", str(path)) from None
    except (IsADirectoryError, PermissionError) as exc:
        raise InputError(f"cannot read the scene file ({exc.strerror})", str(path)) from None
    return from_turtle(data, str(path))


def _syntax_message(exc: SyntaxError) -> str:
    return str(exc.msg if getattr(exc, "msg", None) else exc).splitlines()[0]


def _syntax_where(exc: SyntaxError, where: str) -> str:
    line = getattr(exc, "lineno", None)
    return f"{where}:{line}" if line else where


def _build(subjects: dict[str, dict[str, list[Any]]], where: str, at=None) -> Scene:
    at = at or (lambda _iri: where)

    def types(s: str) -> set[str]:
        return {o.value.removeprefix(NS) for o in subjects[s].get(RDF_TYPE, [])}

    def of(cls: str) -> list[str]:
        return sorted((s for s in subjects if cls in types(s)), key=_natural)

    def one(s: str, prop: str, required: bool = True) -> Any:
        values = subjects[s].get(prop if prop.startswith("http") else NS + prop, [])
        if not values:
            if required:
                raise InputError(f"{_short(s)} has no {_short(prop)}", at(s))
            return None
        if len(values) > 1:
            raise InputError(f"{_short(s)} has {len(values)} values for {_short(prop)}, expected one", at(s))
        return values[0]

    def num(s: str, prop: str, required: bool = True) -> Optional[float]:
        o = one(s, prop, required)
        if o is None:
            return None
        try:
            value = float(o.value)
        except (ValueError, AttributeError):
            raise InputError(f"{_short(s)}: {_short(prop)} must be a number, got {o.value!r}", at(s)) from None
        if value != value or value in (float("inf"), float("-inf")):
            raise InputError(f"{_short(s)}: {_short(prop)} must be a finite number", at(s))
        return value

    def text(s: str, prop: str, required: bool = True) -> Optional[str]:
        o = one(s, prop, required)
        return None if o is None else str(o.value)

    def pos(s: str) -> tuple[float, float, float]:
        return (num(s, "x"), num(s, "y"), num(s, "z"))  # type: ignore[return-value]

    def size(s: str) -> tuple[float, float, float]:
        return (num(s, "sizeX"), num(s, "sizeY"), num(s, "sizeZ"))  # type: ignore[return-value]

    def ref(s: str, prop: str, cls: str) -> str:
        o = one(s, prop)
        target = o.value
        if target not in subjects or cls not in types(target):
            raise InputError(f"{_short(s)}: {_short(prop)} names {_short(target)}, which is not an ap:{cls} of this scene", at(s))
        return _local(target)

    def box(s: str, cls: type = Box, **extra: Any) -> Any:
        return cls(id=_local(s), name=text(s, LABEL, False) or _local(s), position=pos(s), size=size(s), **extra)

    scenes = of("Scene")
    if len(scenes) != 1:
        raise InputError(f"a scene file describes exactly one ap:Scene, found {len(scenes)}", where)
    sc = scenes[0]
    name = text(sc, "sceneName", False) or _local(sc)
    scene = Scene(name=name, title=text(sc, LABEL, False) or name, source=where)
    # Rooms in their order along the line (as layouts create them), not by IRI.
    scene.rooms = sorted((box(s, Room) for s in of("Room")), key=lambda r: (r.position[0], r.position[1], _natural(r.id)))
    scene.shelves = [box(s, Shelf, room=ref(s, "inRoom", "Room")) for s in of("Shelf")]
    scene.slots = [Slot(id=_local(s), shelf=ref(s, "onShelf", "Shelf"), level=int(num(s, "level", False) or 1), position=pos(s))
                   for s in of("ShelfSlot")]
    for s in of("Workstation"):
        index = num(s, "stationIndex")
        if not float(index).is_integer():
            raise InputError(f"{_short(s)}: ap:stationIndex must be a whole number", at(s))
        parts: dict[str, Any] = {}
        for prop, cls in (("fixture", "Fixture"), ("tray", "Tray"), ("toolRack", "ToolRack")):
            target = one(s, prop, False)
            if target is not None:
                if target.value not in subjects or cls not in types(target.value):
                    raise InputError(f"{_short(s)}: ap:{prop} names {_short(target.value)}, which is not an ap:{cls}", at(s))
                parts[prop] = box(target.value)
        robot = None
        target = one(s, "robot", False)
        if target is not None:
            r = target.value
            if r not in subjects or "Robot" not in types(r):
                raise InputError(f"{_short(s)}: ap:robot names {_short(r)}, which is not an ap:Robot", at(s))
            robot = Robot(id=_local(r), name=text(r, LABEL, False) or _local(r), model=text(r, "robotModel"),
                          position=pos(r), yaw=num(r, "yaw", False) or 0.0)
        scene.workstations.append(Workstation(
            id=_local(s), name=text(s, LABEL, False) or _local(s), position=pos(s), size=size(s), index=int(index),
            fixture=parts.get("fixture"), tray=parts.get("tray"), tool_rack=parts.get("toolRack"), robot=robot))
    scene.workstations.sort(key=lambda w: w.index)
    for s in of("Stock"):
        qty = num(s, "quantity", False)
        if qty is not None and not float(qty).is_integer():
            raise InputError(f"{_short(s)}: ap:quantity must be a whole number", at(s))
        kind = text(s, "itemKind")
        if not (text(s, "itemLabel") or "").strip():
            raise InputError(f"{_short(s)}: ap:itemLabel is empty", at(s))
        if kind not in ("part", "tool"):
            raise InputError(f"{_short(s)}: ap:itemKind must be \"part\" or \"tool\", got {kind!r}", at(s))
        if qty is not None and qty < 0:
            raise InputError(f"{_short(s)}: ap:quantity must not be negative", at(s))
        scene.stock.append(Stock(item=text(s, "itemLabel"), kind=kind, slot=ref(s, "inSlot", "ShelfSlot"),
                                 quantity=None if qty is None else int(qty), name=text(s, "itemName", False) or ""))
    order = {s.id: k for k, s in enumerate(scene.slots)}
    scene.stock.sort(key=lambda st: (order[st.slot], st.kind, _natural(st.item)))
    scene.check()
    return scene


def _natural(text: str) -> tuple:
    """Sort key that puts 'slot-2' before 'slot-10'."""
    return tuple(int(t) if t.isdigit() else t for t in re.split(r"(\d+)", text))


def _local(iri: str) -> str:
    from urllib.parse import unquote

    return unquote(re.split(r"[/#]", iri.rstrip("/"))[-1])


def _short(iri: str) -> str:
    if ":" not in iri:  # a vocabulary term given by its local name
        return "ap:" + iri
    if iri.startswith(NS):
        return "ap:" + iri[len(NS):]
    if iri == LABEL:
        return "rdfs:label"
    return f"<{iri}>"
