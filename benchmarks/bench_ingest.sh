#!/usr/bin/env bash
# Ingest speed: the paper's two documents, a re-ingest of them (unchanged: nothing written),
# and a synthetic routing document of 200 products x 30 steps (~176k triples), each into a fresh
# store in a temporary folder. Medians of R runs; writes benchmarks/results/ingest.json.
set -euo pipefail
cd "$(dirname "$0")/.."
R="${R:-3}"
EXE="${ASSEMPLANNER:-$(command -v assemplanner)}"
PY="$(dirname "$EXE")/python"
[ -x "$PY" ] || PY=python3
mkdir -p benchmarks/results
"$PY" - "$R" <<'PY'
import json, shutil, statistics, sys, tempfile, time
from pathlib import Path
from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.store import LocalKnowledgeBase

runs = int(sys.argv[1])
paper = [Path("benchmarks/data/assemplanner-paper/QA/data_connector.txt"), Path("benchmarks/data/assemplanner-paper/QA/data_valve.txt")]
tmp = Path(tempfile.mkdtemp())
synthetic = tmp / "synthetic.txt"
synthetic.write_text("\n".join(
    f"Assembly Process for pump z{i}\n" + "".join(
        f"{k}. Step {k}: work on it. Tool: general tool. Part: 1 part p{i}x{k}, 1 base b{i}. Time: {k} s.\n" for k in range(1, 31))
    for i in range(200)))

def timed(paths, reingest=False):
    times, triples = [], 0
    for r in range(runs):
        kb_dir = tmp / f"kb{r}{reingest}"
        if reingest:
            with LocalKnowledgeBase(kb_dir, write=True) as kb:
                ingest_paths(kb, paths)
        t = time.perf_counter()
        with LocalKnowledgeBase(kb_dir, write=True) as kb:
            results = ingest_paths(kb, paths)
        times.append(time.perf_counter() - t)
        triples = sum(x.triples for x in results)
        shutil.rmtree(kb_dir)
    return statistics.median(times), triples

rows = {}
for name, paths, re in (("paper documents", paper, False), ("paper documents, unchanged", paper, True), ("synthetic 200x30", [synthetic], False)):
    t, n = timed(paths, re)
    rows[name] = {"median_s": round(t, 3), "triples": n, "triples_per_s": round(n / t) if not re else None}
    print(f"{name:28} {t:8.3f} s  {n:8d} triples" + ("" if re else f"  {n / t:9.0f} triples/s"))
json.dump({"runs": runs, "results": rows}, open("benchmarks/results/ingest.json", "w"), indent=2)
shutil.rmtree(tmp)
PY
