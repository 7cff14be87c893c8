"""Operation-type classification scored on hand-labelled process steps.

    python benchmarks/bench_optypes.py            # accuracy, confusion of the wrong ones, 'other' rate
    python benchmarks/bench_optypes.py --json     # the same as JSON
    python benchmarks/bench_optypes.py --wrong    # also list every wrong step

The set is benchmarks/data/optypes/labelled.jsonl (its README says where the steps come from and
the rule each label follows). Every step is classified by assemplanner.knowledge.optypes.classify
from its operation name and description, as the readers do at ingest.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path

DATA = Path(__file__).resolve().parent / "data" / "optypes" / "labelled.jsonl"


def score(rows: list[dict], classify) -> dict:
    predicted = [classify(r["operation"], r.get("description", "")) for r in rows]
    wrong = [(r, p) for r, p in zip(rows, predicted) if p != r["type"]]
    known = set(_types())
    # The labels may use a type the classifier does not have (yet): scored wrong, and also
    # reported apart, so that a change of the type table and a change of the rules can be told apart.
    old_types = [(r, p) for r, p in zip(rows, predicted) if r["type"] in known]
    by_sample = {}
    for name in sorted({r["sample"] for r in rows}):
        part = [(r, p) for r, p in zip(rows, predicted) if r["sample"] == name]
        by_sample[name] = {"steps": len(part), "right": sum(r["type"] == p for r, p in part)}
    per_type = {}
    for t in sorted({r["type"] for r in rows} | set(predicted)):
        labelled = sum(r["type"] == t for r in rows)
        got = sum(p == t for p in predicted)
        right = sum(r["type"] == t == p for r, p in zip(rows, predicted))
        per_type[t] = {"labelled": labelled, "predicted": got, "right": right}
    return {
        "steps": len(rows),
        "right": len(rows) - len(wrong),
        "accuracy": round((len(rows) - len(wrong)) / len(rows), 4),
        "by_sample": by_sample,
        "labels_of_existing_types": {"steps": len(old_types), "right": sum(r["type"] == p for r, p in old_types)},
        "other_rate": round(predicted.count("other") / len(rows), 4),
        "other_labelled_rate": round(sum(r["type"] == "other" for r in rows) / len(rows), 4),
        "per_type": per_type,
        "confusion": Counter(f"{r['type']} -> {p}" for r, p in wrong).most_common(),
        "wrong": [{"operation": r["operation"], "description": r.get("description", ""), "label": r["type"], "got": p}
                  for r, p in wrong],
    }


def _types() -> list[str]:
    from assemplanner.knowledge.optypes import types

    return types()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    ap.add_argument("--wrong", action="store_true", help="list every wrong step")
    ap.add_argument("--data", type=Path, default=DATA, help="a labelled JSON-lines file (default: %(default)s)")
    args = ap.parse_args(argv)
    from assemplanner.knowledge.optypes import classify

    rows = [json.loads(line) for line in args.data.read_text(encoding="utf-8").splitlines() if line.strip()]
    result = score(rows, classify)
    if args.json:
        if not args.wrong:
            result.pop("wrong")
        json.dump(result, sys.stdout, indent=1)
        print()
        return 0
    pct = lambda right, n: f"{right}/{n} = {100 * right / n:.1f}%" if n else "-"
    print(f"operation types, {result['steps']} labelled steps ({args.data.name})")
    print(f"  accuracy            {pct(result['right'], result['steps'])}")
    for name, part in result["by_sample"].items():
        print(f"    {name + ' sample':<17} {pct(part['right'], part['steps'])}")
    old = result["labels_of_existing_types"]
    print(f"  labels of the types the table has  {pct(old['right'], old['steps'])}")
    print(f"  'other' rate        {100 * result['other_rate']:.1f}% of steps (labelled 'other': {100 * result['other_labelled_rate']:.1f}%)")
    print("  per type (labelled / predicted / right):")
    for t, c in result["per_type"].items():
        print(f"    {t:<18} {c['labelled']:>4} {c['predicted']:>5} {c['right']:>5}")
    print("  wrong, label -> got:")
    for pair, n in result["confusion"]:
        print(f"    {n:>4}  {pair}")
    if args.wrong:
        print("  every wrong step:")
        for w in result["wrong"]:
            print(f"    [{w['label']} -> {w['got']}] {w['operation']} | {w['description'][:100]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
