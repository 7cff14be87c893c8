"""`assemplanner scene ...` through the installed console script, on the packaged valve cell and KB."""

from __future__ import annotations

import json
import re

import pytest
from kbtools import cli, cli_json
from oxigraph_server import endpoint  # noqa: F401

from assemplanner.knowledge.store import packaged_kb_dir
from assemplanner.scene import packaged_scenes_dir

VALVE = packaged_scenes_dir() / "valve_cell.ttl"
NS = "https://assemplanner.org/id/scene/valve_cell/"


@pytest.fixture(autouse=True)
def _no_scene_env(monkeypatch):
    monkeypatch.delenv("ASSEMPLANNER_SCENE", raising=False)


def _without_tool(tmp_path, tool: str = "pressing tool"):
    """The valve cell with one tool's stock removed (its whole subject block)."""
    text = VALVE.read_text()
    blocks = text.split("\n\n")
    kept = [b for b in blocks if f'ap:itemLabel "{tool}"' not in b]
    assert len(kept) == len(blocks) - 1
    path = tmp_path / "lacking.ttl"
    path.write_text("\n\n".join(kept))
    return path


def test_show_json_and_tree():
    data = cli_json("scene", "show")
    assert data["name"] == "valve_cell"
    assert len(data["workstations"]) == 5
    assert all(w["tray"] and w["tool_rack"] and w["fixture"] and w["robot"] for w in data["workstations"])
    res = cli("scene", "show")
    assert res.returncode == 0, res.stderr
    for text in ("Tool Storage 1", "Parts Storage 2", "Shelf 5", "p212", "lock nut", "× 40", "Workstation 5", "panda"):
        assert text in res.stdout


@pytest.mark.parametrize("query,item,kind", [("P201", "p201", "part"), ("Pressing  Tool", "pressing tool", "tool"),
                                              ("o_ring-TOOL", "O-ring tool", "tool"), ("valve seat", "p202", "part")])
def test_locate(query, item, kind):
    data = cli_json("scene", "locate", query)
    assert {"item", "kind", "room", "shelf", "position", "quantity"} <= set(data)
    assert (data["item"], data["kind"]) == (item, kind)
    assert len(data["position"]) == 3 and all(isinstance(x, float) for x in data["position"])


def test_locate_values_match_the_scene_file():
    data = cli_json("scene", "locate", "p201")
    assert (data["room"], data["shelf"], data["quantity"]) == ("Parts Storage 1", "Shelf 3", 40)
    assert data["position"] == [7.14, 5.0, 0.35]


def test_locate_unknown_item_lists_near_matches():
    res = cli("scene", "locate", "presing tool", "--json")
    assert res.returncode == 2
    assert "pressing tool" in res.stderr and "Traceback" not in res.stderr
    assert res.stdout == ""


def test_locate_a_shared_name_is_refused_with_the_candidates():
    res = cli("scene", "locate", "O-ring")
    assert res.returncode == 2
    assert "p201" in res.stderr and "p208" in res.stderr


def test_locate_an_item_the_kb_has_but_the_scene_lacks(tmp_path):
    res = cli("scene", "locate", "pressing tool", "--scene", str(_without_tool(tmp_path)))
    assert res.returncode == 1
    assert "holds no tool pressing tool" in res.stderr and "prv1" in res.stderr


def test_validate_prv1_with_the_valve_cell():
    data = cli_json("scene", "validate", "--product", "prv1")
    assert data["ok"] is True
    assert data["products"][0]["missing"] == []
    assert cli("scene", "validate").returncode == 0


def test_validate_names_the_missing_tool_and_its_steps(tmp_path):
    path = _without_tool(tmp_path)
    res = cli("scene", "validate", "--product", "prv1", "--scene", str(path), "--json")
    assert res.returncode == 1
    (missing,) = json.loads(res.stdout)["products"][0]["missing"]
    # prv1 presses at op 20 (step 2) and op 100 (step 10).
    assert (missing["item"], missing["kind"], missing["steps"], missing["available"]) == ("pressing tool", "tool", [2, 10], 0)
    text = cli("scene", "validate", "-p", "prv1", "--scene", str(path))
    assert text.returncode == 1 and "pressing tool" in text.stdout and "2, 10" in text.stdout


def test_validate_quantity_beyond_the_stock():
    res = cli("scene", "validate", "-p", "prv1", "--quantity", "41", "--json")
    assert res.returncode == 1
    missing = json.loads(res.stdout)["products"][0]["missing"]
    assert {m["item"] for m in missing} == {f"p{n}" for n in range(201, 213)}
    assert all(m["needed"] == 41 and m["available"] == 40 for m in missing)
    assert cli("scene", "validate", "-p", "prv1", "--quantity", "40").returncode == 0


def test_validate_reports_scene_errors(tmp_path):
    text = VALVE.read_text().replace('rdfs:label "Tool Storage 2"', 'rdfs:label "tool storage 1"')
    path = tmp_path / "twins.ttl"
    path.write_text(text)
    res = cli("scene", "validate", "--scene", str(path), "--json")
    assert res.returncode == 1
    data = json.loads(res.stdout)
    assert any("both named" in f["message"] for f in data["findings"] if f["level"] == "error")


