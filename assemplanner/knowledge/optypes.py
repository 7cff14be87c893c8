"""Normalized operation types, from operation names.

Planning and skill mapping key on the type, not on the free-text name, so "Install O-ring",
"Fit rubber ring" and "O-ring fitting" all become `oring_fitting`. The table is data
(operation_types.json beside this module, documented there); a knowledge-base folder can
extend it with its own operation_types.json, whose entries are tried first.
"""

from __future__ import annotations

import contextlib
import contextvars
import json
import re
from functools import lru_cache
from pathlib import Path
from typing import Optional

from assemplanner.errors import InputError

_TABLE = Path(__file__).with_name("operation_types.json")
TABLE_NAME = _TABLE.name

# The knowledge base being ingested may bring its own table; readers call classify() without
# knowing which knowledge base they read for, so ingest sets it here for the duration.
_extra_table: contextvars.ContextVar[Optional[str]] = contextvars.ContextVar("extra_table", default=None)


@contextlib.contextmanager
def using_table(path: Optional[Path]):
    """Classify with the table at `path` (tried first) inside the block, if the file exists."""
    token = _extra_table.set(str(path) if path is not None and Path(path).is_file() else None)
    try:
        yield
    finally:
        _extra_table.reset(token)


@lru_cache(maxsize=8)
def load_table(extra: Optional[str] = None) -> tuple[tuple[str, str, tuple[re.Pattern[str], ...]], ...]:
    """(type, label, patterns) in match order; `extra` is the path of a user table tried first."""
    entries = []
    paths = ([Path(extra)] if extra else []) + [_TABLE]
    for path in paths:
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            for item in data["types"]:
                patterns = tuple(re.compile(p, re.IGNORECASE) for p in item["patterns"])
                entries.append((item["type"], item.get("label", item["type"]), patterns))
        except (OSError, ValueError, KeyError, TypeError, re.error) as exc:
            raise InputError(f"cannot read the operation-type table: {exc}", str(path)) from None
    return tuple(entries)


def classify(operation: str, description: str = "", extra: Optional[str] = None) -> str:
    table = load_table(extra or _extra_table.get())
    for text in (operation, description):
        for op_type, _label, patterns in table:
            if any(p.search(text) for p in patterns):
                return op_type
    return "other"


def label(op_type: str) -> str:
    for t, lab, _ in load_table():
        if t == op_type:
            return lab
    return op_type.replace("_", " ")


def types() -> list[str]:
    return [t for t, _, _ in load_table()] + ["other"]
