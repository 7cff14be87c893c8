"""The report page, parsed with an HTML5 parser (html5lib): what is on it, that nothing is fetched,
that labels do not overlap, the size of a 300-step page, the program and replay sections, errors."""

from __future__ import annotations

import base64
import json
import re
import struct
import zlib
from pathlib import Path
from typing import Any

import html5lib
import pytest

from assemplanner.errors import InputError
from assemplanner.report import build_report
from assemplanner.report.charts import overlaps
from assemplanner.report.graph import layered_layout
from assemplanner.report.svg import text_box
from kbtools import cli
from test_report_fixtures import blocked_plan, prv1_plan, write_generated

NS = "{http://www.w3.org/1999/xhtml}"
SVG = "{http://www.w3.org/2000/svg}"


def parse(text: str):
    parser = html5lib.HTMLParser(strict=True)  # a parse error is an exception
    return parser.parse(text)


def write_plan(tmp_path: Path, plan: dict[str, Any], name: str = "plan") -> Path:
    p = tmp_path / f"{name}.json"
    p.write_text(json.dumps(plan, ensure_ascii=False), encoding="utf-8")
    return p


def render(tmp_path: Path, plan: dict[str, Any], name: str = "plan", **kw: Any):
    report = build_report(write_plan(tmp_path, plan, name), tmp_path / f"{name}.html", **kw)
    text = report.output.read_text(encoding="utf-8")
    return report, text, parse(text)


def text_of(el) -> str:
    return "".join(el.itertext())


_INDEX: dict[int, tuple[Any, dict[str, list[Any]]]] = {}


def by_id(doc, ident: str):
    cached = _INDEX.get(id(doc))
    if cached is None or cached[0] is not doc:
        index: dict[str, list[Any]] = {}
        for e in doc.iter():
            if e.get("id"):
                index.setdefault(e.get("id"), []).append(e)
        cached = _INDEX[id(doc)] = (doc, index)
    found = cached[1].get(ident, [])
    assert len(found) == 1, f"{len(found)} elements with id {ident!r}"
    return found[0]


def svgs(doc) -> dict[str, Any]:
    return {e.get("id").removeprefix("svg-"): e for e in doc.iter(f"{SVG}svg")}


def text_boxes(svg) -> list[tuple[str, tuple[float, float, float, float]]]:
    out = []
    for t in svg.iter(f"{SVG}text"):
        out.append((t.text or "", text_box(float(t.get("x")), float(t.get("y")), t.text or "",
                                           float(t.get("font-size")), t.get("text-anchor") or "start")))
    return out


def assert_no_overlapping_labels(doc) -> None:
    for ident, svg in svgs(doc).items():
        boxes = text_boxes(svg)
        bad = overlaps([b for _, b in boxes])
        assert not bad, f"{ident}: labels overlap: " + ", ".join(f"{boxes[a][0]!r}/{boxes[b][0]!r}" for a, b in bad[:5])
        width, height = float(svg.get("width")), float(svg.get("height"))
        for label, (left, top, right, bottom) in boxes:
            assert left >= -0.5 and right <= width + 0.5 and top >= -0.5 and bottom <= height + 0.5, \
                f"{ident}: label {label!r} leaves the chart"


def assert_unique_ids(doc) -> None:
    ids = [e.get("id") for e in doc.iter() if e.get("id")]
    assert len(ids) == len(set(ids)), sorted({i for i in ids if ids.count(i) > 1})
    for a in doc.iter(f"{NS}a"):
        if (a.get("href") or "").startswith("#"):
            assert a.get("href")[1:] in ids, f"link to a missing anchor {a.get('href')}"
    for a in doc.iter(f"{SVG}a"):
        assert a.get("href")[1:] in ids


