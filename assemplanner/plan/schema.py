"""The plan JSON's structure (plan.schema.json) for the tools that read a plan.

`skills map`, `replay` and `report` index into a plan's steps, stations and subtasks; a file
with a wrong type in any of them (a string station, a number where a list belongs) is one
InputError naming the field, never a traceback from deep inside a consumer. The planning
rules themselves are `assemplanner check`'s (plan/checker.py).
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path
from typing import Any, Optional

from assemplanner.errors import InputError

_SCHEMA = Path(__file__).with_name("plan.schema.json")
_TYPE_WORDS = {"array": "a list", "object": "an object", "string": "a string", "integer": "an integer",
               "number": "a number", "boolean": "true or false", "null": "null"}


@lru_cache(maxsize=1)
def _validator() -> Any:
    import jsonschema

    schema = json.loads(_SCHEMA.read_text(encoding="utf-8"))
    return jsonschema.Draft202012Validator(schema)


def field_path(path: Any) -> str:
    """`subtasks[3].station` from jsonschema's path of keys and indices."""
    out = ""
    for key in path:
        out += f"[{key}]" if isinstance(key, int) else (f".{key}" if out else str(key))
    return out or "the plan"


def validate_plan(plan: Any, where: Optional[str]) -> None:
    """InputError at the first field whose type or shape is wrong (docs/plan-format.md)."""
    if not isinstance(plan, dict):
        raise InputError("a plan is a JSON object (see docs/plan-format.md)", where)
    errors = sorted(_validator().iter_errors(plan), key=lambda e: (len(e.absolute_path), list(map(str, e.absolute_path))))
    if not errors:
        return
    err = errors[0]
    name = field_path(err.absolute_path)
    if err.validator == "required":
        missing = [k for k in err.validator_value if not isinstance(err.instance, dict) or k not in err.instance]
        raise InputError(f"{name} has no {missing[0]!r} (see docs/plan-format.md)", where)
    if err.validator == "type":
        kinds = err.validator_value if isinstance(err.validator_value, list) else [err.validator_value]
        expected = " or ".join(_TYPE_WORDS.get(k, k) for k in kinds)
        raise InputError(f"{name} must be {expected}, not {_describe(err.instance)} (see docs/plan-format.md)", where)
    if err.validator == "enum":
        allowed = ", ".join(json.dumps(v) for v in err.validator_value)
        raise InputError(f"{name} is {_describe(err.instance)}; expected one of {allowed}", where)
    if err.validator in ("minItems", "maxItems"):
        raise InputError(f"{name} must hold {err.validator_value} numbers (x, y, z in metres)", where)
    raise InputError(f"{name}: does not fit the plan format ({err.validator}) (see docs/plan-format.md)", where)


def _describe(value: Any) -> str:
    text = json.dumps(value, ensure_ascii=True)
    return text if len(text) <= 40 else text[:37] + "..."
