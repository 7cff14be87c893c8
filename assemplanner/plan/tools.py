"""The planner's tools: what SchedAgent can call, each with a JSON schema (paper §3.2, Fig. 2).

The same registry serves both policies: the rules policy calls `call(ctx, name, args)` as an
LLM would, and the llm policy hands `openai_tools()` to the model. Every call is validated
against its schema; an unknown tool, bad arguments or an unknown product/item is an error
observation (`{"error": ...}`), never an exception, so a policy can recover and the trace
counts it.

- KnowledgeAgent: find_product, get_process, standard_times, get_resources, ask_knowledge
- LineBalanceAgent: balance
- scene graph: locate, scene_contents, workstations
- finish: the final allocation (the task list is composed from it and checked)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional

from assemplanner.errors import AssemPlannerError, InputError
from assemplanner.knowledge.model import Product
from assemplanner.scene.model import Scene

ITEM_KINDS = ["part", "tool"]


@dataclass
class Context:
    """What the tools work on: the knowledge base, the scene and the solver budget."""

    kb: Any  # assemplanner.knowledge.store.KnowledgeBase
    scene: Optional[Scene]
    kb_dir: Optional[Path] = None
    time_limit: float = 10.0
    use_knowledge: bool = True  # ablations (bench plan --no-knowledge / --no-scene / --no-balance)
    use_scene: bool = True
    use_balance: bool = True
    products: dict[str, Product] = field(default_factory=dict)
    _catalogue: Optional[list[dict[str, Any]]] = None

    def catalogue(self) -> list[dict[str, Any]]:
        if self._catalogue is None:
            self._catalogue = self.kb.products()
        return self._catalogue

    def product(self, product_id: str) -> Product:
        known = {p["id"].lower(): p["id"] for p in self.catalogue()}
        pid = known.get(str(product_id).strip().lower())
        if pid is None:
            raise InputError(f"the knowledge base has no product {product_id!r}")
        if pid not in self.products:
            self.products[pid] = self.kb.load_product(pid)
        return self.products[pid]


@dataclass
class Tool:
    name: str
    description: str
    parameters: dict[str, Any]
    run: Callable[[Context, dict[str, Any]], dict[str, Any]]
    requires: str = ""  # "knowledge" | "scene" | "balance": the ablation that removes it


def _product_arg(desc: str = "The product ID as the knowledge base writes it, e.g. prv1") -> dict[str, Any]:
    return {"type": "string", "minLength": 1, "maxLength": 200, "description": desc}


# ---------------------------------------------------------------------------- knowledge


def _find_product(ctx: Context, args: dict[str, Any]) -> dict[str, Any]:
    from assemplanner.plan.instruction import parse

    try:
        inst = parse(args["query"], ctx.catalogue())
    except InputError as exc:
        return {"error": exc.message, "products": [{"id": p["id"], "kind": p.get("kind", "")} for p in ctx.catalogue()][:50]}
    p = next(p for p in ctx.catalogue() if p["id"] == inst.product)
    return {"product": inst.product, "kind": p.get("kind", ""), "steps": p.get("steps"), "matched": inst.matched,
            "quantity": inst.quantity, "stations": inst.stations, "cycle_time": inst.cycle_time}


def _get_process(ctx: Context, args: dict[str, Any]) -> dict[str, Any]:
    from assemplanner.plan.times import step_times

    product = ctx.product(args["product"])
    times = step_times(product, ctx.kb_dir)
    return {
        "product": product.id,
        "kind": product.kind,
        "steps": [{
            "index": s.index, "operation": s.operation, "op_code": s.op_code, "op_type": s.op_type,
            "duration": s.duration, "tools": list(s.tools),
            "parts": [{"part_number": u.part_number, "name": u.name, "quantity": u.quantity, "role": u.role}
                      for u in s.parts],
        } for s in product.steps],
        "precedence": [list(e) for e in product.precedence()],
        "times_missing": [i for i, t in times.items() if t["estimated"]],
    }


def _standard_times(ctx: Context, args: dict[str, Any]) -> dict[str, Any]:
    from assemplanner.plan.times import step_times

    product = ctx.product(args["product"])
    times = step_times(product, ctx.kb_dir)
    return {"product": product.id,
            "times": {str(i): {"seconds": t["seconds"], "estimated": t["estimated"], "source": t["source"]}
                      for i, t in times.items()}}


def _get_resources(ctx: Context, args: dict[str, Any]) -> dict[str, Any]:
    from assemplanner.plan.resources import needs

    product = ctx.product(args["product"])
    return {"product": product.id, "needs": [n.to_dict() for n in needs(product)]}


def _ask_knowledge(ctx: Context, args: dict[str, Any]) -> dict[str, Any]:
    from assemplanner.knowledge.qa import answer_question

    answer = answer_question(ctx.kb, args["question"])
    d = answer.to_dict()
    return {"answer": d.get("answer"), "answerable": d.get("answerable"), "intent": d.get("intent")}


# ---------------------------------------------------------------------------- balance


def _even_line(problem: Any, stations: int, time_limit: float) -> Any:
    """The shortest cycle time on exactly `stations` stations (SALBP-2), or None."""
    import dataclasses

    from assemplanner.balance.solvers import solve
    from assemplanner.errors import CheckFailed

    fixed = dataclasses.replace(problem, stations=stations, cycle_time=None, max_stations=None)
    try:
        fixed.validate()
        sol = solve(fixed, solver="exact", time_limit=time_limit)
    except CheckFailed:
        return None
    return sol if sol.stations and sol.status in ("optimal", "feasible") else None


def _cycle_time_bound(tasks: list[Any], stations: int) -> float:
    """A lower bound on the cycle time over `stations` stations: the longest task, and the work
    content shared evenly (rounded up when every time is whole). A station count found under a
    cycle-time limit (SALBP-1) whose cycle time meets it is optimal in both senses."""
    import math

    times = [float(t.time) for t in tasks]
    share = sum(times) / stations
    if all(t.is_integer() for t in times):
        share = math.ceil(share - 1e-9)
    return max(max(times), share)


def _balance(ctx: Context, args: dict[str, Any]) -> dict[str, Any]:
    from assemplanner.balance.problem import Problem, Task
    from assemplanner.balance.solvers import solve
    from assemplanner.errors import CheckFailed
    from assemplanner.plan.resources import step_tools
    from assemplanner.plan.times import step_times

    product = ctx.product(args["product"])
    times = step_times(product, ctx.kb_dir)
    tasks = [Task(id=str(s.index), time=times[s.index]["seconds"], name=s.operation, tools=step_tools(product, s.index))
             for s in product.steps]
    problem = Problem(tasks=tasks, precedence=[(str(a), str(b)) for a, b in product.precedence()], name=product.id,
                      source=f"product {product.id}", stations=args.get("stations"), cycle_time=args.get("cycle_time"),
                      max_stations=args.get("max_stations"), tool_copies=dict(args.get("tool_copies") or {}))
    note = ""
    try:
        problem.validate()
        sol = solve(problem, solver="exact", time_limit=ctx.time_limit)
    except CheckFailed as exc:
        if "is invalid" not in exc.message:
            return {"status": "infeasible", "message": exc.message}
        # The exact solver returned a plan its own checker rejected (seen with some tool-copy
        # limits): never use it; the heuristic's plan, checked the same way, may serve.
        note = f"the exact solver's plan was rejected by the checker ({exc.message}); heuristic plan used, not proven optimal"
        try:
            sol = solve(problem, solver="heuristic", time_limit=ctx.time_limit)
        except CheckFailed as again:
            return {"error": f"{note.split(';')[0]}; the heuristic found no valid plan either ({again.message})"}
        sol.status = "feasible" if sol.status == "optimal" else sol.status
    if sol.status == "infeasible" or not sol.stations:
        return {"status": "infeasible", "lower_bound": sol.lower_bound, "objective": sol.objective,
                "message": sol.message or sol.lower_bound_reason or "no plan meets the constraints"}
    ct_bound = sol.lower_bound if sol.objective == "salbp2" else _cycle_time_bound(tasks, len(sol.stations))
    if sol.objective == "salbp1" and sol.status == "optimal" and sol.cycle_time > ct_bound + 1e-9 and not note:
        # Fewest stations under the limit, then the shortest cycle time on them: a SALBP-1 plan
        # alone may leave one station at the limit and the others idle (295 s where 240 s fits).
        even = _even_line(problem, len(sol.stations), ctx.time_limit)
        if even is not None and even.cycle_time <= sol.cycle_time:
            if even.status == "optimal":
                ct_bound = even.lower_bound
            sol.stations, sol.cycle_time, sol.metrics = even.stations, even.cycle_time, even.metrics
    return {
        "status": sol.status,
        "objective": sol.objective,
        "cycle_time": sol.cycle_time,
        "lower_bound": sol.lower_bound,
        "lower_bound_reason": sol.lower_bound_reason,
        "optimal": sol.status == "optimal",
        "cycle_time_bound": ct_bound,
        "stations": [{"index": st.index, "steps": [int(t) for t in st.tasks], "load": st.load, "tools": list(st.tools)}
                     for st in sol.stations],
        "metrics": dict(sol.metrics),
        "estimated_times": any(t["estimated"] for t in times.values()),
        **({"note": note} if note else {}),
    }


# ---------------------------------------------------------------------------- scene


def _locate(ctx: Context, args: dict[str, Any]) -> dict[str, Any]:
    found = ctx.scene.locate(args["item"], args.get("kind"))
    if not found:
        return {"item": args["item"], "kind": args.get("kind"), "locations": [], "quantity": 0,
                "note": f"the scene {ctx.scene.name} holds no {args.get('kind') or 'item'} {args['item']!r}"}
    return {"item": found[0].item, "kind": found[0].kind, "locations": [loc.to_dict() for loc in found],
            "quantity": ctx.scene.quantity(args["item"], args.get("kind"))}


def _scene_contents(ctx: Context, args: dict[str, Any]) -> dict[str, Any]:
    kind = args.get("kind")
    return {"scene": ctx.scene.name, "items": [
        {"item": s.item, "kind": s.kind, "quantity": s.quantity} for s in ctx.scene.stock if kind in (None, s.kind)]}


def _workstations(ctx: Context, args: dict[str, Any]) -> dict[str, Any]:
    return {"scene": ctx.scene.name, "workstations": [
        {"index": w.index, "name": w.name, "robot": w.robot.name if w.robot else None} for w in ctx.scene.workstations]}


def _finish(ctx: Context, args: dict[str, Any]) -> dict[str, Any]:
    return {"accepted": True}  # the agent composes and checks the plan from these arguments


TOOLS: dict[str, Tool] = {t.name: t for t in [
    Tool("find_product", "Find the knowledge-base product an instruction or phrase names (by ID or kind). "
         "Fails with the candidates when the words fit several products or none.",
         {"type": "object", "properties": {"query": {"type": "string", "minLength": 1, "maxLength": 2000}},
          "required": ["query"], "additionalProperties": False}, _find_product, "knowledge"),
    Tool("get_process", "The product's assembly steps (operation, type, time, tools, parts with roles) and precedence.",
         {"type": "object", "properties": {"product": _product_arg()}, "required": ["product"],
          "additionalProperties": False}, _get_process, "knowledge"),
    Tool("standard_times", "Step times: the document's, else standard times per operation type (marked estimated).",
         {"type": "object", "properties": {"product": _product_arg()}, "required": ["product"],
          "additionalProperties": False}, _standard_times, "knowledge"),
    Tool("get_resources", "Every tool and part the product's process needs, with the steps that use each.",
         {"type": "object", "properties": {"product": _product_arg()}, "required": ["product"],
          "additionalProperties": False}, _get_resources, "knowledge"),
    Tool("ask_knowledge", "Ask the knowledge base a question about a process in plain words (grounded QA).",
         {"type": "object", "properties": {"question": {"type": "string", "minLength": 1, "maxLength": 2000}},
          "required": ["question"], "additionalProperties": False}, _ask_knowledge, "knowledge"),
    Tool("balance", "Balance the product's steps over workstations with an exact solver: give `stations` to minimise "
         "the cycle time, or `cycle_time` (with `max_stations`) to minimise stations; `tool_copies` limits a tool to "
         "that many stations. Returns the allocation, the proven lower bound and whether it is optimal.",
         {"type": "object", "properties": {
             "product": _product_arg(),
             "stations": {"type": "integer", "minimum": 1, "maximum": 1000},
             "cycle_time": {"type": "number", "exclusiveMinimum": 0, "maximum": 1e9},
             "max_stations": {"type": "integer", "minimum": 1, "maximum": 1000},
             "tool_copies": {"type": "object", "additionalProperties": {"type": "integer", "minimum": 0}},
         }, "required": ["product"], "additionalProperties": False}, _balance, "balance"),
    Tool("locate", "Where the scene stores a part (by part number) or a tool (by name): room, shelf, slot, position, quantity.",
         {"type": "object", "properties": {"item": {"type": "string", "minLength": 1, "maxLength": 500},
                                           "kind": {"enum": ITEM_KINDS}},
          "required": ["item"], "additionalProperties": False}, _locate, "scene"),
    Tool("scene_contents", "Every item the scene stores, with quantities.",
         {"type": "object", "properties": {"kind": {"enum": ITEM_KINDS}}, "additionalProperties": False},
         _scene_contents, "scene"),
    Tool("workstations", "The scene's workstations in line order, with their robots.",
         {"type": "object", "properties": {}, "additionalProperties": False}, _workstations, "scene"),
    Tool("finish", "Finish: the station allocation to build the task list from (steps per station, in execution "
         "order). `handover` lists tools handed between stations because the scene has too few copies.",
         {"type": "object", "properties": {
             "product": _product_arg(),
             "stations": {"type": "array", "maxItems": 1000,
                          "items": {"type": "array", "items": {"type": "integer", "minimum": 1}}},
             "handover": {"type": "array", "items": {"type": "string"}},
             "quantity": {"type": "integer", "minimum": 1, "maximum": 1000000},
             "cycle_time_limit": {"type": ["number", "null"]},
             "conflicts": {"type": "array", "items": {"type": "string", "maxLength": 2000}},
             "assumptions": {"type": "array", "items": {"type": "string", "maxLength": 2000}},
             "summary": {"type": "string", "maxLength": 4000},
         }, "required": ["product", "stations"], "additionalProperties": False}, _finish),
]}


def available(ctx: Context) -> list[Tool]:
    """The tools this context offers (the ablations remove the knowledge, scene or balance tools)."""
    off = {"knowledge": not ctx.use_knowledge, "scene": not ctx.use_scene or ctx.scene is None,
           "balance": not ctx.use_balance}
    return [t for t in TOOLS.values() if not off.get(t.requires, False)]


def openai_tools(ctx: Context) -> list[dict[str, Any]]:
    return [{"type": "function", "function": {"name": t.name, "description": t.description, "parameters": t.parameters}}
            for t in available(ctx)]


def call(ctx: Context, name: str, arguments: Any) -> tuple[dict[str, Any], bool]:
    """Run one tool call; (observation, failed). Never raises for a bad call."""
    import jsonschema

    tool = next((t for t in available(ctx) if t.name == name), None)
    if tool is None:
        return {"error": f"unknown tool {name!r}; tools: {', '.join(t.name for t in available(ctx))}"}, True
    if not isinstance(arguments, dict):
        return {"error": f"the arguments of {name} must be a JSON object"}, True
    errors = sorted(jsonschema.Draft202012Validator(tool.parameters).iter_errors(arguments), key=lambda e: list(e.path))
    if errors:
        path = "/".join(str(p) for p in errors[0].absolute_path) or "(arguments)"
        return {"error": f"invalid arguments for {name} at {path}: {errors[0].message}"}, True
    try:
        observation = tool.run(ctx, arguments)
    except AssemPlannerError as exc:
        return {"error": exc.message}, True
    return observation, "error" in observation