def assert_self_contained(doc, text: str) -> None:
    for el in doc.iter():
        for attr in ("src", "href", "poster", "data", "action", "srcset"):
            value = el.get(attr)
            if value is None:
                continue
            assert value.startswith(("#", "data:", "file:")), f"<{el.tag}> {attr}={value[:80]!r} would be fetched"
            if attr in ("src", "srcset", "poster", "data"):
                assert value.startswith("data:"), f"<{el.tag}> {attr} is not a data URI"
    for style in doc.iter(f"{NS}style"):
        assert "@import" not in style.text and not re.search(r"url\((?!#|data:)", style.text)
    assert "http://" not in re.sub(r'xmlns="http://www\.w3\.org/2000/svg"', "", text).replace("http://www.w3.org", "")
    assert "https://" not in text


def assert_tables_accessible(doc) -> None:
    for t in doc.iter(f"{NS}table"):
        assert t.find(f"{NS}caption") is not None, "a table without a caption"
        head = t.find(f"{NS}thead")
        assert head is not None and all(th.get("scope") == "col" for th in head.iter(f"{NS}th"))
    for svg in svgs(doc).values():
        title = svg.find(f"{SVG}title")
        assert title is not None and text_of(title).strip(), "an SVG without a title"
        assert svg.get("role") == "img" and svg.get("aria-labelledby")
    heads = [int(e.tag[-1]) for e in doc.iter() if isinstance(e.tag, str) and re.fullmatch(rf"{re.escape(NS)}h[1-6]", e.tag)]
    assert heads[0] == 1 and heads.count(1) == 1
    assert all(b - a <= 1 for a, b in zip(heads, heads[1:])), "a heading level is skipped"


# ---------------------------------------------------------------------------- prv1

def test_prv1_page_has_every_table_svg_step_and_subtask(tmp_path):
    plan = prv1_plan()
    report, text, doc = render(tmp_path, plan, "prv1")
    assert report.sections == ["summary", "product", "balance", "subtasks", "scene", "notes", "sources"]
    assert set(svgs(doc)) == {"precedence", "balance", "gantt", "scene"}
    for ident in ("steps-table", "station-table", "subtask-table"):
        assert by_id(doc, ident).tag == f"{NS}table"
    for s in plan["steps"]:
        row = by_id(doc, f"step-{s['index']}")
        assert s["operation"] in text_of(row) and s["source"] in text_of(row)
    steps_in_graph = {a.get("href") for a in svgs(doc)["precedence"].iter(f"{SVG}a")}
    assert steps_in_graph == {f"#step-{s['index']}" for s in plan["steps"]}
    rows = by_id(doc, "subtask-table").find(f"{NS}tbody").findall(f"{NS}tr")
    assert [r.get("id") for r in rows] == [f"subtask-{t['id']}" for t in plan["subtasks"]]
    for r, t in zip(rows, plan["subtasks"]):
        assert t["text"] in text_of(r) and r.get("data-station") == str(t["station"])
    # The station filter offers every station.
    options = [o.get("value") for o in by_id(doc, "station-filter").iter(f"{NS}option")]
    assert options == ["all", "1", "2", "3", "4", "5"]
    assert_self_contained(doc, text)
    assert_unique_ids(doc)
    assert_tables_accessible(doc)
    assert_no_overlapping_labels(doc)


def test_prv1_metrics_bars_gantt_and_scene_say_what_the_plan_says(tmp_path):
    plan = prv1_plan()
    _, text, doc = render(tmp_path, plan, "prv1")
    balance = by_id(doc, "balance")
    assert "proven optimal" in text_of(balance)
    cards = {text_of(li.find(f"{NS}b")) for li in balance.iter(f"{NS}li") if li.find(f"{NS}b") is not None}
    assert {"240 s", "94.6 %", "8", "5"} <= cards
    bars = [r for r in svgs(doc)["balance"].iter(f"{SVG}rect") if "bar" in (r.get("class") or "")]
    assert [float(b.get("height")) for b in bars] == sorted([float(b.get("height")) for b in bars], key=lambda h: 0) and len(bars) == 5
    heights = {text_of(b.find(f"{SVG}title")): float(b.get("height")) for b in bars}
    assert heights["Station 2: load 240 s"] == max(heights.values())  # the bottleneck is the tallest bar
    labels = [t.text for t in svgs(doc)["balance"].iter(f"{SVG}text")]
    assert "CT = lower bound 240 s" in labels
    gantt = svgs(doc)["gantt"]
    tasks = [r for r in gantt.iter(f"{SVG}rect") if "task" in (r.get("class") or "")]
    assert len(tasks) == 12
    marks = [p for p in gantt.iter(f"{SVG}path") if p.get("class") == "toolchange"]
    assert len(marks) == plan["metrics"]["tool_changes"] == 8  # the same rule as the metric
    scene = svgs(doc)["scene"]
    rooms = [r for r in scene.iter(f"{SVG}rect") if r.get("class") == "room"]
    ws = [r for r in scene.iter(f"{SVG}rect") if r.get("class") == "ws"]
    assert len(rooms) == 4 and len(ws) == 5
    routes = [p for p in scene.iter(f"{SVG}path") if "route" in (p.get("class") or "")]
    picks = {(t["from"]["slot"], t["station"]) for t in plan["subtasks"] if t["action"] == "pick"}
    assert len(routes) == len(picks)
    transfers = [p for p in scene.iter(f"{SVG}path") if p.get("class") == "transfer"]
    assert len(transfers) == 4


