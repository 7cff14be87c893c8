"""The scene layer as a library: Turtle round trip, bad and hostile files, references, layout, checks."""

from __future__ import annotations

from pathlib import Path

import pytest

from assemplanner.errors import InputError
from assemplanner.scene import load_scene, packaged_scenes_dir, scene_path
from assemplanner.scene.checks import consistency
from assemplanner.scene.layout import Item, lay_out, slot_positions
from assemplanner.scene.rdf import from_turtle, read, to_turtle, write

VALVE = packaged_scenes_dir() / "valve_cell.ttl"
NS = "https://assemplanner.org/id/scene/valve_cell/"


@pytest.fixture(autouse=True)
def _no_scene_env(monkeypatch):
    monkeypatch.delenv("ASSEMPLANNER_SCENE", raising=False)
    monkeypatch.delenv("ASSEMPLANNER_KB", raising=False)


def _items(tools: int, parts: int) -> list[Item]:
    return ([Item(f"tool {k}", "tool", k % 3 + 1) for k in range(tools)]
            + [Item(f"p{k}", "part", None if k % 4 == 0 else 10 * k, f"part {k}") for k in range(parts)])


def test_valve_cell_round_trip(tmp_path):
    scene = read(VALVE)
    out = tmp_path / "again.ttl"
    write(scene, out)
    again = read(out)
    assert again.to_dict() | {"source": ""} == scene.to_dict() | {"source": ""}
    assert to_turtle(again) == to_turtle(scene)
    assert [w.index for w in scene.workstations] == [1, 2, 3, 4, 5]
    assert [r.name for r in scene.rooms] == ["Tool Storage 1", "Tool Storage 2", "Parts Storage 1", "Parts Storage 2"]


@pytest.mark.parametrize("stations,tools,parts,shelves", [(1, 0, 1, None), (5, 4, 12, [1, 1, 1, 2]), (7, 30, 41, None), (3, 13, 0, [2])])
def test_layout_round_trip(tmp_path, stations, tools, parts, shelves):
    scene = lay_out("lay", "a laid-out cell", stations, _items(tools, parts), shelves=shelves)
    out = tmp_path / "lay.ttl"
    write(scene, out)
    assert read(out).to_dict() == {**scene.to_dict(), "source": str(out)}
    for k in range(tools):
        (loc,) = scene.locate(f"TOOL  {k}")
        assert loc.quantity == k % 3 + 1
    assert not [f for f in consistency(scene) if f.level == "error"]


def test_hostile_labels_round_trip(tmp_path):
    scene = lay_out("odd name/with ünïcode", 'quotes " and \\ and\nnew lines\t<tags> [bold]x[/]',
                    2, [Item('tool "x" \\ y', "tool", 1), Item("p\u202e1", "part", 3, "name\x00with\x1bcontrol")])
    out = tmp_path / "odd.ttl"
    write(scene, out)
    assert read(out).to_dict() == {**scene.to_dict(), "source": str(out)}


def test_layout_is_deterministic():
    a = lay_out("x", "t", 4, _items(9, 30))
    b = lay_out("x", "t", 4, _items(9, 30))
    assert to_turtle(a) == to_turtle(b)


def test_slots_stay_on_their_shelf_when_a_shelf_is_full():
    scene = lay_out("x", "t", 1, _items(0, 1))
    shelf = scene.shelves[0]
    spots = slot_positions(shelf, 40)
    assert len({p for _level, p in spots}) == 40
    assert all(abs(p[0] - shelf.position[0]) < shelf.size[0] / 2 for _level, p in spots)


@pytest.mark.parametrize("data,message", [
    (b"", "empty"),
    (b"   \n\n", "empty"),
    (b"# only a comment\n@prefix ap: <https://assemplanner.org/ns#> .\n", "exactly one ap:Scene, found 0"),
    (b"@prefix ap: <https://assemplanner.org/ns#> .\n<http://e/a> a ap:Scene .\n<http://e/b> a ap:Scene .\n", "found 2"),
    (b"<html><body>not turtle</body></html>", "not valid Turtle"),
    (bytes(range(256)) * 4, "not valid Turtle"),
    (b"@prefix ap: <https://assemplanner.org/ns#> .\n<http://e/a> ap:x \"caf\xe9\" .\n", "not valid Turtle"),
])
def test_broken_files_are_input_errors(tmp_path, data, message):
    path = tmp_path / "bad.ttl"
    path.write_bytes(data)
    with pytest.raises(InputError) as exc:
        read(path)
    assert message in str(exc.value)
    assert str(path) in str(exc.value)


def test_syntax_error_names_the_line(tmp_path):
    text = VALVE.read_text().splitlines()
    text[40] = text[40] + " ;;; oops <"
    path = tmp_path / "bad.ttl"
    path.write_text("\n".join(text))
    with pytest.raises(InputError) as exc:
        read(path)
    assert str(exc.value).startswith(f"{path}:4")


def test_deeply_nested_turtle_is_refused_cleanly(tmp_path):
    path = tmp_path / "deep.ttl"
    path.write_bytes(b"@prefix ap: <https://assemplanner.org/ns#> .\n<http://e/a> ap:x "
                     + b"[ ap:y " * 50000 + b"1" + b" ]" * 50000 + b" .\n")
    with pytest.raises(InputError, match="exactly one ap:Scene"):
        read(path)


