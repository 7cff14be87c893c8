"""The report: one self-contained static HTML page of a plan (the paper's web interface, Fig. 6).

`build_report` reads a plan JSON (docs/plan-format.md) and, when given, the robot programs
(`skills map`, issue 10) and the replay report (`replay --report`, issue 11), finds the scene
and the source documents the plan names, and writes the page; `render` is the pure part
(dicts in, HTML out). The charts are SVG drawn here (`charts`), the precedence graph with a
layered layout of our own (`graph`; docs/report.md says why not graphviz). This layer reads
JSON and the scene file; it imports no planner, skills or simulation code.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from assemplanner.errors import InputError
from assemplanner.report.inputs import check_plan, program_view, read_json, replay_view

WHOLE_DOCUMENT_LINES = 400  # a longer source document shows only the cited lines and their neighbours
CONTEXT = 2


@dataclass
class Report:
    """What `build_report` wrote."""

    output: Path
    bytes: int
    steps: int
    stations: int
    subtasks: int
    status: str
    scene: Optional[str]
    sections: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {"output": str(self.output), "bytes": self.bytes, "steps": self.steps, "stations": self.stations,
                "subtasks": self.subtasks, "status": self.status, "scene": self.scene, "sections": self.sections,
                "notes": self.notes}


def render(plan: dict[str, Any], **kw: Any) -> str:
    from assemplanner.report.page import render as _render

    return _render(plan, **kw)


def find_scene(plan: dict[str, Any], scene_file: Optional[Path], plan_dir: Path) -> tuple[Optional[dict[str, Any]], str]:
    """The scene to draw, as `Scene.to_dict()`, and a note on where it came from (or why none)."""
    from assemplanner.scene import DEFAULT_SCENE, load_scene, packaged_scenes_dir

    info = plan.get("scene") if isinstance(plan.get("scene"), dict) else {}
    if isinstance(info.get("rooms"), list) and isinstance(info.get("workstations"), list):
        return info, ""
    if scene_file is not None:
        return load_scene(Path(scene_file)).to_dict(), ""
    source = info.get("source")
    candidates = []
    if isinstance(source, str) and source:
        p = Path(source)
        candidates += [p] if p.is_absolute() else [plan_dir / p, p]
    name = info.get("name")
    if name:
        packaged = packaged_scenes_dir() / f"{name}.ttl"
        candidates.append(packaged)
    for c in candidates:
        if c.is_file():
            scene = load_scene(c).to_dict()
            note = "" if not name or scene.get("name") == name else \
                f"The plan names scene {name!r}; the file read ({c}) holds {scene.get('name')!r}."
            return scene, note
    if not info:
        return None, "the plan names no scene"
    return None, (f"the scene file {source or name!r} was not found (pass --scene FILE; the packaged scene is "
                  f"{DEFAULT_SCENE})")


def find_sources(plan: dict[str, Any], kb_dir: Optional[Path], plan_dir: Path) -> dict[str, dict[str, Any]]:
    """The source documents the steps cite ("prv1.md:9"): their lines, keyed by document name."""
    cited: dict[str, set[int]] = {}
    for s in plan.get("steps") or []:
        src = s.get("source") if isinstance(s, dict) else None
        if isinstance(src, str) and ":" in src:
            doc, _, line = src.rpartition(":")
            if line.isdigit():
                cited.setdefault(doc, set()).add(int(line))
    if not cited:
        return {}
    folders: list[Path] = []
    if kb_dir is not None:
        folders.append(Path(kb_dir))
    if isinstance(plan.get("kb"), str) and plan["kb"]:
        folders.append(Path(plan["kb"]))
    folders.append(plan_dir)
    try:
        from assemplanner.knowledge.store import packaged_kb_dir

        folders.append(packaged_kb_dir())
    except InputError:
        pass
    out: dict[str, dict[str, Any]] = {}
    for doc, lines in cited.items():
        path = next((f / doc for f in ([Path()] if Path(doc).is_absolute() else folders) if (f / doc).is_file()), None)
        if path is None:
            continue
        try:
            text = path.read_text(encoding="utf-8", errors="replace").splitlines()
        except OSError:
            continue
        if len(text) <= WHOLE_DOCUMENT_LINES:
            keep = range(1, len(text) + 1)
        else:
            keep = sorted({n for c in lines for n in range(c - CONTEXT, c + CONTEXT + 1) if 1 <= n <= len(text)})
        out[doc] = {"path": str(path.resolve()), "url": path.resolve().as_uri(),
                    "lines": {n: text[n - 1] for n in keep}, "cited": {n for n in lines if 1 <= n <= len(text)}}
    return out


def build_report(plan_path: Path, output: Path, *, program_path: Optional[Path] = None,
                 replay_path: Optional[Path] = None, scene_file: Optional[Path] = None,
                 kb_dir: Optional[Path] = None, plan: Optional[dict[str, Any]] = None) -> Report:
    """Read the plan (or take `plan` already read from `plan_path`), write the page to `output`."""
    from assemplanner import __version__

    plan_path = Path(plan_path)
    if plan is None:
        plan = read_json(plan_path, "plan")
    plan = check_plan(plan, str(plan_path))
    plan_dir = plan_path.resolve().parent
    scene, scene_note = find_scene(plan, scene_file, plan_dir)
    program = None
    if program_path is not None:
        program = program_view(read_json(Path(program_path), "program"), str(program_path))
    replay = None
    if replay_path is not None:
        replay = replay_view(read_json(Path(replay_path), "replay report"), str(replay_path),
                             Path(replay_path).resolve().parent)
    sources = find_sources(plan, kb_dir, plan_dir)
    try:
        text = render(plan, plan_name=plan_path.name, scene=scene, scene_note=scene_note, sources=sources,
                      program=program, replay=replay, version=__version__)
    except ValueError as exc:  # a cycle in the precedence graph
        raise InputError(str(exc), f"{plan_path}: steps") from None
    output = Path(output)
    try:
        output.parent.mkdir(parents=True, exist_ok=True)
        output.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise InputError(f"cannot write the report: {exc.strerror or exc}", str(output)) from None
    import re

    sections = re.findall(r'<section id="([^"]+)"', text)
    notes = [scene_note] if scene_note else []
    cited = {s.get("source", "").rpartition(":")[0] for s in plan["steps"] if s.get("source")}
    notes += [f"source document {d} not found (steps link to no line; pass --kb DIR)" for d in sorted(cited - set(sources)) if d]
    return Report(output=output, bytes=len(text.encode("utf-8")), steps=len(plan["steps"]),
                  stations=len(plan.get("stations") or []), subtasks=len(plan.get("subtasks") or []),
                  status=str(plan.get("status") or ""), scene=(scene or {}).get("name"), sections=sections, notes=notes)
