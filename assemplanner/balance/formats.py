"""Readers for line-balancing problem files: our JSON, Scholl's `.IN2` and Otto et al.'s `.alb`.

- `.json`: the schema in `assemplanner.balance.problem` (docs/balance.md).
- `.IN2` (Scholl 1993, "Data of assembly line balancing problems"): line 1 the number of
  tasks n, then n task times, then "i,j" precedence pairs, ended by "-1,-1". The file holds
  only the graph; the cycle time or station count comes from the command line / table.
  Anything after the terminator is a remark (Scholl's files cite their source there).
- `.alb` (Otto, Otto & Scholl 2013, SALBPGen): tagged sections `<number of tasks>`,
  `<cycle time>`, `<order strength>` (decimal comma), `<task times>` ("task time" lines),
  `<precedence relations>` ("i,j" lines), `<end>`.

A malformed file raises InputError with "file:line".
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from assemplanner.balance.problem import Problem, Task
from assemplanner.errors import InputError

SUFFIXES = (".json", ".in2", ".alb")


def read_problem(path: Path | str) -> Problem:
    path = Path(path)
    if not path.is_file():
        raise InputError(f"no such problem file: {path}", str(path))
    suffix = path.suffix.lower()
    raw = path.read_bytes()
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        if suffix == ".json":
            raise InputError("the file is not UTF-8 text", str(path)) from None
        # Scholl's files carry German comments in a DOS code page after the terminator.
        text = raw.decode("latin-1")
    if suffix == ".json":
        return read_json_text(text, str(path))
    if suffix == ".in2":
        return read_in2_text(text, str(path), name=path.stem)
    if suffix == ".alb":
        return read_alb_text(text, str(path), name=path.stem)
    raise InputError(f"unknown problem file type {path.suffix!r} (expected .json, .IN2 or .alb)", str(path))


def read_json_text(text: str, source: str) -> Problem:
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise InputError(f"invalid JSON: {exc.msg}", f"{source}:{exc.lineno}") from None
    return Problem.from_dict(data, where=source)


def _int(token: str, where: str, what: str) -> int:
    try:
        return int(token.strip())
    except ValueError:
        raise InputError(f"expected {what}, got {token.strip()!r}", where) from None


def _number(token: str, where: str, what: str) -> float:
    try:
        v = float(token.strip().replace(",", "."))
    except ValueError:
        raise InputError(f"expected {what}, got {token.strip()!r}", where) from None
    if not math.isfinite(v):
        raise InputError(f"expected {what} as a finite number, got {token.strip()!r}", where)
    return int(v) if v.is_integer() else v


def read_in2_text(text: str, source: str, name: str = "") -> Problem:
    lines = [(i, ln.strip()) for i, ln in enumerate(text.splitlines(), start=1)]
    lines = [(i, ln) for i, ln in lines if ln]
    if not lines:
        raise InputError("empty .IN2 file (line 1 should be the number of tasks)", f"{source}:1")
    ln0, first = lines[0]
    n = _int(first, f"{source}:{ln0}", "the number of tasks")
    if n < 1:
        raise InputError(f"the number of tasks must be positive, got {n}", f"{source}:{ln0}")
    if len(lines) < n + 1:
        raise InputError(f"the file declares {n} tasks but has only {len(lines) - 1} time lines", f"{source}:{lines[-1][0]}")
    tasks = []
    for k in range(n):
        ln, tok = lines[1 + k]
        t = _number(tok, f"{source}:{ln}", f"the time of task {k + 1}")
        if t < 0:
            raise InputError(f"task {k + 1} has a negative time", f"{source}:{ln}")
        tasks.append(Task(id=str(k + 1), time=t))
    prec = []
    ended = False
    for ln, tok in lines[1 + n:]:
        where = f"{source}:{ln}"
        if ended:
            break  # free-text remarks (source, corrections) follow the terminator in Scholl's files
        parts = tok.replace(";", ",").split(",")
        if len(parts) != 2:
            raise InputError(f"expected a precedence pair 'i,j', got {tok!r}", where)
        a, b = _int(parts[0], where, "a task number"), _int(parts[1], where, "a task number")
        if (a, b) == (-1, -1):
            ended = True
            continue
        for x in (a, b):
            if not 1 <= x <= n:
                raise InputError(f"precedence pair {a},{b} names task {x}, outside 1..{n}", where)
        prec.append((str(a), str(b)))
    if not ended:
        raise InputError("missing the -1,-1 terminator", f"{source}:{lines[-1][0]}")
    p = Problem(tasks=tasks, precedence=prec, name=name, source=source)
    p.validate()
    return p


def read_alb_text(text: str, source: str, name: str = "") -> Problem:
    sections: dict[str, list[tuple[int, str]]] = {}
    current: str | None = None
    first_tag_line: dict[str, int] = {}
    for i, raw in enumerate(text.splitlines(), start=1):
        ln = raw.strip()
        if not ln:
            continue
        if ln.startswith("<") and ln.endswith(">"):
            current = ln[1:-1].strip().lower()
            if current in sections:
                raise InputError(f"section <{current}> appears twice", f"{source}:{i}")
            sections[current] = []
            first_tag_line[current] = i
            if current == "end":
                current = None
                break
            continue
        if current is None:
            raise InputError(f"text outside a <section>: {ln!r}", f"{source}:{i}")
        sections[current].append((i, ln))
    for tag in ("number of tasks", "task times"):
        if tag not in sections:
            raise InputError(f"missing the <{tag}> section", f"{source}:1")
    if not sections["number of tasks"]:
        raise InputError("empty <number of tasks> section", f"{source}:{first_tag_line['number of tasks']}")
    ln, tok = sections["number of tasks"][0]
    n = _int(tok, f"{source}:{ln}", "the number of tasks")
    if n < 1:
        raise InputError(f"the number of tasks must be positive, got {n}", f"{source}:{ln}")
    cycle = None
    if sections.get("cycle time"):
        ln, tok = sections["cycle time"][0]
        cycle = _number(tok, f"{source}:{ln}", "the cycle time")
    times: dict[int, float] = {}
    for ln, tok in sections["task times"]:
        where = f"{source}:{ln}"
        parts = tok.split()
        if len(parts) != 2:
            raise InputError(f"expected 'task time', got {tok!r}", where)
        k = _int(parts[0], where, "a task number")
        if not 1 <= k <= n:
            raise InputError(f"task {k} is outside 1..{n}", where)
        if k in times:
            raise InputError(f"task {k} has two times", where)
        t = _number(parts[1], where, f"the time of task {k}")
        if t < 0:
            raise InputError(f"task {k} has a negative time", where)
        times[k] = t
    if len(times) != n:
        missing = next(k for k in range(1, n + 1) if k not in times)  # not a set of all n: n may be huge
        raise InputError(f"task {missing} has no time (the file declares {n} tasks)", f"{source}:{first_tag_line['task times']}")
    prec = []
    for ln, tok in sections.get("precedence relations", []):
        where = f"{source}:{ln}"
        parts = tok.split(",")
        if len(parts) != 2:
            raise InputError(f"expected a precedence pair 'i,j', got {tok!r}", where)
        a, b = _int(parts[0], where, "a task number"), _int(parts[1], where, "a task number")
        for x in (a, b):
            if not 1 <= x <= n:
                raise InputError(f"precedence pair {a},{b} names task {x}, outside 1..{n}", where)
        prec.append((str(a), str(b)))
    tasks = [Task(id=str(k), time=times[k]) for k in range(1, n + 1)]
    p = Problem(tasks=tasks, precedence=prec, cycle_time=cycle, name=name, source=source)
    p.validate()
    return p