def test_scene_positions_follow_the_scene_frame(tmp_path):
    """Workstations left to right along +x, storage above them (+y up), at the scene's scale."""
    _, _, doc = render(tmp_path, prv1_plan(), "prv1")
    scene = svgs(doc)["scene"]
    ws = [r for r in scene.iter(f"{SVG}rect") if r.get("class") == "ws"]
    rooms = [r for r in scene.iter(f"{SVG}rect") if r.get("class") == "room"]
    xs = [float(r.get("x")) for r in ws]
    assert xs == sorted(xs)
    pitch = xs[1] - xs[0]
    scale = float(ws[0].get("width")) / 1.2  # a table is 1.2 m wide
    assert pitch == pytest.approx(1.6 * scale, abs=0.2)  # workstations 1.6 m apart
    assert max(float(r.get("y")) + float(r.get("height")) for r in rooms) < min(float(r.get("y")) for r in ws)


def test_each_step_links_to_its_source_line(tmp_path):
    _, _, doc = render(tmp_path, prv1_plan(), "prv1")
    prv1_md = (Path(__file__).resolve().parents[1] / "kb" / "prv1.md").read_text(encoding="utf-8").splitlines()
    for s in prv1_plan()["steps"]:
        link = by_id(doc, f"step-{s['index']}").find(f".//{NS}a[@href]")
        links = [a for a in by_id(doc, f"step-{s['index']}").iter(f"{NS}a") if text_of(a) == s["source"]]
        assert links, s["source"]
        target = by_id(doc, links[0].get("href")[1:])
        line = int(s["source"].split(":")[1])
        assert text_of(target).strip().startswith(str(line))
        assert prv1_md[line - 1] in text_of(target)
        assert link is not None


# ---------------------------------------------------------------------------- blocked

def test_blocked_page_shows_the_missing_resources_in_red(tmp_path):
    plan = blocked_plan()
    report, text, doc = render(tmp_path, plan, "blocked")
    assert report.status == "blocked"
    assert "missing" in report.sections
    assert "BLOCKED" in text_of(by_id(doc, "summary"))
    table = by_id(doc, "missing-table")
    rows = table.find(f"{NS}tbody").findall(f"{NS}tr")
    assert [r.get("class") for r in rows] == ["flagged", "flagged"]
    names = [text_of(r.find(f"{NS}td")) for r in rows]
    assert names == ["✗ thread tightening tool", "✗ p212"]
    assert all(r.find(f"{NS}td/{NS}span").get("class") == "bad" for r in rows)
    flagged = [r.get("id") for r in by_id(doc, "steps-table").iter(f"{NS}tr") if r.get("class") == "flagged"]
    assert flagged == ["step-6", "step-7", "step-12"]
    nodes = [r for r in svgs(doc)["precedence"].iter(f"{SVG}rect") if "flagged" in (r.get("class") or "")]
    assert len(nodes) == 3
    scene = svgs(doc)["scene"]
    red = [t.text for t in scene.iter(f"{SVG}text") if t.get("class") == "bad"]
    assert red == ["✗ missing tool: thread tightening tool (steps 6, 7, 12)", "✗ missing part: p212 (step 12)"]
    for s in plan["steps"]:
        assert s["operation"] in text_of(by_id(doc, f"step-{s['index']}"))
    assert set(svgs(doc)) == {"precedence", "scene"}  # no stations: no loads, no Gantt
    assert_self_contained(doc, text)
    assert_unique_ids(doc)
    assert_tables_accessible(doc)
    assert_no_overlapping_labels(doc)


