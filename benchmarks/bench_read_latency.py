"""Read latency during and after a large ingest, and after a killed writer (issue 14 item 2).

1. A store holding the paper's two documents; a writer ingests a generated document of about N
   triples (default one million) into it while readers open the store, list its documents and
   close it, one after another: latency of each read during the ingest and after it.
2. A writer killed (SIGKILL) after committing a large transaction and before flushing it (the
   write-ahead log left behind): the first read (which recovers the log once, under the lock),
   the reads after it, and, for comparison, what a bare read-only open of a copy of that store
   costs (it replays the log every time: the behaviour before this fix).

Usage: python benchmarks/bench_read_latency.py [--triples N] [--out FILE]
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
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_ingest import generate  # noqa: E402

READER = r'''
import sys, time
from pathlib import Path
from assemplanner.knowledge.store import LocalKnowledgeBase
kb_dir, n = Path(sys.argv[1]), int(sys.argv[2])
for _ in range(n):
    t = time.perf_counter()
    with LocalKnowledgeBase(kb_dir) as kb:
        docs = len(kb.documents())  # open, list the documents (counts their triples), close
    print(f"{time.time():.3f} {time.perf_counter() - t:.4f} {docs}", flush=True)
'''

KILLED = r'''
import os, signal, sys
from pathlib import Path
from assemplanner.knowledge.store import LocalKnowledgeBase
os.environ["ASSEMPLANNER_KILL_AT"] = "committed"
kb = LocalKnowledgeBase(Path(sys.argv[1]), write=True)
n = int(sys.argv[2])
body = " ".join(f'<urn:s{i}> <urn:p> "value {i}" .' for i in range(n))
kb.update("INSERT DATA { GRAPH <https://assemplanner.org/graph/bulk> { " + body + " } }")
'''


def pct(xs: list[float], q: float) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(q * len(xs)))]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--triples", type=int, default=1_000_000)
    ap.add_argument("--killed-statements", type=int, default=300_000)
    ap.add_argument("--out", type=Path, default=Path("benchmarks/results/read_latency.json"))
    args = ap.parse_args()
    from assemplanner.knowledge.ingest import ingest_paths
    from assemplanner.knowledge.store import LocalKnowledgeBase, wal_bytes

    tmp = Path(tempfile.mkdtemp(prefix="bench-read-"))
    out: dict = {"triples": args.triples}
    try:
        paper_dir = Path(os.environ.get("ASSEMPLANNER_SHARED", "")) / "datasets" / "assemplanner-paper" / "QA"
        if not paper_dir.is_dir():
            paper_dir = Path("benchmarks/data/assemplanner-paper/QA")
        kb_dir = tmp / "kb"
        with LocalKnowledgeBase(kb_dir, write=True) as kb:
            ingest_paths(kb, [paper_dir / "data_connector.txt", paper_dir / "data_valve.txt"])
        big = tmp / "generated.txt"
        generate(big, args.triples)

        env = dict(os.environ, ASSEMPLANNER_LOCK_TIMEOUT="600")
        writer = subprocess.Popen([sys.executable, "-c",
                                   "import sys; from pathlib import Path; from assemplanner.knowledge.store import LocalKnowledgeBase;"
                                   "from assemplanner.knowledge.ingest import ingest_paths; import time;"
                                   "kb = LocalKnowledgeBase(Path(sys.argv[1]), write=True); ingest_paths(kb, [Path(sys.argv[2])]); kb.close();"
                                   "print(f'{time.time():.3f}')", str(kb_dir), str(big)],
                                  stdout=subprocess.PIPE, text=True, env=env)
        started = time.time()
        during: list[float] = []
        while writer.poll() is None:
            res = subprocess.run([sys.executable, "-c", READER, str(kb_dir), "5"], capture_output=True, text=True, env=env)
            for line in res.stdout.split("\n"):
                if line.strip():
                    at, secs, _docs = line.split()
                    during.append(float(secs))
        finished = float(writer.stdout.read().strip() or time.time())
        res = subprocess.run([sys.executable, "-c", READER, str(kb_dir), "20"], capture_output=True, text=True, env=env)
        after = [float(line.split()[1]) for line in res.stdout.split("\n") if line.strip()]
        out["during_ingest"] = {"ingest_s": round(finished - started, 2), "reads": len(during),
                                "median_s": round(statistics.median(during), 4) if during else None,
                                "max_s": round(max(during), 3) if during else None}
        out["after_ingest"] = {"reads": len(after), "median_s": round(statistics.median(after), 4), "max_s": round(max(after), 3)}

        killed_dir = tmp / "killed"
        with LocalKnowledgeBase(killed_dir, write=True) as kb:
            ingest_paths(kb, [paper_dir / "data_valve.txt"])
        res = subprocess.run([sys.executable, "-c", KILLED, str(killed_dir), str(args.killed_statements)], env=env)
        assert res.returncode == -9, res.returncode
        wal = wal_bytes(killed_dir / "store")
        copy = tmp / "copy"
        shutil.copytree(killed_dir / "store", copy)
        import pyoxigraph as ox

        t = time.perf_counter()
        ox.Store.read_only(str(copy))
        bare = time.perf_counter() - t
        res = subprocess.run([sys.executable, "-c", READER, str(killed_dir), "10"], capture_output=True, text=True, env=env)
        reads = [float(line.split()[1]) for line in res.stdout.split("\n") if line.strip()]
        out["killed_writer"] = {"statements": args.killed_statements, "log_mb": round(wal / 2**20, 1),
                                "bare_read_only_open_s": round(bare, 3), "first_read_s": round(reads[0], 3),
                                "later_reads_median_s": round(statistics.median(reads[1:]), 4),
                                "log_after_mb": round(wal_bytes(killed_dir / "store") / 2**20, 2)}
        out["load_average"] = os.getloadavg()
        d, a, k = out["during_ingest"], out["after_ingest"], out["killed_writer"]
        print(f"reads during a {args.triples:,}-triple ingest ({d['ingest_s']} s): {d['reads']} reads, median {d['median_s']} s, max {d['max_s']} s")
        print(f"reads after it: median {a['median_s']} s, max {a['max_s']} s")
        print(f"killed writer, {k['log_mb']} MB log: bare read-only open {k['bare_read_only_open_s']} s (every time, before the fix); "
              f"first read {k['first_read_s']} s (recovers once), later reads median {k['later_reads_median_s']} s; log left {k['log_after_mb']} MB")
        ld = out["load_average"]
        print(f"load average {ld[0]:.1f} {ld[1]:.1f} {ld[2]:.1f} on {os.cpu_count()} cores")
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(out, indent=2) + "\n")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
