"""`bench plan`: the paper's Table 4 and Table 5 (§4.3), scored by `assemplanner check`.

Cases: every product of the paper's two documents (19 connectors, 19 valves) with a scene
generated to hold its resources, and prv1 on the packaged valve cell as the toolkit's own
"assemble one valve"; plus instructions that must be refused (ambiguous, unknown, blocked).
The paper's experts judged plans by hand; here every plan goes through the same checker, and
the figures are micro-averages over all plans (a task is correct only when its whole plan is).
Ablations (Table 5) remove the knowledge, scene or balance tools from the agent.
"""

from __future__ import annotations

import shutil
import statistics
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional

from assemplanner.errors import AssemPlannerError, InputError

# The paper's Table 4 (two-shot, expert-judged), as the issue quotes it.
PAPER_TABLE4 = {"policy": "paper (GPT-4, two-shot, expert-judged)", "task": 0.6842, "subtask": 0.9722,
                "location": 0.9646, "object": 0.8694}
ABLATIONS = {"full": {}, "no-knowledge": {"use_knowledge": False}, "no-scene": {"use_scene": False},
             "no-balance": {"use_balance": False}}
STATIONS = 5


def paper_data(explicit: Optional[Path] = None) -> Path:
    """The paper's released documents: --data, else the packaged benchmark data (assemplanner.bench.data)."""
    from assemplanner.bench.data import data_dir

    folder = Path(explicit) if explicit is not None else data_dir() / "assemplanner-paper"
    if not ((folder / "QA" / "data_valve.txt").is_file() and (folder / "QA" / "data_connector.txt").is_file()):
        raise InputError(f"the paper's documents are not in {folder} (pass --data DIR, the folder that holds "
                         "QA/data_valve.txt)", "--data")
    return folder


@dataclass
class Case:
    name: str
    instruction: str
    kb: str  # "paper" | "default"
    expect: str  # "complete" | "ambiguous" | "unknown" | "blocked"
    scene: str = "generated"  # generated | valve_cell | lacking
    outcome: str = ""
    detail: str = ""
    plan: Optional[dict[str, Any]] = None
    check: Optional[dict[str, Any]] = None
    seconds: float = 0.0

    @property
    def right(self) -> bool:
        return self.outcome == self.expect and (self.expect != "complete" or bool(self.check and self.check["valid"]))

    def to_dict(self) -> dict[str, Any]:
        d = {"name": self.name, "instruction": self.instruction, "expect": self.expect, "outcome": self.outcome,
             "right": self.right, "scene": self.scene, "detail": self.detail, "seconds": round(self.seconds, 4)}
        if self.plan:
            d.update({"product": self.plan["product"], "cycle_time": self.plan["cycle_time"],
                      "lower_bound": self.plan["lower_bound"], "optimal": self.plan["optimal"],
                      "subtasks": len(self.plan["subtasks"]), "estimated_times": self.plan["estimated_times"]})
        if self.check:
            d["check"] = {k: self.check[k] for k in ("valid", "subtask", "location", "object")}
        return d


@dataclass
class Result:
    rows: list[dict[str, Any]] = field(default_factory=list)  # Table 4/5 rows
    cases: dict[str, list[Case]] = field(default_factory=dict)
    paper_scene: dict[str, Any] = field(default_factory=dict)  # the valves on the paper's own scene
    seconds: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        return {"table": self.rows, "paper": PAPER_TABLE4, "seconds": round(self.seconds, 3),
                "paper_scene": self.paper_scene,
                "cases": {k: [c.to_dict() for c in v] for k, v in self.cases.items()}}


def cases(paper_kb: Any) -> list[Case]:
    out = []
    for p in paper_kb.products():
        out.append(Case(p["id"], f"assemble one {p['kind']} {p['id']}".replace("  ", " "), "paper", "complete"))
    out.append(Case("prv1", "assemble one valve", "default", "complete", scene="valve_cell"))
    out.append(Case("ambiguous", "assemble one valve", "paper", "ambiguous"))
    out.append(Case("unknown", "assemble the ball valve BV40", "paper", "unknown"))
    out.append(Case("blocked", "assemble connector cm1", "paper", "blocked", scene="lacking"))
    return out