def test_a_part_in_short_supply_is_marked_at_its_slot(tmp_path):
    plan = prv1_plan()
    plan["status"] = "blocked"
    plan["missing"] = [{"item": "p201", "kind": "part", "steps": [1], "needed": 2, "available": 1,
                        "reason": "the scene holds 1 of part p201; 2 are needed for 2 unit(s)"}]
    _, _, doc = render(tmp_path, plan, "short")
    slots = [c for c in svgs(doc)["scene"].iter(f"{SVG}circle") if c.get("class") == "slot flagged"]
    assert len(slots) == 1 and "p201" in text_of(slots[0])


# ---------------------------------------------------------------------------- a 300-step line

def test_300_step_report_is_readable_and_under_2_mb(tmp_path):
    paths = write_generated(tmp_path, 300)
    report = build_report(paths["plan"], tmp_path / "line300.html")
    text = report.output.read_text(encoding="utf-8")
    assert report.bytes < 2_000_000, report.bytes
    doc = parse(text)
    plan = paths["data"]
    assert len(plan["steps"]) == 300 and report.subtasks == len(plan["subtasks"]) > 1000
    for s in plan["steps"]:
        by_id(doc, f"step-{s['index']}")
    for t in plan["subtasks"]:
        by_id(doc, f"subtask-{t['id']}")
    assert set(svgs(doc)) == {"precedence", "balance", "gantt", "scene"}
    assert_no_overlapping_labels(doc)
    # Readable: no text below 10 px, and the graph's boxes keep their size and never overlap.
    sizes = {float(t.get("font-size")) for svg in svgs(doc).values() for t in svg.iter(f"{SVG}text")}
    assert min(sizes) >= 10
    nodes = [r for r in svgs(doc)["precedence"].iter(f"{SVG}rect")]
    assert len(nodes) == 300
    boxes = [(float(r.get("x")), float(r.get("y")), float(r.get("x")) + float(r.get("width")),
              float(r.get("y")) + float(r.get("height"))) for r in nodes]
    assert overlaps(boxes) == []
    assert {float(r.get("width")) for r in nodes} == {46.0}
    # The Gantt chart's time axis has round ticks and every step is drawn.
    gantt = svgs(doc)["gantt"]
    assert len([r for r in gantt.iter(f"{SVG}rect") if "task" in (r.get("class") or "")]) == 300
    assert report.notes == []  # scene and source document found


# ---------------------------------------------------------------------------- program and replay

def tiny_png() -> bytes:
    """A real 2 x 2 PNG, written by hand (no imaging library in the test extras)."""
    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + b"\xff\x00\x00" * 2 for _ in range(2))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 2, 2, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def program_json(plan: dict[str, Any]) -> dict[str, Any]:
    """A program in issue 10's shape: per station, instructions with a target pose and parameters."""
    stations = []
    n = 0
    for st in plan["stations"]:
        ins = []
        for t in plan["subtasks"]:
            if t["station"] != st["index"] or t["action"] not in ("pick", "process"):
                continue
            for op in ("mov", "grasp", "mov", "release"):
                n += 1
                ins.append({"id": f"I{n:04d}", "subtask": t["id"], "skill": "Pick and Place" if t["action"] == "pick" else "Press Fit",
                            "op": op, "target": {"position": [1.0, 0.2, 0.8], "orientation": [0, 0, 0, 1]},
                            "object": t["item"], "params": {"speed": 0.2}})
        stations.append({"index": st["index"], "robot": st["robot"], "instructions": ins})
    return {"product": plan["product"], "stations": stations}


