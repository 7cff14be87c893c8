"""Reader for numbered text steps (the layout of the paper's data_valve.txt).

    Assembly Process for check valve cn1

    1. Install O-ring: push O-ring p175 into the plug groove. Tool: O-ring tool. Part: 1 O-ring p175, 1 plug p111.
    2. Install valve core: ... Tool: general tool. Part: 1 valve core p113. Time: 31 s. After: 1.

Fields after the description: Tool(s), Part(s), Time/Duration, After/Predecessors (any order).
A line that starts neither a step nor a product continues the step above it.
"""

from __future__ import annotations

import re

from assemplanner.errors import InputError
from assemplanner.knowledge.model import Product, Step
from assemplanner.knowledge.optypes import classify
from assemplanner.knowledge.readers.common import heading, parse_part, parse_refs, parse_time, split_list

NAME = "numbered"

STEP = re.compile(r"^\s*(?:step\s+)?(\d+)\s*[.):]\s+(.*\S)\s*$", re.IGNORECASE)
FIELD = re.compile(r"(?:(?<=[.;:])|^)\s*(tools?|parts?|time|duration|after|predecessors?)\s*:\s*", re.IGNORECASE)


def detect(text: str) -> float:
    lines = [ln for ln in text.splitlines() if ln.strip()]
    if not lines:
        return 0.0
    headings = sum(1 for ln in lines if heading(ln))
    steps = sum(1 for ln in lines if STEP.match(ln))
    if not headings:
        return 0.1 if steps else 0.0
    return min(1.0, steps / max(1, len(lines) - headings))


def read(text: str, source: str) -> list[Product]:
    products: list[Product] = []
    current: Product | None = None
    pending: list[tuple[int, int, str]] = []  # (line, number, text) of the current product's steps

    def flush() -> None:
        if current is not None:
            current.steps = [_step(n, body, ln, source) for ln, n, body in pending]
            _resolve_order(current, source)

    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line:
            continue
        head = heading(line)
        if head:
            flush()
            pending = []
            current = Product(id=head[1], kind=head[0], title=line.lstrip("#").strip(), line=lineno)
            products.append(current)
            continue
        m = STEP.match(line)
        if current is None:
            raise InputError(
                "text before the first product heading (expected 'Assembly Process for <type> <id>')", f"{source}:{lineno}"
            )
        if m:
            pending.append((lineno, int(m.group(1)), m.group(2)))
        elif pending:
            ln, n, body = pending[-1]
            pending[-1] = (ln, n, body + " " + line)
        else:
            raise InputError("expected a numbered step such as '1. Install O-ring: ...'", f"{source}:{lineno}")
    flush()
    if not products:
        raise InputError("no product heading found (expected 'Assembly Process for <type> <id>')", f"{source}:1")
    return products


def _step(number: int, body: str, line: int, source: str) -> Step:
    where = f"{source}:{line}"
    fields: dict[str, str] = {}
    marks = list(FIELD.finditer(body))
    head = body[: marks[0].start()] if marks else body
    for i, m in enumerate(marks):
        end = marks[i + 1].start() if i + 1 < len(marks) else len(body)
        key = m.group(1).lower().rstrip("s")
        key = {"duration": "time", "predecessor": "after"}.get(key, key)
        fields[key] = body[m.end():end].strip().rstrip(".").strip()
    operation, _, description = head.partition(":")
    operation = operation.strip().rstrip(".")
    description = description.strip()
    if not operation:
        raise InputError(f"step {number} has no operation", where)
    tools = [t for t in (x.strip().rstrip(".") for x in re.split(r"\s*(?:[,;]|\band\b)\s*", fields.get("tool", ""))) if t]
    parts = [parse_part(item) for item in split_list(fields.get("part", ""))]
    duration = parse_time(fields["time"], where) if "time" in fields else None
    step = Step(
        index=number,
        operation=operation,
        description=description,
        op_type=classify(operation, description),
        duration=duration,
        tools=tools,
        parts=parts,
        line=line,
        text=f"{number}. {body}",
    )
    if "after" in fields:
        step.predecessors = [_int_ref(r, where) for r in parse_refs(fields["after"], where)]
    return step


def _int_ref(ref: str, where: str) -> int:
    if not ref.isdigit():
        raise InputError(f"predecessor {ref!r} is not a step number", where)
    return int(ref)


def _resolve_order(product: Product, source: str) -> None:
    seen = set()
    for step in product.steps:
        if step.index in seen:
            raise InputError(f"step {step.index} of {product.id} is numbered twice", f"{source}:{step.line}")
        seen.add(step.index)
