"""The llm policy: a model drives the same tools through litellm tool calling (paper §3.2).

The model sees the instruction, the tool schemas and, with `--shots 1|2`, worked examples:
transcripts of the rules policy planning *other* products of the same knowledge base (never
the one being planned). Each turn it makes one tool call; the agent runs it through the same
validated interface as the rules policy, so an unknown tool, arguments off the schema or an
item the knowledge base does not have come back as error observations that the model can
recover from and the trace counts. A reply without a tool call is such an error too.
"""

from __future__ import annotations

import json
import re
from typing import Any, Optional

from assemplanner.plan.agent import Action, Request, TraceEntry
from assemplanner.plan.tools import Context, openai_tools

SYSTEM = """You are SchedAgent, the task planner of a flexible assembly line.
Plan the instruction by calling tools, one call per turn:
1. find_product with the instruction; 2. get_process; 3. standard_times if times are missing;
4. workstations; 5. balance (stations = the workstations, unless the instruction says otherwise);
6. get_resources; 7. locate every tool and part; 8. if the scene has fewer copies of a tool than
the stations that use it, balance again with tool_copies; 9. finish with the allocation of the
balance you chose (steps per station, in execution order).
Use only facts the tools return. Never invent a product, step, part or location."""

OBS_LIMIT = 6000  # characters of an observation shown to the model


def _dump(obj: Any) -> str:
    text = json.dumps(obj, ensure_ascii=False, default=str)
    return text if len(text) <= OBS_LIMIT else text[:OBS_LIMIT] + " ...(truncated)"


class LLMPolicy:
    name = "llm"

    def __init__(self, client: Any, shots: int = 0):
        self.client = client
        self.shots = max(0, min(2, int(shots)))
        self._shot_messages: Optional[list[dict[str, Any]]] = None

    # ------------------------------------------------------------------ shots
    def shot_products(self, ctx: Context, planned: str) -> list[str]:
        others = [p["id"] for p in ctx.catalogue() if p["id"].lower() != planned.lower()]
        return others[: self.shots]

    def _shots(self, request: Request, ctx: Context) -> list[dict[str, Any]]:
        if self._shot_messages is not None:
            return self._shot_messages
        out: list[dict[str, Any]] = []
        if self.shots:
            from assemplanner.plan.agent import run
            from assemplanner.plan.instruction import resolve_product
            from assemplanner.plan.policy_rules import RulesPolicy

            try:
                planned, _ = resolve_product(request.instruction, ctx.catalogue())
            except Exception:  # noqa: BLE001 - an unresolvable instruction still gets examples of other products
                planned = ""
            for pid in self.shot_products(ctx, planned):
                try:
                    example = run(Request(f"assemble one {pid}"), ctx, RulesPolicy())
                except Exception:  # noqa: BLE001 - a product that cannot be planned is no example
                    continue
                lines = [f"Example: instruction 'assemble one {pid}'."]
                for e in example.trace:
                    lines.append(f"call {e.tool}({_dump(e.arguments)}) -> {_dump(e.observation)[:400]}")
                out.append({"role": "user", "content": "\n".join(lines)})
        self._shot_messages = out
        return out

    # ------------------------------------------------------------------ the turn
    def messages(self, request: Request, trace: list[TraceEntry], ctx: Context) -> list[dict[str, Any]]:
        msgs: list[dict[str, Any]] = [{"role": "system", "content": SYSTEM}, *self._shots(request, ctx)]
        ask = f"Instruction: {request.instruction}"
        for key, value in (("stations", request.stations), ("cycle time (s)", request.cycle_time),
                           ("quantity", request.quantity)):
            if value is not None:
                ask += f"\n{key}: {value}"
        msgs.append({"role": "user", "content": ask})
        for e in trace:
            call_id = f"call_{e.step}"
            if not re.fullmatch(r"[A-Za-z0-9_-]{1,64}", e.tool or ""):
                # A reply with no (or an unnameable) call: providers refuse such a name in the
                # history, so it goes back as text and the error as the next user turn.
                msgs.append({"role": "assistant", "content": e.thought or str(e.arguments)[:2000]})
                msgs.append({"role": "user", "content": f"Error: {_dump(e.observation)} Call one of the tools."})
                continue
            msgs.append({"role": "assistant", "content": e.thought or None, "tool_calls": [
                {"id": call_id, "type": "function",
                 "function": {"name": e.tool or "none", "arguments": json.dumps(e.arguments, default=str)}}]})
            msgs.append({"role": "tool", "tool_call_id": call_id, "content": _dump(e.observation)})
        return msgs

    def next(self, request: Request, trace: list[TraceEntry], ctx: Context) -> Action:
        reply = self.client.complete_tools(self.messages(request, trace, ctx), openai_tools(ctx), validate=False)
        tokens = int((reply.usage or {}).get("total_tokens") or 0)
        if not reply.tool_calls:
            return Action(reply.text or "", "(no tool call)", {"text": reply.text or ""}, tokens)
        call = reply.tool_calls[0]  # one call per turn: the loop observes before acting again
        args = call.get("arguments")
        return Action(reply.text or "", call.get("name") or "(unnamed)", args if args is not None else {"_raw": call.get("raw_arguments")}, tokens)


class ReplayPolicy:
    """`plan --replay-trace`: the recorded actions again, in order; the tools run afresh offline."""

    name = "replay"

    def __init__(self, entries: list[dict[str, Any]], source: str):
        self.entries = entries
        self.source = source
        self.recorded_policy = next((e.get("policy") for e in entries if e.get("policy")), None)

    def next(self, request: Request, trace: list[TraceEntry], ctx: Context) -> Action:
        from assemplanner.errors import InputError

        if len(trace) >= len(self.entries):
            raise InputError("the trace ends before the plan was finished", self.source)
        e = self.entries[len(trace)]
        return Action(str(e.get("thought", "")), e["tool"], e["arguments"] if isinstance(e["arguments"], dict) else {},
                      int(e.get("tokens") or 0))
