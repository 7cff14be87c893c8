"""Reader for JSON and YAML documents of the document model (schema: model.DOCUMENT_SCHEMA).

    {"products": [{"id": "pm2", "kind": "pump", "steps": [
        {"operation": "Install impeller", "duration": 40, "tools": ["general tool"],
         "parts": [{"name": "impeller", "part_number": "p301", "quantity": 1, "role": "assembly"}],
         "predecessors": []}]}]}
"""

from __future__ import annotations

import json

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product, products_from_dict

NAME = "json"


def read_json(text: str, source: str) -> list[Product]:
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"invalid JSON: {exc.msg}", f"{source}:{exc.lineno}") from None
    return _products(data, source)


def read_yaml(text: str, source: str) -> list[Product]:
    import yaml

    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark is not None else 1
        raise InputError(f"invalid YAML: {getattr(exc, 'problem', None) or exc}", f"{source}:{line}") from None
    return _products(data, source)


def _products(data: object, source: str) -> list[Product]:
    if isinstance(data, list) and all(isinstance(x, dict) and "steps" in x for x in data):
        data = {"products": data}
    if not isinstance(data, dict):
        raise InputError("expected an object with a 'products' list", source)
    return products_from_dict(data, source)
