"""Skill mapping on real plans: instruction counts before and after the redundancy removal, per product.

Products: prv1 on the packaged valve cell ("assemble one valve"), and every product of the
paper's two documents (19 connectors, 19 valves) on a scene generated to hold its resources,
5 stations: the cases of `bench plan`. Each is planned by the planner (rules policy), mapped
to robot programs, exported to Cypher (kuzu dialect) and loaded into LadybugDB, where the
node and relationship counts and each station's instruction order are compared with the
program JSON. Reports per product: subtasks, skills used, instructions before / after the
removal and what it removed; whether every subtask mapped, every instruction has its
parameters, and the round trip matched.

Usage: python benchmarks/bench_skills.py [PAPER_DATA_DIR]   (writes benchmarks/results/skills.json and skills.txt)
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent
DATA = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "data" / "assemplanner-paper"
STATIONS = 5


def round_trip(program: dict) -> bool:
    from assemplanner.skills.cypher import load_into_kuzu, open_engine, program_cypher

    _db, conn = open_engine()
    load_into_kuzu(program_cypher(program, "kuzu"), conn)

    def one(q):
        r = conn.execute(q)
        return r.get_next()[0]

    n_ins = sum(len(st["instructions"]) for st in program["stations"])
    if one("MATCH (n:Instruction) RETURN count(n)") != n_ins or one("MATCH (n:Subtask) RETURN count(n)") != len(program["subtasks"]):
        return False
    want_next = len(program["subtasks"]) - 1 + sum(max(0, len(st["instructions"]) - 1) for st in program["stations"])
    if one("MATCH ()-[r:NEXT]->() RETURN count(r)") != want_next:
        return False
    res = conn.execute("MATCH (a:Instruction)-[:NEXT]->(b:Instruction) RETURN a.id, b.id")
    succ = {}
    while res.has_next():
        a, b = res.get_next()
        succ[a] = b
    res = conn.execute("MATCH (w:Workstation)-[:FIRST]->(i:Instruction) RETURN w.number, i.id")
    first = {}
    while res.has_next():
        w, i = res.get_next()
        first[w] = i
    for st in program["stations"]:
        walked, cur = [], first.get(st["index"])
        while cur is not None:
            walked.append(cur)
            cur = succ.get(cur)
        if walked != [i["id"] for i in st["instructions"]]:
            return False
    return True


def complete(program: dict) -> bool:
    ok = all(s["skill"] for s in program["subtasks"])
    for st in program["stations"]:
        for ins in st["instructions"]:
            t = ins["target"]
            ok &= len(t["position"]) == 3 and len(t["orientation"]) == 4
            ok &= bool(ins["params"]) or ins["op"] == "mov"
    return bool(ok)


def main() -> None:
    from assemplanner.knowledge.ingest import ingest_paths
    from assemplanner.knowledge.store import open_knowledge_base
    from assemplanner.plan.agent import Request
    from assemplanner.plan.planner import make_plan
    from assemplanner.plan.scenes import generate_scene
    from assemplanner.scene import load_scene
    from assemplanner.skills import load_rules, map_plan

    os.environ.setdefault("ASSEMPLANNER_HOME", tempfile.mkdtemp(prefix="bench-skills-home-"))
    work = Path(tempfile.mkdtemp(prefix="bench-skills-"))
    for name in ("data_valve.txt", "data_connector.txt"):
        shutil.copyfile(DATA / "QA" / name, work / name)
    rules = load_rules()
    rows = []
    started = time.perf_counter()
    with open_knowledge_base(kb_dir=work) as paper, open_knowledge_base() as default:
        cases = [("prv1", "assemble one valve", default, load_scene(), None)]
        for p in paper.products():
            product = paper.load_product(p["id"])
            cases.append((p["id"], f"assemble one {p['kind']} {p['id']}".replace("  ", " "), paper,
                          generate_scene([product], STATIONS, f"bench-{p['id']}"), work))
        for pid, instruction, kb, scene, kb_dir in cases:
            t0 = time.perf_counter()
            row = {"product": pid, "instruction": instruction}
            try:
                plan = make_plan(Request(instruction), kb, scene, kb_dir=kb_dir, time_limit=10.0).plan
                row["plan_status"] = plan["status"]
                t1 = time.perf_counter()
                program = map_plan(plan, scene, rules)
                row["map_seconds"] = round(time.perf_counter() - t1, 4)
                red = program["redundancy"]
                row.update(stations=len(program["stations"]), subtasks=len(program["subtasks"]),
                           skills=sorted(program["skills"]), before=red["before"], after=red["after"],
                           saved=red["saved"], saved_share=round(red["saved"] / red["before"], 4) if red["before"] else 0.0,
                           removed=red["removed"], every_subtask_mapped=all(s["skill"] for s in program["subtasks"]),
                           parameters_complete=complete(program), cypher_round_trip=round_trip(program), error=None)
            except Exception as exc:  # a benchmark reports every product, failures included
                row["error"] = f"{type(exc).__name__}: {exc}"
            row["seconds"] = round(time.perf_counter() - t0, 3)
            rows.append(row)
            print(f"{pid:8} {row.get('before', '-'):>5} -> {row.get('after', '-'):>5}  {row.get('error') or ''}", file=sys.stderr)
    ok = [r for r in rows if not r.get("error")]
    total_before = sum(r["before"] for r in ok)
    total_after = sum(r["after"] for r in ok)
    summary = {
        "products": len(rows), "mapped": len(ok),
        "all_subtasks_mapped": all(r["every_subtask_mapped"] for r in ok) and len(ok) == len(rows),
        "all_parameters_complete": all(r["parameters_complete"] for r in ok) and len(ok) == len(rows),
        "all_round_trips": all(r["cypher_round_trip"] for r in ok) and len(ok) == len(rows),
        "instructions_before": total_before, "instructions_after": total_after,
        "saved_share": round(1 - total_after / total_before, 4) if total_before else 0.0,
        "removed": {k: sum(r["removed"][k] for r in ok) for k in ("tool_change", "end_start", "same_pose")},
        "median_map_seconds": sorted(r["map_seconds"] for r in ok)[len(ok) // 2] if ok else None,
        "seconds": round(time.perf_counter() - started, 2),
    }
    out = ROOT / "results"
    out.mkdir(exist_ok=True)
    (out / "skills.json").write_text(json.dumps({"summary": summary, "products": rows}, indent=1) + "\n")
    lines = [f"{'product':8} {'subtasks':>8} {'before':>6} {'after':>6} {'saved':>6}  {'tool':>4} {'e/s':>4} {'pose':>4}  "
             f"{'mapped':6} {'params':6} {'cypher':6}"]
    for r in rows:
        if r.get("error"):
            lines.append(f"{r['product']:8} error: {r['error']}")
            continue
        m = r["removed"]
        lines.append(f"{r['product']:8} {r['subtasks']:>8} {r['before']:>6} {r['after']:>6} {r['saved_share']:>6.1%}  "
                     f"{m['tool_change']:>4} {m['end_start']:>4} {m['same_pose']:>4}  "
                     f"{'yes' if r['every_subtask_mapped'] else 'NO':6} {'yes' if r['parameters_complete'] else 'NO':6} "
                     f"{'yes' if r['cypher_round_trip'] else 'NO':6}")
    lines.append(f"total: {summary['mapped']}/{summary['products']} products mapped; instructions {total_before} -> "
                 f"{total_after} ({summary['saved_share']:.1%} removed: {summary['removed']}); "
                 f"median mapping time {summary['median_map_seconds']} s")
    (out / "skills.txt").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
