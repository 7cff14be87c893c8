"""The planner's front door: an instruction, a knowledge base and a scene in; a checked plan out.

`make_plan` chooses the policy (rules, llm, or a recorded trace), runs SchedAgent and writes
the trace; `load_for_check` finds what `assemplanner check` validates a plan against.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, Optional

from assemplanner.errors import InputError
from assemplanner.plan import agent
from assemplanner.plan.tools import Context
from assemplanner.scene.model import Scene

POLICIES = ("rules", "llm")


def make_policy(policy: str, model: Optional[str] = None, shots: int = 0):
    if policy == "rules":
        from assemplanner.plan.policy_rules import RulesPolicy

        return RulesPolicy()
    if policy == "llm":
        from assemplanner.llm import client_from_env
        from assemplanner.plan.policy_llm import LLMPolicy

        client = client_from_env(model)
        if client is None:
            raise InputError("the llm policy needs a model (--model or $ASSEMPLANNER_MODEL)", "--model")
        return LLMPolicy(client, shots=shots)
    raise InputError(f"unknown policy {policy!r} (expected {' or '.join(POLICIES)})", "--policy")


def make_plan(
    request: agent.Request,
    kb: Any,
    scene: Optional[Scene],
    *,
    policy: str = "rules",
    model: Optional[str] = None,
    shots: int = 0,
    kb_dir: Optional[Path] = None,
    time_limit: float = 10.0,
    trace_path: Optional[Path] = None,
    replay_trace: Optional[Path] = None,
    use_knowledge: bool = True,
    use_scene: bool = True,
    use_balance: bool = True,
    on_step: Optional[Callable[[agent.TraceEntry], None]] = None,
) -> agent.Outcome:
    if shots not in (0, 1, 2):
        raise InputError(f"--shots takes 0, 1 or 2, got {shots}", "--shots")
    ctx = Context(kb=kb, scene=scene, kb_dir=kb_dir, time_limit=time_limit, use_knowledge=use_knowledge,
                  use_scene=use_scene, use_balance=use_balance)
    if replay_trace is not None:
        from assemplanner.plan.policy_llm import ReplayPolicy

        chosen: Any = ReplayPolicy(agent.read_trace(replay_trace), str(replay_trace))
    else:
        chosen = make_policy(policy, model, shots)
    outcome: Optional[agent.Outcome] = None
    recorded: list[agent.TraceEntry] = []

    def record(entry: agent.TraceEntry) -> None:
        recorded.append(entry)
        if on_step:
            on_step(entry)

    try:
        outcome = agent.run(request, ctx, chosen, on_step=record)
        return outcome
    finally:
        # The trace is written even when the run refuses or fails: it is how a failure is read.
        if trace_path is not None:
            agent.write_trace(recorded, trace_path)