def _edit(old: str, new: str) -> str:
    text = VALVE.read_text()
    assert old in text
    return text.replace(old, new, 1)


def _line_of(text: str, needle: str) -> int:
    return next(k for k, line in enumerate(text.splitlines(), start=1) if line.startswith(needle))


@pytest.mark.parametrize("old,new,subject,message", [
    (f"ap:inSlot <{NS}shelf-3-slot-2>", f"ap:inSlot <{NS}nowhere>", "stock-6", "ap:inSlot names"),
    (f"ap:inRoom <{NS}part-room-2>", f"ap:inRoom <{NS}shelf-1>", "shelf-4", "which is not an ap:Room"),
    (f"ap:onShelf <{NS}shelf-1>", f"ap:onShelf <{NS}tool-room-1>", "shelf-1-slot-1", "which is not an ap:Shelf"),
    (f"ap:robot <{NS}ws2-robot>", f"ap:robot <{NS}ws2-tray>", "ws2", "not an ap:Robot"),
    ("ap:stationIndex 3 ;", "ap:stationIndex 3.5 ;", "ws3", "whole number"),
    ('ap:itemKind "tool" ;', 'ap:itemKind "gadget" ;', "stock-1", "must be \"part\" or \"tool\""),
    ("ap:quantity 40 ;", "ap:quantity -4 ;", "stock-5", "negative"),
    ('ap:x 4.5 ;', 'ap:x "far away" ;', "tool-room-2", "must be a number"),
])
def test_broken_references_name_the_subject_line(tmp_path, old, new, subject, message):
    text = _edit(old, new)
    path = tmp_path / "broken.ttl"
    path.write_text(text)
    with pytest.raises(InputError) as exc:
        read(path)
    line = _line_of(text, f"<{NS}{subject}> a ")
    assert exc.value.where == f"{path}:{line}"
    assert message in exc.value.message


def test_workstations_must_be_numbered_from_one(tmp_path):
    path = tmp_path / "gap.ttl"
    path.write_text(_edit("ap:stationIndex 1 ;", "ap:stationIndex 9 ;"))
    with pytest.raises(InputError, match=r"numbered 1\.\.5"):
        read(path)


def test_consistency_finds_shared_room_names_and_misplaced_slots():
    scene = read(VALVE)
    assert [f for f in consistency(scene) if f.level == "error"] == []
    scene.rooms[1].name = scene.rooms[0].name.upper()
    scene.slots[0].position = (100.0, 0.0, 0.0)
    errors = [f.message for f in consistency(scene) if f.level == "error"]
    assert any("both named" in m for m in errors)
    assert any("outside its shelf" in m for m in errors)


def test_locate_ignores_case_and_spacing():
    scene = read(VALVE)
    (a,) = scene.locate("P201")
    (b,) = scene.locate("  pressing   TOOL ")
    assert (a.item, a.kind, a.room, a.shelf, a.quantity) == ("p201", "part", "Parts Storage 1", "Shelf 3", 40)
    assert b.item == "pressing tool" and b.kind == "tool" and b.quantity == 2
    assert scene.locate("p999") == []


def test_scene_path_resolution(tmp_path, monkeypatch):
    assert scene_path() == VALVE
    kb = tmp_path / "kb"
    (kb / "scenes").mkdir(parents=True)
    with pytest.raises(InputError, match="no scene"):
        scene_path(kb_dir=kb)
    (kb / "scenes" / "a.ttl").write_text(VALVE.read_text())
    assert scene_path(kb_dir=kb) == kb / "scenes" / "a.ttl"
    (kb / "scenes" / "b.ttl").write_text(VALVE.read_text())
    with pytest.raises(InputError, match="2 scenes"):
        scene_path(kb_dir=kb)
    monkeypatch.setenv("ASSEMPLANNER_SCENE", str(tmp_path / "env.ttl"))
    assert scene_path(kb_dir=kb) == tmp_path / "env.ttl"
    assert scene_path(Path("x.ttl"), kb) == Path("x.ttl")
    assert load_scene(VALVE).name == "valve_cell"


def test_every_term_a_scene_uses_is_in_the_vocabulary():
    import re

    import pyoxigraph as ox

    import assemplanner.scene as scene_pkg

    vocab = Path(scene_pkg.__file__).with_name("scene.ttl")
    defined = {t.subject.value for t in ox.parse(vocab.read_bytes(), format=ox.RdfFormat.TURTLE)}
    process = Path(scene_pkg.__file__).parents[1] / "knowledge" / "vocab.ttl"
    defined |= {t.subject.value for t in ox.parse(process.read_bytes(), format=ox.RdfFormat.TURTLE)}
    scene = lay_out("v", "t", 2, _items(2, 2))
    used = set()
    for t in ox.parse(to_turtle(scene).encode(), format=ox.RdfFormat.TURTLE):
        used.add(t.predicate.value)
        if t.predicate.value.endswith("#type"):
            used.add(t.object.value)
    ours = {u for u in used if u.startswith("https://assemplanner.org/ns#")}
    assert ours and ours <= defined, sorted(ours - defined)
    # The terms the docs list are all declared.
    listed = re.findall(r"`(ap:\w+)`", (Path(__file__).resolve().parents[1] / "docs" / "scene.md").read_text())
    assert {f"https://assemplanner.org/ns#{t[3:]}" for t in listed} <= defined
