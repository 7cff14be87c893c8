"""Ingest speed and memory (issues 12 §4 and 14 item 4), each measurement in a fresh process.

- the paper's two documents into a fresh store, and their unchanged re-ingest (medians of R);
- a generated numbered-layout document of about N triples (default one million): end to end
  (read, check, build the statements, write, flush) into a fresh store, with the process's peak
  resident memory; then its unchanged re-ingest;
- in the same run, pyoxigraph's own transactional insert of the same quads (`Store.extend` in
  one transaction, quads prepared before the clock starts), and the ratio of the two rates.

Usage: python benchmarks/bench_ingest.py [--triples N] [--runs R] [--out FILE]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

CHILD = r'''
import json, resource, sys, time
from pathlib import Path
mode, kb_dir, *docs = sys.argv[1:]
t0 = time.perf_counter()
import resource as _r
_before = _r.getrusage(_r.RUSAGE_SELF)
if mode == "extend":
    import pyoxigraph as ox
    from assemplanner.knowledge.ingest import read_document
    quads = []
    for doc in docs:
        _doc, graphs = read_document(Path(doc))
        del _doc
        for graph, statements in graphs.items():
            g = ox.NamedNode(graph)
            data = "\n".join(statements).encode()
            quads += [ox.Quad(q.subject, q.predicate, q.object, g) for q in ox.parse(data, format=ox.RdfFormat.N_TRIPLES)]
            del data
        del graphs
    store = ox.Store(kb_dir)
    _before = _r.getrusage(_r.RUSAGE_SELF)  # the clock and the CPU count start here, after the quads are made
    t = time.perf_counter()
    store.extend(quads)
    store.flush()
    seconds = time.perf_counter() - t
    out = {"seconds": seconds, "triples": len(quads), "status": "extend"}
else:
    from assemplanner.knowledge.ingest import ingest_paths
    from assemplanner.knowledge.store import LocalKnowledgeBase
    t = time.perf_counter()
    with LocalKnowledgeBase(Path(kb_dir), write=True) as kb:
        results = ingest_paths(kb, [Path(d) for d in docs])
    seconds = time.perf_counter() - t
    out = {"seconds": seconds, "triples": sum(r.triples for r in results), "status": ",".join(sorted({r.status for r in results}))}
use = resource.getrusage(resource.RUSAGE_SELF)
out["peak_rss_mb"] = round(use.ru_maxrss / 1024, 1)
out["cpu_s"] = (use.ru_utime + use.ru_stime) - (_before.ru_utime + _before.ru_stime)  # all threads: what load cannot inflate much
out["process_s"] = time.perf_counter() - t0
print(json.dumps(out))
'''


def child(mode: str, kb_dir: Path, docs: list[Path]) -> dict:
    res = subprocess.run([sys.executable, "-c", CHILD, mode, str(kb_dir), *map(str, docs)], capture_output=True, text=True)
    if res.returncode != 0:
        raise SystemExit(f"{mode} failed: {res.stderr[-2000:]}")
    return json.loads(res.stdout.strip().splitlines()[-1])


def generate(path: Path, triples: int) -> None:
    # 879 statements per product of 30 steps in this layout (the benchmark's earlier 200 x 30 document, scaled).
    products = max(1, round(triples / 879))
    with open(path, "w", encoding="utf-8") as fh:
        for i in range(products):
            fh.write(f"Assembly Process for pump z{i}\n")
            for k in range(1, 31):
                fh.write(f"{k}. Step {k}: work on it. Tool: general tool. Part: 1 part p{i}x{k}, 1 base b{i}. Time: {k} s.\n")
            fh.write("\n")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--triples", type=int, default=1_000_000)
    ap.add_argument("--runs", type=int, default=3, help="runs of the paper documents (medians)")
    ap.add_argument("--big-runs", type=int, default=1, help="runs of the large document and of Store.extend (medians)")
    ap.add_argument("--out", type=Path, default=Path("benchmarks/results/ingest.json"))
    args = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="bench-ingest-"))
    try:
        paper_dir = Path(os.environ.get("ASSEMPLANNER_SHARED", "")) / "datasets" / "assemplanner-paper" / "QA"
        if not paper_dir.is_dir():
            paper_dir = Path("benchmarks/data/assemplanner-paper/QA")
        paper = [paper_dir / "data_connector.txt", paper_dir / "data_valve.txt"]
        rows: dict[str, dict] = {}

        first, again = [], []
        for r in range(args.runs):
            kb = tmp / f"paper{r}"
            first.append(child("ingest", kb, paper))
            again.append(child("ingest", kb, paper))
            shutil.rmtree(kb)
        rows["paper documents"] = _summary(first)
        rows["paper documents, unchanged re-ingest"] = _summary(again)

        big = tmp / "generated.txt"
        generate(big, args.triples)
        e2e, unchanged, extend = [], [], []
        for r in range(args.big_runs):
            kb = tmp / f"big{r}"
            e2e.append(child("ingest", kb, [big]))
            unchanged.append(child("ingest", kb, [big]))
            shutil.rmtree(kb)
            store = tmp / f"extend{r}"
            extend.append(child("extend", store, [big]))
            shutil.rmtree(store)
        rows["generated document, end to end"] = _summary(e2e)
        rows["generated document, unchanged re-ingest"] = _summary(unchanged)
        rows["same quads, pyoxigraph Store.extend (one transaction)"] = _summary(extend)
        e2e_row, ext_row = rows["generated document, end to end"], rows["same quads, pyoxigraph Store.extend (one transaction)"]
        ratio = e2e_row["triples_per_s"] / ext_row["triples_per_s"]
        cpu_ratio = e2e_row["triples_per_cpu_s"] / ext_row["triples_per_cpu_s"]
        for name, row in rows.items():
            rate = f"  {row['triples_per_s']:>9,.0f} triples/s" if "unchanged" not in name else ""
            print(f"{name:56} {row['median_s']:8.2f} s  {row['triples']:>9,} triples{rate}  peak RSS {row['peak_rss_mb']:7.0f} MB  [{row['status']}]")
        print(f"end to end / Store.extend: {ratio:.2f} by wall time, {cpu_ratio:.2f} by CPU time "
              f"(end to end {e2e_row['triples_per_cpu_s']:,} triples per CPU second, Store.extend {ext_row['triples_per_cpu_s']:,})")
        load = os.getloadavg()
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps({"runs": args.runs, "big_runs": args.big_runs, "load_average": load,
                                        "ratio_end_to_end_over_extend": round(ratio, 3), "ratio_by_cpu_time": round(cpu_ratio, 3), "results": rows}, indent=2) + "\n")
        print(f"load average {load[0]:.1f} {load[1]:.1f} {load[2]:.1f} on {os.cpu_count()} cores; wrote {args.out}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _summary(runs: list[dict]) -> dict:
    t = statistics.median(r["seconds"] for r in runs)
    n = runs[0]["triples"]
    return {
        "median_s": round(t, 3),
        "all_s": [round(r["seconds"], 3) for r in runs],
        "triples": n,
        "triples_per_s": round(n / t) if t else None,
        "peak_rss_mb": max(r["peak_rss_mb"] for r in runs),
        "median_cpu_s": round(statistics.median(r["cpu_s"] for r in runs), 3),
        "triples_per_cpu_s": round(n / statistics.median(r["cpu_s"] for r in runs)) if n else None,
        "status": runs[0]["status"],
    }


if __name__ == "__main__":
    main()
