"""End to end: the planner's real plans (`assemplanner plan`) rendered by `report` and by `plan --html`."""

from __future__ import annotations

import json
from pathlib import Path

from assemplanner.scene import load_scene
from assemplanner.scene.model import item_key
from assemplanner.scene.rdf import write
from kbtools import cli
from test_report import NS, SVG, assert_no_overlapping_labels, assert_self_contained, assert_tables_accessible, \
    assert_unique_ids, by_id, parse, svgs, text_of
from test_report_fixtures import prv1_plan


def test_the_fixture_passes_the_real_plan_checker(tmp_path):
    plan = tmp_path / "prv1.json"
    plan.write_text(json.dumps(prv1_plan()), encoding="utf-8")
    res = cli("check", str(plan), "--json")
    assert res.returncode == 0, res.stdout + res.stderr
    assert json.loads(res.stdout)["valid"] is True


def test_plan_html_writes_the_report_of_the_real_prv1_plan(tmp_path):
    res = cli("plan", "assemble one valve", "-o", str(tmp_path / "plan.json"), "--html", str(tmp_path / "plan.html"), "--json")
    assert res.returncode == 0, res.stderr
    plan = json.loads((tmp_path / "plan.json").read_text(encoding="utf-8"))
    text = (tmp_path / "plan.html").read_text(encoding="utf-8")
    doc = parse(text)
    assert set(svgs(doc)) == {"precedence", "balance", "gantt", "scene"}
    for s in plan["steps"]:
        row = by_id(doc, f"step-{s['index']}")
        assert s["operation"] in text_of(row)
        # The planner writes "prv1.md:9"; the page links the step to that line of the document.
        link = [a for a in row.iter(f"{NS}a") if a.get("href", "").startswith("#src-")]
        assert link and text_of(link[0]) == s["source"]  # "prv1.md:9", as docs/plan-format.md says
        assert s["operation"] in text_of(by_id(doc, link[0].get("href")[1:]))
    for t in plan["subtasks"]:
        assert t["text"] in text_of(by_id(doc, f"subtask-{t['id']}"))
    assert "proven optimal" in text_of(by_id(doc, "balance"))
    assert_self_contained(doc, text)
    assert_unique_ids(doc)
    assert_tables_accessible(doc)
    assert_no_overlapping_labels(doc)
    # The same page from the saved plan with `assemplanner report`.
    res = cli("report", str(tmp_path / "plan.json"), "-o", str(tmp_path / "again.html"))
    assert res.returncode == 0, res.stderr
    again = (tmp_path / "again.html").read_text(encoding="utf-8")
    assert again.count("<tr") == text.count("<tr")


def test_a_real_blocked_plan_gets_its_page_with_the_missing_in_red(tmp_path):
    scene = load_scene()
    scene.stock = [s for s in scene.stock if item_key(s.item) not in {"thread tightening tool", "p212"}]
    write(scene, tmp_path / "lacking.ttl")
    res = cli("plan", "assemble one valve", "--scene", str(tmp_path / "lacking.ttl"), "-o", str(tmp_path / "plan.json"),
              "--html", str(tmp_path / "plan.html"))
    assert res.returncode == 1 and "blocked" in res.stderr
    plan = json.loads((tmp_path / "plan.json").read_text(encoding="utf-8"))
    assert plan["status"] == "blocked"
    doc = parse((tmp_path / "plan.html").read_text(encoding="utf-8"))
    rows = by_id(doc, "missing-table").find(f"{NS}tbody").findall(f"{NS}tr")
    assert [text_of(r.find(f"{NS}td")) for r in rows] == [f"✗ {m['item']}" for m in plan["missing"]]
    # The stations whose steps need a missing item are outlined in red in the scene.
    station_of = {i: st["index"] for st in plan["stations"] for i in st["steps"]}
    lacking = {station_of[s] for m in plan["missing"] for s in m["steps"] if s in station_of}
    outlined = [r for r in svgs(doc)["scene"].iter(f"{SVG}rect") if r.get("class") == "ws-flag"]
    assert len(outlined) == len(lacking) > 0
    labels = {t.text for t in svgs(doc)["scene"].iter(f"{SVG}text") if t.get("class") == "bad"}
    assert {f"WS {k} ✗" for k in lacking} <= labels
    for s in plan["steps"]:
        by_id(doc, f"step-{s['index']}")
    assert_no_overlapping_labels(doc)


