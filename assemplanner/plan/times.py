"""Step times for planning: the document's own times, else standard times per operation type.

The paper's valve and connector documents give no times (only its prv1 case study does);
a plan of such a product uses the table `standard_times.json` beside this module (or a
knowledge-base folder's own) and marks each such step `estimated`.
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path
from typing import Any, Optional

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product

TABLE = Path(__file__).with_name("standard_times.json")


@lru_cache(maxsize=8)
def _load(path: str) -> dict[str, dict[str, float]]:
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise InputError(f"not valid JSON: {exc.msg}", f"{path}:{exc.lineno}") from None
    types = data.get("types") if isinstance(data, dict) else None
    if not isinstance(types, dict):
        raise InputError("a standard-times table holds {\"types\": {op_type: {\"seconds\": n}}}", path)
    out = {}
    for op_type, entry in types.items():
        seconds = entry.get("seconds") if isinstance(entry, dict) else None
        per_unit = entry.get("per_unit", 0) if isinstance(entry, dict) else None
        if not all(isinstance(x, (int, float)) and not isinstance(x, bool) and 0 <= x < 1e6 for x in (seconds, per_unit)):
            raise InputError(f"standard time of {op_type!r} must be seconds >= 0 (and per_unit >= 0)", path)
        out[op_type] = {"seconds": float(seconds), "per_unit": float(per_unit)}
    return out


def table(kb_dir: Optional[Path] = None) -> dict[str, dict[str, float]]:
    merged = dict(_load(str(TABLE)))
    if kb_dir is not None and (Path(kb_dir) / "standard_times.json").is_file():
        merged.update(_load(str(Path(kb_dir) / "standard_times.json")))
    return merged


def standard_time(op_type: str, units: float, kb_dir: Optional[Path] = None) -> float:
    t = table(kb_dir)
    entry = t.get(op_type) or t["other"]
    return entry["seconds"] + entry["per_unit"] * max(0.0, units - 1)


def step_times(product: Product, kb_dir: Optional[Path] = None) -> dict[int, dict[str, Any]]:
    """{step index: {"seconds", "estimated", "source"}} for every step of the product."""
    out: dict[int, dict[str, Any]] = {}
    for step in product.steps:
        if step.duration is not None:
            out[step.index] = {"seconds": float(step.duration), "estimated": False, "source": "document"}
            continue
        units = max([u.quantity or 1 for u in step.parts if u.role in (None, "assembly")] or [1])
        seconds = standard_time(step.op_type, units, kb_dir)
        out[step.index] = {"seconds": seconds, "estimated": True,
                           "source": f"standard time for {step.op_type}" + (f" x {units:g} units" if units > 1 else "")}
    return out