def run(data: Optional[Path] = None, *, policy: str = "rules", model: Optional[str] = None, shots: int = 0,
        ablations: bool = True, time_limit: float = 10.0, work: Optional[Path] = None,
        only: Optional[list[str]] = None, paper_scene: bool = True,
        progress: Optional[Callable[[str], None]] = None) -> Result:
    """Plan and score every case (`only`: the cases with these names); the paper-scene part uses the rules policy."""
    from assemplanner.knowledge.store import default_home, open_knowledge_base
    from assemplanner.plan.agent import Refusal, Request
    from assemplanner.plan.checker import check_plan
    from assemplanner.plan.planner import make_plan
    from assemplanner.plan.scenes import generate_scene
    from assemplanner.scene import load_scene

    started = time.perf_counter()
    source = paper_data(data)
    folder = Path(work) if work else default_home() / "bench-plan" / "kb"
    folder.mkdir(parents=True, exist_ok=True)
    for name in ("data_valve.txt", "data_connector.txt"):
        target = folder / name
        src = source / "QA" / name
        if not target.exists() or target.read_bytes() != src.read_bytes():
            shutil.copyfile(src, target)
    result = Result()
    with open_knowledge_base(kb_dir=folder) as paper_kb, open_knowledge_base() as default_kb:
        bases = {"paper": paper_kb, "default": default_kb}
        valve_cell = load_scene()
        products: dict[tuple[str, str], Any] = {}

        def scene_for(case: Case):
            if case.scene == "valve_cell":
                return valve_cell
            if case.expect in ("ambiguous", "unknown"):
                return valve_cell  # refused before any scene is read
            pid = case.name if case.scene == "generated" else "cm1"
            key = (case.kb, pid)
            if key not in products:
                products[key] = bases[case.kb].load_product(pid)
            scene = generate_scene([products[key]], STATIONS, f"bench-{pid}")
            if case.scene == "lacking":
                tools = [s for s in scene.stock if s.kind == "tool"]
                scene.stock = [s for s in scene.stock if s is not tools[0]]
            return scene

        variants = ABLATIONS if ablations else {"full": {}}
        for variant, switches in variants.items():
            rows = [c for c in cases(paper_kb) if not only or c.name in only]
            if not rows:
                raise InputError(f"no case is named {', '.join(only or [])} (cases: the product IDs, prv1, "
                                 "ambiguous, unknown, blocked)", "--case")
            for case in rows:
                if progress:
                    progress(f"{variant}: {case.name}")
                t0 = time.perf_counter()
                scene = scene_for(case)
                try:
                    outcome = make_plan(Request(case.instruction), bases[case.kb], scene, policy=policy, model=model,
                                        shots=shots, kb_dir=folder if case.kb == "paper" else None,
                                        time_limit=time_limit, **switches)
                    case.plan = outcome.plan
                    # Scored against the full knowledge base and scene, whatever the agent had.
                    product = bases[case.kb].load_product(case.plan["product"])
                    case.check = check_plan(case.plan, product, scene)
                    case.outcome = case.plan["status"]
                    case.detail = "; ".join(case.plan["conflicts"] + [f"missing {m['item']}" for m in case.plan["missing"]])
                except Refusal as exc:
                    case.outcome = "ambiguous" if "could mean" in exc.message else "unknown"
                    case.detail = exc.message
                except AssemPlannerError as exc:
                    case.outcome = "error"
                    case.detail = str(exc)
                case.seconds = time.perf_counter() - t0
            result.cases[variant] = rows
            reference = {c.name: c.plan["cycle_time"] for c in result.cases["full"] if c.plan and c.plan["optimal"]}
            result.rows.append(_row(f"{policy}" + ("" if variant == "full" else f" --{variant}"), rows, reference))
        if paper_scene:
            result.paper_scene = _on_paper_scene(source, paper_kb, default_kb, time_limit, folder)
    result.seconds = time.perf_counter() - started
    return result


def _on_paper_scene(source: Path, paper_kb: Any, default_kb: Any, time_limit: float, folder: Path) -> dict[str, Any]:
    """Plan every valve on the paper's released scene graph (imported) with the rules policy: what does it lack?"""
    from collections import Counter

    from assemplanner.plan.agent import Request
    from assemplanner.plan.planner import make_plan
    from assemplanner.plan.scenes import catalogue
    from assemplanner.scene.importer import import_file

    path = source / "React" / "scene_graph.json"
    if not path.is_file():
        return {"error": f"{path} not found"}
    valves = [(paper_kb, p["id"]) for p in paper_kb.products() if "valve" in (p.get("kind") or "")]
    valves.append((default_kb, "prv1"))
    products = [kb.load_product(pid) for kb, pid in valves]
    scene, report = import_file(path, catalogue(products), name="paper-scene", stations=STATIONS)
    rows = []
    lacking: Counter = Counter()
    for (kb, pid), product in zip(valves, products):
        plan = make_plan(Request(f"assemble {pid}"), kb, scene, kb_dir=folder if kb is paper_kb else None,
                         time_limit=time_limit).plan
        for m in plan["missing"]:
            lacking[f"{m['kind']} {m['item']}"] += 1
        rows.append({"product": pid, "status": plan["status"], "valid": plan["check"]["valid"],
                     "missing": [f"{m['kind']} {m['item']}" for m in plan["missing"]]})
    return {"scene": str(path), "import": report.to_dict()["counts"], "unmapped": [u.get("name") for u in report.unmapped],
            "plans": rows, "complete": sum(1 for r in rows if r["status"] == "complete"),
            "most_lacking": lacking.most_common(8)}


def _row(name: str, rows: list[Case], optimum: dict[str, float]) -> dict[str, Any]:
    plans = [c for c in rows if c.expect == "complete"]
    refusals = [c for c in rows if c.expect != "complete"]

    def micro(key: str) -> Optional[float]:
        ok = total = 0
        for c in plans:
            if c.check is None:
                total += 1  # no plan at all: nothing of it is correct
                continue
            a, b = c.check["counts"][key]
            ok, total = ok + a, total + b
        return ok / total if total else None

    optimal = [c for c in plans if c.plan and c.plan["optimal"]]
    # Cycle time against the full agent's proven optimum for the same product.
    ratios = [c.plan["cycle_time"] / optimum[c.name] for c in plans
              if c.plan and c.plan.get("cycle_time") and optimum.get(c.name)]
    return {
        "policy": name,
        "products": len(plans),
        "task": sum(1 for c in plans if c.right) / len(plans) if plans else None,
        "subtask": micro("subtask"),
        "location": micro("location"),
        "object": micro("object"),
        "optimal": len(optimal) / len(plans) if plans else None,
        "ct_over_optimum": statistics.mean(ratios) if ratios else None,
        "refusals_right": sum(1 for c in refusals if c.right),
        "refusals": len(refusals),
        "median_seconds": statistics.median(c.seconds for c in rows) if rows else None,
    }