def test_report_finds_the_documents_of_a_kb_folder(tmp_path):
    kb = tmp_path / "kb"
    kb.mkdir()
    src = Path(__file__).resolve().parents[1] / "kb" / "prv1.md"
    (kb / "valve.md").write_text(src.read_text(encoding="utf-8"), encoding="utf-8")
    res = cli("plan", "assemble one valve", "--kb", str(kb), "--scene", str(load_scene().source),
              "-o", str(tmp_path / "plan.json"))
    assert res.returncode == 0, res.stderr
    res = cli("report", str(tmp_path / "plan.json"), "-o", str(tmp_path / "r.html"), "--json")
    assert res.returncode == 0, res.stderr
    assert json.loads(res.stdout)["notes"] == []
    doc = parse((tmp_path / "r.html").read_text(encoding="utf-8"))
    assert "valve.md:9" in text_of(by_id(doc, "step-1"))


def test_plan_program_and_html_put_the_real_programs_on_the_page(tmp_path):
    res = cli("plan", "assemble one valve", "-o", str(tmp_path / "plan.json"), "--program", str(tmp_path / "prog.json"),
              "--html", str(tmp_path / "plan.html"))
    assert res.returncode == 0, res.stderr
    program = json.loads((tmp_path / "prog.json").read_text(encoding="utf-8"))
    text = (tmp_path / "plan.html").read_text(encoding="utf-8")
    doc = parse(text)
    rows = by_id(doc, "program-table").find(f"{NS}tbody").findall(f"{NS}tr")
    assert [text_of(r.findall(f"{NS}td")[1]) for r in rows] == [str(len(s["instructions"])) for s in program["stations"]]
    for s in program["stations"]:
        for i in s["instructions"]:
            assert f"<th scope=\"row\">{i['id']}</th>" in text
    summary = text_of(by_id(doc, "program"))
    r = program["redundancy"]
    assert f"saved {r['saved']} steps ({r['before']} → {r['after']})" in summary
    assert_unique_ids(doc)
    assert_self_contained(doc, text)


def test_a_real_replay_with_frames_and_gif_on_the_page(tmp_path):
    """plan -> skills program -> pybullet replay (--report, --frames, --gif) -> report --program --replay."""
    res = cli("plan", "assemble one valve", "-o", "plan.json", "--program", "program.json", cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    res = cli("replay", "program.json", "--report", "r.json", "--frames", "frames", "--gif", "run.gif", cwd=tmp_path,
              timeout=600)
    assert res.returncode == 0, res.stdout + res.stderr
    replay = json.loads((tmp_path / "r.json").read_text(encoding="utf-8"))
    res = cli("report", "plan.json", "--program", "program.json", "--replay", "r.json", "-o", "out/full.html",
              cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    text = (tmp_path / "out" / "full.html").read_text(encoding="utf-8")
    doc = parse(text)
    section = text_of(by_id(doc, "replay"))
    assert section.count("✓ pass") >= len(replay["instructions"]) and "✗ fail" not in section
    rows = by_id(doc, "replay-table").find(f"{NS}tbody").findall(f"{NS}tr")
    assert len(rows) == len(replay["instructions"]) + len(replay["setup"])
    for v in replay["instructions"]:
        assert f"<th scope=\"row\">{v['id']}</th>" in text
    imgs = list(doc.iter(f"{NS}img"))
    assert imgs and all(i.get("src").startswith("data:image/") for i in imgs)
    assert imgs[0].get("src").startswith("data:image/gif;base64,")  # the animation first, then the frames
    assert len(imgs) + text.count("not embedded") >= 1 + len(replay["frames"])
    assert_self_contained(doc, text)
    assert_unique_ids(doc)
