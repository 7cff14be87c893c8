"""SchedAgent's loop: observe, reason, act, until the policy finishes (paper Algorithm 1).

A policy proposes one action at a time (a thought, a tool, its arguments) from the
instruction and the observations so far; the agent runs it through `tools.call` (schema
checked, errors become observations), records it in the trace and asks again, up to a step
limit. On `finish` the agent composes the task list from the allocation and checks it with
`assemplanner.plan.checker`; a plan is never returned unchecked.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional, Protocol

from assemplanner.errors import CheckFailed, InputError
from assemplanner.plan import tools as T

MAX_STEPS = 60


@dataclass
class Action:
    thought: str
    tool: str
    arguments: dict[str, Any]
    tokens: int = 0


@dataclass
class TraceEntry:
    step: int
    thought: str
    tool: str
    arguments: Any
    observation: Any
    time: float  # seconds the tool took
    tokens: int = 0
    error: bool = False

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class Request:
    """What the user asked: the instruction and the options that override its words."""

    instruction: str
    stations: Optional[int] = None
    cycle_time: Optional[float] = None
    quantity: Optional[int] = None


class Policy(Protocol):
    name: str

    def next(self, request: Request, trace: list[TraceEntry], ctx: T.Context) -> Action: ...


@dataclass
class Outcome:
    plan: dict[str, Any]
    trace: list[TraceEntry] = field(default_factory=list)
    check: dict[str, Any] = field(default_factory=dict)


class Refusal(InputError):
    """The instruction cannot be planned as asked (unknown or ambiguous product)."""


def run(request: Request, ctx: T.Context, policy: Policy, *, max_steps: int = MAX_STEPS,
        on_step: Optional[Callable[[TraceEntry], None]] = None) -> Outcome:
    trace: list[TraceEntry] = []
    for n in range(1, max_steps + 1):
        action = policy.next(request, trace, ctx)
        started = time.perf_counter()
        if action.tool == "refuse":
            entry = TraceEntry(n, action.thought, "refuse", action.arguments, None, 0.0, action.tokens)
            trace.append(entry)
            if on_step:
                on_step(entry)
            raise Refusal(action.arguments.get("reason", "the instruction cannot be planned"), "INSTRUCTION")
        observation, failed = T.call(ctx, action.tool, action.arguments)
        entry = TraceEntry(n, action.thought, action.tool, action.arguments, observation,
                           round(time.perf_counter() - started, 6), action.tokens, failed)
        trace.append(entry)
        if on_step:
            on_step(entry)
        if action.tool == "finish" and not failed:
            from assemplanner.plan.compose import compose

            plan = compose(request, ctx, policy.name, action.arguments, trace)
            from assemplanner.plan.checker import check_plan

            report = check_plan(plan, ctx.product(plan["product"]), ctx.scene)
            plan["check"] = {k: report[k] for k in ("valid", "task", "subtask", "location", "object", "violations")}
            return Outcome(plan, trace, report)
    raise CheckFailed(f"the {policy.name} policy did not finish within {max_steps} steps", "--policy")


def write_trace(trace: list[TraceEntry], path: Path) -> None:
    with open(path, "w", encoding="utf-8") as fh:
        for entry in trace:
            fh.write(json.dumps(entry.to_dict(), ensure_ascii=False, default=str) + "\n")


def read_trace(path: Path) -> list[dict[str, Any]]:
    out = []
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except FileNotFoundError:
        raise InputError("no such trace file", str(path)) from None
    except (UnicodeDecodeError, IsADirectoryError) as exc:
        raise InputError(f"cannot read the trace ({exc.__class__.__name__})", str(path)) from None
    for k, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            entry = json.loads(line)
        except json.JSONDecodeError as exc:
            raise InputError(f"not a JSON line: {exc.msg}", f"{path}:{k}") from None
        if not isinstance(entry, dict) or not isinstance(entry.get("tool"), str) or "arguments" not in entry:
            raise InputError("a trace line needs \"tool\" and \"arguments\"", f"{path}:{k}")
        entry["_line"] = k
        out.append(entry)
    if not out:
        raise InputError("the trace is empty", str(path))
    return out
