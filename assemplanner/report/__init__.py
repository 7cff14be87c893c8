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


DOCUMENT_SUFFIXES = (".md", ".markdown", ".txt", ".csv", ".tsv", ".json", ".yaml", ".yml")
MAX_DOCUMENT_BYTES = 2_000_000


def _cited(plan: dict[str, Any]) -> dict[int, tuple[Optional[str], int]]:
    """Each step's source as (document or None, line): "prv1.md:9" (docs/plan-format.md) or "line 9"."""
    import re

    out: dict[int, tuple[Optional[str], int]] = {}
    for s in plan.get("steps") or []:
        src = s.get("source") if isinstance(s, dict) else None
        if not isinstance(src, str):
            continue
        m = re.fullmatch(r"\s*(?:(.+?):|line\s+)(\d+)\s*", src)
        if m:
            out[s["index"]] = (m.group(1), int(m.group(2)))
    return out


def _folders(plan: dict[str, Any], kb_dir: Optional[Path], plan_dir: Path) -> list[Path]:
    folders: list[Path] = []
    if kb_dir is not None:
        folders.append(Path(kb_dir))
    kb = plan.get("kb")
    if isinstance(kb, str) and kb and "://" not in kb:
        p = Path(kb)
        folders += [p, p.parent] if p.name == "store" else [p]  # a local store lives in DIR/store
    folders.append(plan_dir)
    try:
        from assemplanner.knowledge.store import packaged_kb_dir

        folders.append(packaged_kb_dir())
    except InputError:
        pass
    return [f for f in dict.fromkeys(folders) if f.is_dir()]


def _read_lines(path: Path) -> Optional[list[str]]:
    try:
        if path.stat().st_size > MAX_DOCUMENT_BYTES:
            return None
        return path.read_text(encoding="utf-8", errors="replace").splitlines()
    except OSError:
        return None


def _matches(lines: list[str], steps: dict[int, dict[str, Any]], cited: dict[int, int]) -> int:
    """Steps whose cited line of this document names the step's operation."""
    score = 0
    for i, line in cited.items():
        op = str(steps.get(i, {}).get("operation") or "").casefold()
        if op and 1 <= line <= len(lines) and op in lines[line - 1].casefold():
            score += 1
    return score


def find_sources(plan: dict[str, Any], kb_dir: Optional[Path], plan_dir: Path
                 ) -> tuple[dict[str, dict[str, Any]], dict[int, tuple[str, int]]]:
    """The source documents the steps cite, and each step's (document, line).

    A source that names its document ("prv1.md:9") is looked up in the knowledge-base folders;
    one that gives only a line ("line 9") is matched to the document, among those folders,
    whose cited lines name the steps' operations (the product's own process document).
    """
    cited = _cited(plan)
    if not cited:
        return {}, {}
    folders = _folders(plan, kb_dir, plan_dir)
    steps = {s["index"]: s for s in plan.get("steps") or []}
    docs: dict[str, tuple[Path, list[str]]] = {}
    links: dict[int, tuple[str, int]] = {}
    for doc in sorted({d for d, _ in cited.values() if d}):
        path = Path(doc) if Path(doc).is_absolute() else next((f / doc for f in folders if (f / doc).is_file()), None)
        lines = _read_lines(path) if path is not None else None
        if lines is not None:
            docs[doc] = (path, lines)
    bare = {i: line for i, (d, line) in cited.items() if not d}
    if bare:
        best: Optional[tuple[int, str, Path, list[str]]] = None
        for folder in folders:
            for path in sorted(folder.iterdir()):
                if not (path.is_file() and path.suffix.lower() in DOCUMENT_SUFFIXES):
                    continue
                lines = _read_lines(path)
                if lines is None:
                    continue
                score = _matches(lines, steps, bare)
                if score and (best is None or score > best[0]):
                    best = (score, path.name, path, lines)
        if best is not None and best[0] * 2 >= len(bare):
            docs.setdefault(best[1], (best[2], best[3]))
            for i, line in bare.items():
                links[i] = (best[1], line)
    for i, (d, line) in cited.items():
        if d and d in docs:
            links[i] = (d, line)
    out: dict[str, dict[str, Any]] = {}
    for doc, (path, lines) in docs.items():
        wanted = {line for d, line in links.values() if d == doc and 1 <= line <= len(lines)}
        if len(lines) <= WHOLE_DOCUMENT_LINES:
            keep = range(1, len(lines) + 1)
        else:
            keep = sorted({n for c in wanted for n in range(c - CONTEXT, c + CONTEXT + 1) if 1 <= n <= len(lines)})
        out[doc] = {"path": str(path.resolve()), "url": path.resolve().as_uri(),
                    "lines": {n: lines[n - 1] for n in keep}, "cited": wanted}
    links = {i: v for i, v in links.items() if v[1] in out[v[0]]["cited"]}
    return out, links


def build_report(plan_path: Optional[Path], output: Path, *, program_path: Optional[Path] = None,
                 replay_path: Optional[Path] = None, scene_file: Optional[Path] = None,
                 kb_dir: Optional[Path] = None, plan: Optional[dict[str, Any]] = None) -> Report:
    """Read the plan at `plan_path` (or take `plan`, already in memory), write the page to `output`."""
    from assemplanner import __version__

    if plan is None:
        if plan_path is None:
            raise InputError("no plan to report on")
        plan = read_json(Path(plan_path), "plan")
    where = str(plan_path) if plan_path is not None else "plan"
    plan = check_plan(plan, where)
    plan_dir = Path(plan_path).resolve().parent if plan_path is not None else Path.cwd()
    plan_name = Path(plan_path).name if plan_path is not None else f"the plan of \"{plan.get('instruction', '')}\""
    scene, scene_note = find_scene(plan, scene_file, plan_dir)
    program = None
    if program_path is not None:
        program = program_view(read_json(Path(program_path), "program"), str(program_path))
    replay = None
    if replay_path is not None:
        replay = replay_view(read_json(Path(replay_path), "replay report"), str(replay_path),
                             Path(replay_path).resolve().parent)
    sources, links = find_sources(plan, kb_dir, plan_dir)
    try:
        text = render(plan, plan_name=plan_name, scene=scene, scene_note=scene_note, sources=sources, links=links,
                      program=program, replay=replay, version=__version__)
    except ValueError as exc:  # a cycle in the precedence graph
        raise InputError(str(exc), f"{where}: steps") from None
    output = Path(output)
    try:
        output.parent.mkdir(parents=True, exist_ok=True)
        output.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise InputError(f"cannot write the report: {exc.strerror or exc}", str(output)) from None
    import re

    sections = re.findall(r'<section id="([^"]+)"', text)
    notes = [scene_note] if scene_note else []
    unlinked = sorted(set(_cited(plan)) - set(links))
    if unlinked:
        notes.append(f"{len(unlinked)} step(s) cite a source line in no document found (steps {unlinked[0]}"
                     f"{'…' if len(unlinked) > 1 else ''}); pass --kb DIR with the process documents")
    return Report(output=output, bytes=len(text.encode("utf-8")), steps=len(plan["steps"]),
                  stations=len(plan.get("stations") or []), subtasks=len(plan.get("subtasks") or []),
                  status=str(plan.get("status") or ""), scene=(scene or {}).get("name"), sections=sections, notes=notes)
