"""Fuzz every input reader for longer than the test suite does, and count what breaks.

    python benchmarks/bench_fuzz.py [--cases N] [--time-cap S] [--only NAME,...] [--out FILE]

Runs each target of tests/fuzz_targets.py (the same targets and property as
tests/test_fuzz.py: parse, or raise InputError with a location; never another exception;
never change the store) for N cases (default 100,000) or S seconds (default 120), whichever
comes first, with fresh random inputs (not derandomised: each run explores new cases).
Prints cases tried and failures found per target and writes benchmarks/results/fuzz.json
with the first distinct failures and their inputs. Exit 1 when any case failed.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests"))
os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", type=int, default=100_000, help="cases per target")
    ap.add_argument("--time-cap", type=float, default=120.0, help="seconds per target")
    ap.add_argument("--only", default="", help="comma-separated target names (default: all)")
    ap.add_argument("--out", type=Path, default=HERE / "results" / "fuzz.json")
    ap.add_argument("--engine", choices=("random", "hypothesis"), default="random",
                    help="random: the mutators driven by random.Random (fast; the default); hypothesis: as the tests")
    ap.add_argument("--seed", type=int, default=None, help="random engine seed (default: a fresh one, printed)")
    ap.add_argument("--memory-mb", type=int, default=2048,
                    help="cap on the heap (RLIMIT_DATA): an input that makes a reader allocate without bound is a "
                         "MemoryError, counted as a failure, instead of the machine running out")
    args = ap.parse_args()
    try:
        import resource

        resource.setrlimit(resource.RLIMIT_DATA, (args.memory_mb * 2**20, resource.RLIM_INFINITY))
    except (ImportError, ValueError, OSError):
        pass

    with tempfile.TemporaryDirectory() as home:
        os.environ["ASSEMPLANNER_HOME"] = home  # never the user's own store
        from fuzz_targets import TARGETS, run

        names = [n for n in args.only.split(",") if n] or sorted(TARGETS)
        seed = args.seed if args.seed is not None else random.randrange(2**32)
        print(f"engine {args.engine}, seed {seed}, up to {args.cases} cases or {args.time_cap:g} s per target")
        reports = []
        started = time.monotonic()
        for name in names:
            with tempfile.TemporaryDirectory() as work:
                rep = run(TARGETS[name], Path(work), examples=args.cases, collect=True, time_cap=args.time_cap,
                          derandomize=False, engine=args.engine, seed=seed)
            reports.append(rep)
            rate = rep.cases / rep.seconds if rep.seconds else 0.0
            print(f"{name:24} {rep.cases:8d} cases  {rep.failures:6d} failures  {rep.seconds:7.1f} s  ({rate:,.0f}/s)",
                  flush=True)
            for f in rep.first[:3]:
                print(f"    {f['error'][:160]}\n      input: {f['input'][:100]!r}")
    total = sum(r.cases for r in reports)
    failed = sum(r.failures for r in reports)
    print(f"total: {total} cases over {len(reports)} targets, {failed} failures, {time.monotonic() - started:.0f} s")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({
        "engine": args.engine, "seed": seed, "cases_per_target": args.cases, "time_cap_s": args.time_cap, "total_cases": total, "total_failures": failed,
        "targets": [r.to_dict() for r in reports],
    }, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