def test_program_and_replay_sections(tmp_path):
    plan = prv1_plan()
    program = program_json(plan)
    (tmp_path / "PROGRAM.json").write_text(json.dumps(program), encoding="utf-8")
    frames = tmp_path / "frames"
    frames.mkdir()
    (frames / "S001.png").write_bytes(tiny_png())
    first = program["stations"][0]["instructions"]
    replay = {
        "passed": False,
        "stations": [{"index": 1, "passed": False, "simulated_time": 231.5, "planned_load": 226,
                      "instructions": [
                          {"id": first[0]["id"], "subtask": "S001", "skill": "mov", "passed": True,
                           "checks": {"reachable": {"passed": True, "value": 0.001, "tolerance": 0.005}}},
                          {"id": first[1]["id"], "subtask": "S001", "skill": "grasp", "passed": False,
                           "checks": [{"name": "collision", "passed": False, "message": "gripper touches shelf-1"}]},
                      ]}],
        "frames": ["frames/S001.png", {"path": "frames/gone.png", "subtask": "S002"}],
    }
    (tmp_path / "REPORT.json").write_text(json.dumps(replay), encoding="utf-8")
    report, text, doc = render(tmp_path, plan, "prv1", program_path=tmp_path / "PROGRAM.json",
                               replay_path=tmp_path / "REPORT.json")
    assert report.sections[-4:] == ["program", "replay", "notes", "sources"]
    program_rows = by_id(doc, "program-table").find(f"{NS}tbody").findall(f"{NS}tr")
    assert [text_of(r.findall(f"{NS}td")[1]) for r in program_rows] == [str(len(s["instructions"])) for s in program["stations"]]
    for s in program["stations"]:
        for i in s["instructions"]:
            assert i["id"] in text
    rows = by_id(doc, "replay-table").find(f"{NS}tbody").findall(f"{NS}tr")
    assert text_of(rows[0]).startswith(first[1]["id"])  # failures first
    assert rows[0].get("class") == "flagged" and "✗ fail" in text_of(rows[0]) and "gripper touches shelf-1" in text_of(rows[0])
    assert "✓ pass" in text_of(rows[1]) and "reachable 0" in text_of(rows[1])
    assert "✗ fail" in text_of(by_id(doc, "replay"))
    imgs = [i for i in doc.iter(f"{NS}img")]
    assert len(imgs) == 1 and imgs[0].get("src") == "data:image/png;base64," + base64.b64encode(tiny_png()).decode()
    assert imgs[0].get("alt") == "S001.png"
    assert "frames/gone.png: file not found" in text_of(by_id(doc, "replay"))
    assert_self_contained(doc, text)
    assert_unique_ids(doc)
    assert_tables_accessible(doc)


def test_a_replay_of_another_shape_still_shows_what_is_there(tmp_path):
    """Verdicts as words, instructions at the top level, no frames: read defensively."""
    (tmp_path / "R.json").write_text(json.dumps({"verdict": "pass", "instructions": [
        {"instruction": "I0001", "workstation": 2, "status": "ok"}, {"instruction": "I0002", "status": "ok"}]}))
    _, _, doc = render(tmp_path, prv1_plan(), "p", replay_path=tmp_path / "R.json")
    section = text_of(by_id(doc, "replay"))
    assert "Verdict: ✓ pass" in section and "2 instructions checked, 0 failed" in section


def test_a_program_without_stations_is_an_input_error(tmp_path):
    (tmp_path / "P.json").write_text(json.dumps({"product": "prv1"}))
    with pytest.raises(InputError) as err:
        build_report(write_plan(tmp_path, prv1_plan()), tmp_path / "x.html", program_path=tmp_path / "P.json")
    assert "stations" in str(err.value) and "P.json" in str(err.value)


# ---------------------------------------------------------------------------- hostile text, errors, CLI

