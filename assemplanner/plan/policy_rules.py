"""The rules policy (default, offline): Algorithm 1 of the paper as a deterministic ReAct loop.

Each call to `next` looks at what is known so far (the trace) and takes the first rule that
applies: product unknown -> find_product; process unknown -> get_process; times unknown ->
standard_times; balance not solved -> balance (backtracking to more stations when the cycle
time is infeasible); tools and parts unknown -> get_resources; locations unknown -> locate,
one item per call; too few copies of a tool -> balance again with that tool limited, else a
hand-over; then finish. Conflicts and their resolution are written into the plan (Fig. 2).
"""

from __future__ import annotations

from typing import Any, Optional

from assemplanner.plan.agent import Action, Request, TraceEntry
from assemplanner.plan.tools import Context, available


def _last(trace: list[TraceEntry], tool: str, ok: bool = True) -> Optional[TraceEntry]:
    for entry in reversed(trace):
        if entry.tool == tool and (entry.error is not ok):
            return entry
    return None


class RulesPolicy:
    name = "rules"

    def next(self, request: Request, trace: list[TraceEntry], ctx: Context) -> Action:
        tools = {t.name for t in available(ctx)}
        # 1. Which product (and how many, on how many stations, at what cycle time)?
        found = _last(trace, "find_product")
        if found is None:
            failed = _last(trace, "find_product", ok=False)
            if failed is not None:
                return Action("The instruction does not name one product of the knowledge base: refuse, listing it.",
                              "refuse", {"reason": failed.observation["error"]})
            if "find_product" not in tools:
                return Action("No knowledge base to resolve the product: refuse.", "refuse",
                              {"reason": "planning needs the knowledge base (disabled by --no-knowledge)"})
            return Action("The product is unknown: ask the knowledge base which product the instruction names.",
                          "find_product", {"query": request.instruction})
        product = found.observation["product"]
        quantity = request.quantity or found.observation.get("quantity") or 1
        stations = request.stations or found.observation.get("stations")
        cycle_time = request.cycle_time or found.observation.get("cycle_time")

        # 2. The process.
        process = _last(trace, "get_process")
        if process is None:
            return Action(f"The process of {product} is unknown: ask the knowledge base for its steps.",
                          "get_process", {"product": product})
        steps = process.observation["steps"]
        # 3. Times.
        if process.observation["times_missing"] and _last(trace, "standard_times") is None:
            missing = process.observation["times_missing"]
            return Action(f"The document gives no time for {len(missing)} of {len(steps)} steps: take standard times "
                          "per operation type (estimates).", "standard_times", {"product": product})
        # 4. The line: how many workstations the scene has.
        ws = _last(trace, "workstations")
        if ws is None and "workstations" in tools:
            return Action("How many workstations does the line have?", "workstations", {})
        n_ws = len(ws.observation["workstations"]) if ws else None

        conflicts: list[str] = []
        assumptions: list[str] = []
        # 5. Balance, with the backtracking of Fig. 2.
        balances = [e for e in trace if e.tool == "balance"]
        if "balance" not in tools:
            allocation = _naive(steps, process.observation["precedence"], stations or n_ws or 1)
            assumptions.append("no line balancing (ablation): steps split in document order")
            chosen = None
        else:
            first = self._first_balance(product, steps, stations, cycle_time, n_ws)
            if not balances:
                return Action(first[0], "balance", first[1])
            chosen, action = self._after_balance(product, steps, stations, cycle_time, n_ws, balances, conflicts)
            if action is not None:
                return action
            if chosen is None:
                return self._finish(product, [], quantity, cycle_time, conflicts, assumptions, [])
            allocation = [st["steps"] for st in chosen.observation["stations"]]

        # 6. Tools and parts, 7. their locations.
        res = _last(trace, "get_resources")
        if res is None:
            return Action("Which tools and parts does the process need?", "get_resources", {"product": product})
        needs = res.observation["needs"]
        located = {(e.arguments["item"], e.arguments.get("kind")): e.observation for e in trace if e.tool == "locate" and not e.error}
        if "locate" in tools:
            for need in needs:
                if (need["item"], need["kind"]) not in located:
                    return Action(f"Where does the scene keep {need['kind']} {need['item']}?", "locate",
                                  {"item": need["item"], "kind": need["kind"]})
        # 8. Too few copies of a tool.
        handover: list[str] = []
        if chosen is not None and located:
            copies = {n["item"]: located[(n["item"], "tool")]["quantity"] for n in needs
                      if n["kind"] == "tool" and (n["item"], "tool") in located}
            short = {t: q for t, q in copies.items() if q and _stations_using(allocation, t, steps) > q}
            if short:
                limited = [e for e in balances if e.arguments.get("tool_copies")]
                if not limited:
                    args = dict(chosen.arguments)
                    args["tool_copies"] = {t: q for t, q in copies.items() if q}
                    names = ", ".join(f"{t} ({q})" for t, q in short.items())
                    return Action(f"The scene holds too few copies of {names} for this allocation: balance again "
                                  "with each tool limited to the copies there are.", "balance", args)
                last = limited[-1]
                if last.observation.get("status") in ("optimal", "feasible"):
                    allocation = [st["steps"] for st in last.observation["stations"]]
                    conflicts.append("too few tool copies (" + ", ".join(f"{t}: {q}" for t, q in short.items()) +
                                     f"): rebalanced with the tools limited; cycle time {chosen.observation['cycle_time']:g} s -> "
                                     f"{last.observation['cycle_time']:g} s")
                else:
                    handover = sorted(short)
                    conflicts.append("too few tool copies (" + ", ".join(f"{t}: {q}" for t, q in short.items()) +
                                     "), and no balance fits the copies: the tools are handed over between stations")
        return self._finish(product, allocation, quantity, cycle_time, conflicts, assumptions, handover)

    # ------------------------------------------------------------------ balance rules
    @staticmethod
    def _first_balance(product: str, steps: list, stations: Optional[int], cycle_time: Optional[float],
                       n_ws: Optional[int]) -> tuple[str, dict[str, Any]]:
        n = len(steps)
        if cycle_time is not None:
            cap = stations or n_ws
            args: dict[str, Any] = {"product": product, "cycle_time": cycle_time}
            if cap:
                args["max_stations"] = min(cap, n)
            return (f"Find the fewest stations (at most {cap}) that keep the cycle time within {cycle_time:g} s.", args)
        m = min(stations or n_ws or n, n)
        return (f"Balance the {n} steps over {m} stations for the smallest cycle time (exact).",
                {"product": product, "stations": m})

    @staticmethod
    def _after_balance(product: str, steps: list, stations: Optional[int], cycle_time: Optional[float],
                       n_ws: Optional[int], balances: list[TraceEntry], conflicts: list[str]):
        base = [e for e in balances if not e.arguments.get("tool_copies")]
        ok = [e for e in base if not e.error and e.observation.get("status") in ("optimal", "feasible")]
        last = base[-1]
        if stations is not None and n_ws is not None and stations > n_ws:
            conflicts.append(f"{stations} stations asked for, but the scene has {n_ws} workstations")
            return None, None
        if ok and ok[-1] is last:
            if len(base) > 1:
                used = len(last.observation["stations"])
                conflicts.append(f"the cycle time {cycle_time:g} s is infeasible on {base[0].arguments.get('max_stations')} "
                                 f"stations: backtracked to {used} stations")
            return last, None
        if last.error:
            conflicts.append(f"the balancer failed: {last.observation.get('error')}")
            return None, None
        # Infeasible. Backtrack to more stations, up to the scene's workstations (Fig. 2).
        if cycle_time is not None:
            cap = last.arguments.get("max_stations")
            top = min(n_ws or len(steps), len(steps))
            if cap is not None and cap < top:
                args = {"product": product, "cycle_time": cycle_time, "max_stations": top}
                return None, Action(f"No plan keeps {cycle_time:g} s on {cap} stations: backtrack to {top} stations.",
                                    "balance", args)
            if cap is not None:
                # Even the whole line is too short: ask for the bound that proves it.
                return None, Action(f"{cycle_time:g} s is infeasible on {cap} stations: how many would it need?",
                                    "balance", {"product": product, "cycle_time": cycle_time})
            conflicts.append(f"the cycle time {cycle_time:g} s is infeasible: {last.observation.get('message')}")
            return None, None
        conflicts.append(f"no balance: {last.observation.get('message')}")
        return None, None

    @staticmethod
    def _finish(product: str, allocation: list, quantity: int, cycle_time: Optional[float], conflicts: list[str],
                assumptions: list[str], handover: list[str]) -> Action:
        args: dict[str, Any] = {"product": product, "stations": allocation, "quantity": quantity,
                                "cycle_time_limit": cycle_time, "conflicts": conflicts, "assumptions": assumptions}
        if handover:
            args["handover"] = handover
        return Action("Everything is known: compose the task list and check it.", "finish", args)


def _stations_using(allocation: list[list[int]], tool: str, steps: list[dict[str, Any]]) -> int:
    uses = {s["index"] for s in steps if tool in s["tools"]}
    return sum(1 for st in allocation if uses & set(st))


def _naive(steps: list[dict[str, Any]], precedence: list[list[int]], m: int) -> list[list[int]]:
    """Without a balancer: a topological order cut into m runs of about equal step counts."""
    from graphlib import TopologicalSorter

    graph: dict[int, set[int]] = {s["index"]: set() for s in steps}
    for a, b in precedence:
        graph[b].add(a)
    order = list(TopologicalSorter(graph).static_order())
    m = max(1, min(m, len(order)))
    size = -(-len(order) // m)
    return [order[k:k + size] for k in range(0, len(order), size)]