def test_broken_scene_file_is_exit_2_with_file_and_line(tmp_path):
    path = tmp_path / "bad.ttl"
    path.write_text(VALVE.read_text().replace(f"ap:inSlot <{NS}shelf-3-slot-2>", f"ap:inSlot <{NS}gone>"))
    for args in (("show",), ("locate", "p201"), ("validate",), ("load", str(path))):
        res = cli("scene", *args, "--scene", str(path)) if args[0] != "load" else cli("scene", *args)
        assert res.returncode == 2, (args, res.stderr)
        assert re.match(rf"error: {re.escape(str(path))}:\d+: .*gone", res.stderr), res.stderr
        assert "Traceback" not in res.stderr
    empty = tmp_path / "empty.ttl"
    empty.write_text("")
    res = cli("scene", "show", "--scene", str(empty))
    assert res.returncode == 2 and "empty" in res.stderr
    res = cli("scene", "show", "--scene", str(tmp_path / "missing.ttl"))
    assert res.returncode == 2 and "no such scene file" in res.stderr


def test_scene_from_the_environment(tmp_path):
    path = _without_tool(tmp_path)
    res = cli("scene", "validate", "-p", "prv1", env={"ASSEMPLANNER_SCENE": str(path)})
    assert res.returncode == 1
    res = cli("scene", "validate", "-p", "prv1", "--scene", str(VALVE), env={"ASSEMPLANNER_SCENE": str(path)})
    assert res.returncode == 0


JOIN = """SELECT ?step ?part ?shelf ?room WHERE {
  GRAPH ?doc { ?p ap:productId "prv1" ; ap:hasStep ?s . ?s ap:stepIndex ?step ; ap:hasPartUsage ?u .
               ?u ap:part ?pn . ?pn ap:partNumber ?part . }
  GRAPH <https://assemplanner.org/graph/scene/valve_cell> {
    ?stock ap:itemLabel ?part ; ap:inSlot ?slot . ?slot ap:onShelf ?sh . ?sh rdfs:label ?shelf ; ap:inRoom ?r .
    ?r rdfs:label ?room . }
} ORDER BY ?step ?part"""


def _rows(kb):
    data = cli_json("kb", "query", JOIN, "--kb", str(kb))
    return [{k: v["value"] for k, v in b.items()} for b in data["results"]["bindings"]]


def test_load_joins_process_and_scene_in_one_query(tmp_path):
    kb = tmp_path / "kb"
    kb.mkdir()
    (kb / "prv1.md").write_text((packaged_kb_dir() / "prv1.md").read_text())
    info = cli_json("scene", "load", str(VALVE), "--kb", str(kb))  # the first use of this folder
    assert info["graph"] == "https://assemplanner.org/graph/scene/valve_cell" and info["triples"] > 400
    rows = _rows(kb)
    assert rows, "the join found nothing"
    usages = cli_json("kb", "query", 'SELECT ?u WHERE { ?p ap:productId "prv1" ; ap:hasStep/ap:hasPartUsage ?u . ?u ap:part ?x }',
                      "--kb", str(kb))["results"]["bindings"]
    assert len(rows) == len(usages) == 16  # every part usage of prv1 found its shelf
    first = rows[0]
    assert first == {"step": "1", "part": "p201", "shelf": "Shelf 3", "room": "Parts Storage 1"}
    # Loading again replaces the graph (no duplicates); the documents are untouched.
    cli_json("scene", "load", str(VALVE), "--kb", str(kb))
    assert _rows(kb) == rows
    listed = cli_json("kb", "list", "--kb", str(kb))
    assert [d["name"] for d in listed["documents"]] == ["prv1.md"]
    # An export carries the scene's graph; ingesting it restores the join.
    backup = tmp_path / "backup.trig"
    assert cli("kb", "export", "-f", "trig", "-o", str(backup), "--kb", str(kb)).returncode == 0
    restored = tmp_path / "restored"
    assert cli("kb", "ingest", str(backup), "--kb", str(restored)).returncode == 0
    assert _rows(restored) == rows
    # A changed scene replaces the old content in one write.
    moved = tmp_path / "moved.ttl"
    moved.write_text(VALVE.read_text().replace('rdfs:label "Shelf 3"', 'rdfs:label "Shelf 3 (moved)"'))
    cli_json("scene", "load", str(moved), "--kb", str(kb))
    assert _rows(kb)[0]["shelf"] == "Shelf 3 (moved)"
    assert len(_rows(kb)) == 16


def test_show_never_sends_control_characters_or_markup_from_the_file(tmp_path):
    from assemplanner.scene.layout import Item, lay_out
    from assemplanner.scene.rdf import write

    scene = lay_out("odd", "title \x1b[31mred [bold]x[/]", 1,
                    [Item("tool \x1b]0;pwned\x07", "tool", 1), Item("p1", "part", 2, "n\x1b[2J \u202e")])
    path = tmp_path / "odd.ttl"
    write(scene, path)
    for args in (("show",), ("locate", "p1"), ("locate", "tool \x1b]0;pwned\x07")):
        res = cli("scene", *args, "--scene", str(path))
        assert res.returncode == 0, res.stderr
        assert "\x1b" not in res.stdout and "\x07" not in res.stdout and "\u202e" not in res.stdout
    assert "[bold]x[/]" in cli("scene", "show", "--scene", str(path)).stdout


def test_load_into_a_sparql_server_and_join_there(endpoint, tmp_path):
    assert cli("kb", "ingest", str(packaged_kb_dir() / "prv1.md"), "--endpoint", endpoint).returncode == 0
    info = cli_json("scene", "load", str(VALVE), "--endpoint", endpoint)
    assert info["graph"] == "https://assemplanner.org/graph/scene/valve_cell"
    data = cli_json("kb", "query", JOIN, "--endpoint", endpoint)
    rows = data["results"]["bindings"]
    assert len(rows) == 16 and rows[0]["shelf"]["value"] == "Shelf 3"
    # The scene commands read the process from the server too.
    assert cli_json("scene", "validate", "-p", "prv1", "--endpoint", endpoint)["ok"] is True