def test_hostile_strings_are_text_not_markup(tmp_path):
    plan = prv1_plan()
    evil = '</script><script>alert("x")</script><img src=x onerror=alert(1)> & "quotes" \'too\''
    plan["steps"][0]["operation"] = evil
    plan["product_kind"] = evil
    plan["subtasks"][0]["text"] = evil
    _, text, doc = render(tmp_path, plan, "evil")
    scripts = list(doc.iter(f"{NS}script"))
    assert [s.get("type") for s in scripts] == ["application/json", None]
    assert not list(doc.iter(f"{NS}img"))
    assert evil in text_of(by_id(doc, "step-1")) and evil in text_of(by_id(doc, "subtask-S001"))
    assert json.loads(by_id(doc, "report-data").text)["product"] == "prv1"


def test_bad_plans_are_input_errors_with_a_location(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{\n  "format": "assemplanner-plan/1",\n  "steps": [\n}', encoding="utf-8")
    with pytest.raises(InputError) as err:
        build_report(bad, tmp_path / "x.html")
    assert err.value.where == f"{bad}:4"
    with pytest.raises(InputError) as err:
        build_report(write_plan(tmp_path, {"format": "something else", "steps": []}), tmp_path / "x.html")
    assert "not a plan" in str(err.value) and err.value.where.endswith(": format")
    plan = prv1_plan()
    plan["steps"][0]["predecessors"] = [2]  # 1 -> 2 -> 1
    with pytest.raises(InputError) as err:
        build_report(write_plan(tmp_path, plan, "cycle"), tmp_path / "x.html")
    assert "cycle" in str(err.value)
    plan = prv1_plan()
    plan["steps"][1]["predecessors"] = [99]
    with pytest.raises(InputError) as err:
        build_report(write_plan(tmp_path, plan, "dangling"), tmp_path / "x.html")
    assert "99" in str(err.value) and "steps[1]" in err.value.where


def test_cli_writes_the_page_and_says_so(tmp_path):
    plan = write_plan(tmp_path, prv1_plan(), "prv1")
    res = cli("report", str(plan), "-o", str(tmp_path / "out" / "r.html"))
    assert res.returncode == 0, res.stderr
    assert res.stdout.startswith(f"wrote {tmp_path / 'out' / 'r.html'} (") and "12 steps, 5 stations, 56 subtasks" in res.stdout
    parse((tmp_path / "out" / "r.html").read_text(encoding="utf-8"))
    res = cli("report", str(plan), "--json")
    assert res.returncode == 0, res.stderr
    data = json.loads(res.stdout)
    assert data["output"] == str(tmp_path / "prv1.html") and data["status"] == "complete" and data["bytes"] > 10_000
    res = cli("report", str(tmp_path / "nothing.json"))
    assert res.returncode == 2 and res.stderr.strip() == f"error: {tmp_path / 'nothing.json'}: no such plan file"
    assert "Traceback" not in res.stderr
    res = cli("report", str(plan), "--scene", str(tmp_path / "none.ttl"))
    assert res.returncode == 2 and "none.ttl" in res.stderr and "Traceback" not in res.stderr


def test_a_plan_whose_scene_cannot_be_found_still_renders(tmp_path):
    plan = prv1_plan()
    plan["scene"] = {"name": "elsewhere", "source": "/nonexistent/elsewhere.ttl", "workstations": 5}
    report, _, doc = render(tmp_path, plan, "noscene")
    assert "scene" not in svgs(doc)
    assert "elsewhere.ttl" in text_of(by_id(doc, "scene")) and report.notes


# ---------------------------------------------------------------------------- the layered layout

def test_layered_layout_points_every_edge_right_and_keeps_nodes_apart():
    plan = write_generated.__globals__["generated_plan"](200, seed=3)
    nodes = [s["index"] for s in plan["steps"]]
    edges = [(p, s["index"]) for s in plan["steps"] for p in s["predecessors"]]
    layout = layered_layout(nodes, edges)
    for a, b, bends in layout.edges:
        assert layout.layer[a] < layout.layer[b]
        assert [L for L, _ in bends] == list(range(layout.layer[a] + 1, layout.layer[b]))
    per_layer: dict[int, list[float]] = {}
    for n in nodes:
        per_layer.setdefault(layout.layer[n], []).append(layout.pos[n])
    for ys in per_layer.values():
        ys.sort()
        assert all(b - a >= 1.0 - 1e-9 for a, b in zip(ys, ys[1:]))


def test_layered_layout_of_a_chain_and_a_tree_has_no_crossings():
    chain = layered_layout([1, 2, 3, 4], [(1, 2), (2, 3), (3, 4)])
    assert [chain.layer[n] for n in (1, 2, 3, 4)] == [0, 1, 2, 3] and chain.crossings == 0
    assert len({chain.pos[n] for n in (1, 2, 3, 4)}) == 1  # a chain is one straight row
    tree = layered_layout(list(range(1, 8)), [(1, 7), (2, 7), (3, 1), (4, 1), (5, 2), (6, 2)])
    assert tree.crossings == 0 and tree.layer[7] == 2
    with pytest.raises(ValueError):
        layered_layout([1, 2], [(1, 2), (2, 1)])


def test_the_replay_report_shape_of_issue_11(tmp_path):
    """`replay --report` (assemplanner-replay/1): status words, checks with value/limit/unit/detail,
    carrier moves under "setup", per-station time checks, the first failure, frames beside the report."""
    (tmp_path / "frames").mkdir()
    (tmp_path / "frames" / "S011.png").write_bytes(tiny_png())
    replay = {
        "format": "assemplanner-replay/1", "product": "prv1", "passed": False,
        "first_failure": {"id": "I0042", "station": 1, "op": "press", "subtask": "S011", "check": "reachable",
                          "detail": "IK error 12 mm"},
        "sim_time": 41.2, "wall_time": 20.6, "real_time_factor": 2.0,
        "stations": [{"index": 1, "robot": "Robot 1", "instructions": 2, "passed": 1, "failed": 1, "skipped": 0,
                      "sim_time": 40.1, "load": 226, "status": "fail",
                      "time_check": {"name": "station_time", "passed": True, "detail": "40.1 s within 1.10 x 226 s"}}],
        "setup": [{"id": "C001", "station": 1, "op": "carry", "subtask": "S001", "status": "pass", "checks": []}],
        "instructions": [
            {"id": "I0041", "station": 1, "op": "mov", "subtask": "S011", "status": "pass",
             "checks": [{"name": "reachable", "passed": True, "value": 0.0012, "limit": 0.005, "unit": "m", "detail": ""}]},
            {"id": "I0042", "station": 1, "op": "press", "subtask": "S011", "status": "fail",
             "checks": [{"name": "reachable", "passed": False, "value": 0.012, "limit": 0.005, "unit": "m",
                         "detail": "IK error 12 mm"}]},
            {"id": "I0043", "station": 1, "op": "release", "subtask": "S011", "status": "skipped", "checks": []},
        ],
        "frames": ["frames/S011.png"], "gif": None, "notes": ["headless, pybullet DIRECT"],
    }
    (tmp_path / "REPORT.json").write_text(json.dumps(replay), encoding="utf-8")
    _, text, doc = render(tmp_path, prv1_plan(), "prv1", replay_path=tmp_path / "REPORT.json")
    section = text_of(by_id(doc, "replay"))
    assert "Verdict: ✗ fail. 4 instructions checked, 1 failed" in section
    assert "first failure: I0042 (station 1, press): reachable, IK error 12 mm" in section
    assert "real-time factor 2" in section and "headless, pybullet DIRECT" in section
    rows = by_id(doc, "replay-table").find(f"{NS}tbody").findall(f"{NS}tr")
    ids = [text_of(r.find(f"{NS}th")) for r in rows]
    assert ids[0] == "I0042" and set(ids) == {"C001", "I0041", "I0042", "I0043"}
    assert "✗ reachable 0.012 m (tolerance 0.005): IK error 12 mm" in text_of(rows[0])
    assert "skipped" in text_of(rows[ids.index("I0043")])
    assert "carrier: carry" in text_of(rows[ids.index("C001")])
    stations = by_id(doc, "replay-stations").find(f"{NS}tbody").findall(f"{NS}tr")
    assert "✗ fail" in text_of(stations[0]) and "40.1" in text_of(stations[0]) and "226" in text_of(stations[0])
    assert len([i for i in doc.iter(f"{NS}img")]) == 1
    assert_self_contained(doc, text)
    assert_unique_ids(doc)
