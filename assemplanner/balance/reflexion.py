"""`--solver reflexion`: the paper's LLM line-balancing loop (AssemPlanner §3.4, eq. 9-11).

The LineBalanceAgent of the paper follows Reflexion (Shinn et al. 2023): an LLM Actor
proposes an allocation of tasks to stations from the problem context and two memories,
the environment returns feedback, an Evaluator judges it, and Self-Reflexion turns the
judgement into a lesson kept in long-term memory; the loop runs until the objective is
met or a budget of iterations is spent. Here:

- Actor (eq. 9): `LLMClient.complete_json` with `ACTOR_SCHEMA` (stations: lists of task
  IDs in execution order), given the problem, the long-term lessons and the short-term
  memory (this run's proposals and their feedback).
- Environment: our own checker (`assemplanner.balance.checker.violations`) and metrics
  (`assemplanner.balance.metrics`). Every proposal is checked; nothing the model says
  about feasibility or cycle time is trusted.
- Evaluator (eq. 10): by default the metrics themselves (feasible? CT or stations against
  the target and the proven lower bound), since no judgement is needed to compare numbers;
  `evaluator="llm"` adds a model's judgement of the feedback.
- Self-Reflexion (eq. 11): one lesson per unsuccessful iteration, appended to long-term
  memory, which persists to a JSON file when a path is given (`memory_path`).

The result is the best feasible proposal (CT or stations, then tool changes, then
smoothness); NITC is the number of iterations run. No feasible proposal within the budget
raises CheckFailed: an unchecked plan is never returned.
"""

from __future__ import annotations

import json
import os
import time as _time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Optional

from assemplanner.balance import checker
from assemplanner.balance.problem import Problem
from assemplanner.balance.solution import Solution
from assemplanner.balance.spec import Spec, prepare
from assemplanner.errors import CheckFailed, ExternalError, InputError

DEFAULT_ITERATIONS = 8  # the paper's LineBalanceAgent converged in 8 iterations on the valve
SHORT_TERM_SHOWN = 6  # most recent attempts shown to the Actor (keeps prompts bounded)
LESSONS_SHOWN = 8

ACTOR_SCHEMA: dict[str, Any] = {
    "type": "object",
    "required": ["stations"],
    "properties": {
        "reasoning": {"type": "string"},
        "stations": {
            "type": "array",
            "minItems": 1,
            "items": {"type": "array", "items": {"type": ["string", "integer"]}},
        },
    },
    "additionalProperties": False,
}

EVALUATOR_SCHEMA: dict[str, Any] = {
    "type": "object",
    "required": ["judgement"],
    "properties": {"judgement": {"type": "string", "minLength": 1}},
    "additionalProperties": False,
}

REFLECTION_SCHEMA: dict[str, Any] = {
    "type": "object",
    "required": ["lesson"],
    "properties": {"lesson": {"type": "string", "minLength": 3}},
    "additionalProperties": False,
}

ACTOR_SYSTEM = (
    "You are the Actor of a line-balancing agent for an assembly line. You assign every task to a "
    "workstation. Rules: every task appears exactly once; a task's predecessors are on the same or an "
    "earlier station, and on the same station they come first (each station lists its tasks in execution "
    "order); a station's load (sum of its task times) never exceeds the cycle-time limit; respect the "
    "station count and the tool rules. Stations are listed in line order, station 1 first. Learn from the "
    "lessons and from the feedback on earlier proposals."
)

EVALUATOR_SYSTEM = (
    "You are the Evaluator of a line-balancing agent. You receive a proposed allocation and the checker's "
    "and metrics' feedback on it. Judge it in two or three sentences: what is wrong or what limits the "
    "cycle time, and which tasks are involved. The checker is always right about feasibility."
)

REFLECTION_SYSTEM = (
    "You are the Self-Reflexion module of a line-balancing agent. From a proposal, its feedback and the "
    "evaluation, write one lesson (one or two sentences) that will help the Actor make a better allocation "
    "next time. Be specific: name tasks, stations, times or rules. Do not repeat an existing lesson."
)


# ---------------------------------------------------------------------------- memories


@dataclass
class Lesson:
    text: str
    problem: str = ""  # the problem's name, so lessons about the same line come first
    objective: str = ""
    iteration: int = 0
    created: str = ""  # UTC timestamp (ISO 8601)


@dataclass
class LongTermMemory:
    """Lessons kept across runs (the paper's long-term memory). JSON: {"version": 1, "lessons": [...]}."""

    lessons: list[Lesson] = field(default_factory=list)
    path: Optional[Path] = None

    @classmethod
    def load(cls, path: Optional[Path | str]) -> "LongTermMemory":
        if path is None:
            return cls()
        path = Path(path)
        if not path.exists():
            return cls(path=path)
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            lessons = [Lesson(**{k: v for k, v in d.items() if k in Lesson.__dataclass_fields__}) for d in data["lessons"]]
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise InputError(f"not a reflexion memory file ({exc.__class__.__name__}: {exc})", str(path)) from None
        return cls(lessons=lessons, path=path)

    def add(self, lesson: Lesson) -> bool:
        """Append and persist; False when the same lesson is already known."""
        if self.path is not None and self.path.exists():
            # Another run may have written lessons since we loaded: merge rather than overwrite them.
            on_disk = LongTermMemory.load(self.path).lessons
            mine = {_norm(x.text) for x in self.lessons}
            self.lessons += [x for x in on_disk if _norm(x.text) not in mine]
        if any(_norm(old.text) == _norm(lesson.text) for old in self.lessons):
            return False
        self.lessons.append(lesson)
        self.save()
        return True

    def save(self) -> None:
        if self.path is None:
            return
        self.path.parent.mkdir(parents=True, exist_ok=True)
        tmp = self.path.with_name(f".{self.path.name}.{os.getpid()}.tmp")
        data = {"version": 1, "lessons": [asdict(x) for x in self.lessons]}
        tmp.write_text(json.dumps(data, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
        os.replace(tmp, self.path)  # written whole, so a crash never leaves half a memory

    def relevant(self, problem: str, k: int = LESSONS_SHOWN) -> list[Lesson]:
        """The k most recent lessons, those about the same problem first."""
        same = [x for x in self.lessons if x.problem == problem]
        other = [x for x in self.lessons if x.problem != problem]
        return (same[::-1] + other[::-1])[:k]


def _norm(text: str) -> str:
    return " ".join(text.lower().split())


@dataclass
class Attempt:
    """One iteration of this run (an entry of the short-term memory)."""

    iteration: int
    stations: list[list[str]]
    feasible: bool
    violations: list[str]
    value: Optional[float]  # CT (salbp2) or stations used (salbp1), when feasible
    metrics: dict[str, Any]
    feedback: str  # what the environment and the Evaluator said
    lesson: str = ""

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class ReflexionRun:
    """Everything a run did: the checked best solution and the trajectory (for `bench balance`)."""

    solution: Solution
    attempts: list[Attempt]
    lessons: list[Lesson]  # lessons written in this run
    objective_met: bool
    target: float
    stopped_by: str  # "objective" | "budget" | an ExternalError sentence
    llm_trace: list[dict]


# ---------------------------------------------------------------------------- the loop


def solve(
    problem: Problem,
    objective: str,
    time_limit: float = 10.0,
    *,
    client: Any = None,
    model: Optional[str] = None,
    max_iterations: int = DEFAULT_ITERATIONS,
    memory_path: Optional[Path | str] = None,
    target: Optional[float] = None,
    evaluator: str = "metrics",
    **_: Any,
) -> Solution:
    """The registry entry (`solvers.SOLVERS["reflexion"]`); see `run` for the options.

    `time_limit` does not bound the loop (LLM calls are bounded by the client's timeout
    and the loop by `max_iterations`); it is accepted because every solver takes it.
    """
    return run(problem, objective, client=client, model=model, max_iterations=max_iterations,
               memory_path=memory_path, target=target, evaluator=evaluator).solution


def run(
    problem: Problem,
    objective: Optional[str] = None,
    *,
    client: Any = None,
    model: Optional[str] = None,
    max_iterations: int = DEFAULT_ITERATIONS,
    memory_path: Optional[Path | str] = None,
    target: Optional[float] = None,
    evaluator: str = "metrics",
) -> ReflexionRun:
    """Run the Actor / environment / Evaluator / Self-Reflexion loop.

    client: an `assemplanner.llm.LLMClient`; else one is made from `model` / $ASSEMPLANNER_MODEL.
    target: the objective value that ends the loop (CT in seconds for SALBP-2, stations for
    SALBP-1); default the proven lower bound, so the loop stops early only at an optimum.
    evaluator: "metrics" (default) or "llm".
    """
    started = _time.monotonic()
    if client is None:
        from assemplanner.llm import client_from_env

        client = client_from_env(model)
        if client is None:
            raise InputError("the reflexion solver needs a model: give --model or set $ASSEMPLANNER_MODEL", "--model")
    if not isinstance(max_iterations, int) or max_iterations < 1:
        raise InputError(f"the iteration budget must be a positive integer, got {max_iterations!r}", "--iterations")
    if evaluator not in ("metrics", "llm"):
        raise InputError(f"unknown evaluator {evaluator!r} (expected metrics or llm)", "--evaluator")
    spec = prepare(problem, objective)  # rejects infeasible requests with their bound, before any LLM call
    lower = spec.lb if spec.objective == "salbp1" else spec.seconds(spec.lb)
    goal = float(lower if target is None else target)
    memory = LongTermMemory.load(memory_path)
    name = problem.name or problem.source or "problem"
    context = describe(spec)
    ids = set(spec.problem.ids())

    attempts: list[Attempt] = []
    written: list[Lesson] = []
    best: Optional[tuple[tuple, Attempt]] = None
    met = False
    stopped_by = "budget"
    for iteration in range(1, max_iterations + 1):
        try:
            stations = _act(client, context, spec, memory.relevant(name), attempts, ids)
            attempt = _environment(spec, stations, iteration, goal, lower)
            done = attempt.feasible and attempt.value is not None and attempt.value <= goal + 1e-9
            if evaluator == "llm" and not done:  # a met objective needs no judgement
                attempt.feedback += "\nEvaluator: " + _evaluate(client, context, attempt)
            attempts.append(attempt)
            if attempt.feasible:
                rank = (attempt.value, attempt.metrics.get("TCT", 0), attempt.metrics.get("smoothness_index", 0.0))
                if best is None or rank < best[0]:
                    best = (rank, attempt)
                if done:
                    met = True
                    stopped_by = "objective"
                    break
            text = _reflect(client, context, attempt, memory.relevant(name))
            attempt.lesson = text
            lesson = Lesson(text=text, problem=name, objective=spec.objective, iteration=iteration,
                            created=_time.strftime("%Y-%m-%dT%H:%M:%SZ", _time.gmtime()))
            if memory.add(lesson):
                written.append(lesson)
        except ExternalError as exc:
            if best is None:
                raise
            # Iterations already paid for produced a checked plan; keep it and say why the loop stopped.
            stopped_by = f"stopped at iteration {iteration}: {exc.message}"
            break

    iterations = len(attempts)
    if best is None:
        last = attempts[-1]
        why = last.violations[0] if last.violations else "no valid allocation"
        raise CheckFailed(
            f"the reflexion loop found no feasible plan in {len(attempts)} iteration"
            f"{'s' if len(attempts) != 1 else ''} ({client.model}); the last proposal: {why}",
            "--iterations",
        )
    found = best[1]
    from assemplanner.balance.solvers import make_solution

    value = found.value
    status = "optimal" if value is not None and value <= lower + 1e-9 else "feasible"
    unit = "stations" if spec.objective == "salbp1" else "s"
    message = (
        f"reflexion ({client.model}): best plan from iteration {found.iteration} of {iterations}, "
        f"{'CT' if spec.objective == 'salbp2' else 'stations'} {value:g}{'' if unit == 'stations' else ' s'}; "
        + ("objective met" if met else f"target {goal:g} {unit} not met" if stopped_by == "budget" else stopped_by)
    )
    solution = make_solution(
        spec.problem, spec.objective, "reflexion", found.stations, status=status,
        lower_bound=lower, lower_bound_reason=spec.lb_reason, iterations=iterations,
        time_seconds=_time.monotonic() - started, message=message,
    )
    # Checked again as returned (the registry checks it too): the answer is exactly the checked proposal.
    checker.verify(spec.problem, solution, who="reflexion")
    return ReflexionRun(solution, attempts, written, met, goal, stopped_by, list(getattr(client, "trace", [])))


# ---------------------------------------------------------------------------- the parts


def describe(spec: Spec) -> str:
    """The problem as the Actor reads it (the paper gives tasks, times and precedence in prose)."""
    p = spec.problem
    lines = ["Tasks (ID: name, time, tools):"]
    for t in p.tasks:
        tools = f", tools: {', '.join(t.tools)}" if t.tools else ""
        lines.append(f"- {t.id}: {t.name or 'task ' + t.id}, {t.time:g} s{tools}")
    lines.append("Precedence (before -> after): " + (", ".join(f"{a} -> {b}" for a, b in p.precedence) or "none"))
    lines.append(f"Total work content: {p.total_time():g} s.")
    rules = []
    if p.cycle_time is not None:
        rules.append(f"cycle-time limit {p.cycle_time:g} s (no station load above it)")
    if spec.objective == "salbp2":
        if spec.fixed:
            rules.append(f"exactly {spec.m} stations, none empty")
        else:
            rules.append(f"at most {spec.m} stations")
        goal = f"Objective: minimise the cycle time (the largest station load). Proven lower bound: {spec.seconds(spec.lb):g} s."
    else:
        if spec.m is not None:
            rules.append(f"at most {spec.m} stations")
        goal = f"Objective: use as few stations as possible. Proven lower bound: {spec.lb} stations."
    for tool, k in p.tool_copies.items():
        rules.append(f"tool {tool!r} may be needed on at most {k} station{'s' if k != 1 else ''}")
    for st, tools in sorted(p.station_tools.items()):
        rules.append(f"station {st} offers only: {', '.join(tools) or 'no tools'}")
    if p.max_tools_per_station is not None:
        rules.append(f"at most {p.max_tools_per_station} distinct tools per station")
    for g in p.must_share:
        rules.append(f"tasks {', '.join(g)} on one station")
    for g in p.must_not_share:
        rules.append(f"tasks {', '.join(g)} on different stations")
    if rules:
        lines.append("Constraints: " + "; ".join(rules) + ".")
    lines.append(goal)
    lines.append("Tie-breakers: fewer tool changes (consecutive tasks with the same tool share one tool load), then even loads.")
    return "\n".join(lines)


def _act(client: Any, context: str, spec: Spec, lessons: list[Lesson], attempts: list[Attempt], ids: set[str]) -> list[list[str]]:
    """Actor: one proposal, validated against ACTOR_SCHEMA (unknown task IDs are re-asked)."""
    parts = ["Propose an allocation of the tasks to stations.", "", context]
    if lessons:
        parts += ["", "Lessons from earlier runs and iterations (long-term memory):"]
        parts += [f"- {x.text}" for x in lessons]
    if attempts:
        parts += ["", "Your earlier proposals in this run and their feedback (short-term memory):"]
        for a in attempts[-SHORT_TERM_SHOWN:]:
            parts.append(f"Iteration {a.iteration}: {json.dumps(a.stations)}")
            parts.append("  " + a.feedback.replace("\n", "\n  "))
    parts += ["", 'Answer as JSON: {"reasoning": "...", "stations": [["task ID", ...], ...]}, stations in line order, '
              "tasks of a station in execution order."]
    messages = [{"role": "system", "content": ACTOR_SYSTEM}, {"role": "user", "content": "\n".join(parts)}]

    def known(data: Any) -> Optional[str]:
        unknown = [str(t) for st in data["stations"] for t in st if str(t).strip() not in ids]
        if unknown:
            return f"task {unknown[0]} is not in the problem (tasks: {', '.join(spec.problem.ids())})"
        return None

    reply = client.complete_json(messages, ACTOR_SCHEMA, check=known)
    return [[str(t).strip() for t in st] for st in reply.data["stations"]]


def _environment(spec: Spec, stations: list[list[str]], iteration: int, goal: float, lower: float) -> Attempt:
    """The environment: the checker and the metrics, i.e. the feedback the Evaluator judges."""
    from assemplanner.balance.solvers import make_solution

    sol = make_solution(spec.problem, spec.objective, "reflexion", stations, iterations=iteration)
    found = checker.violations(spec.problem, sol)
    m = sol.metrics
    loads = ", ".join(f"station {s.index}: {s.load:g} s" for s in sol.stations)
    if found:
        shown = "; ".join(found[:5]) + (f"; and {len(found) - 5} more" if len(found) > 5 else "")
        feedback = f"Infeasible. {shown}. Loads: {loads}."
        return Attempt(iteration, stations, False, found, None, m, feedback)
    value = float(m["NWU"] if spec.objective == "salbp1" else m["CT"])
    what = "stations" if spec.objective == "salbp1" else "CT"
    unit = "" if spec.objective == "salbp1" else " s"
    verdict = "objective met" if value <= goal + 1e-9 else f"target {goal:g}{unit} not met"
    feedback = (
        f"Feasible. {what} {value:g}{unit} (lower bound {lower:g}{unit}; {verdict}). "
        f"LBR {m['LBR']:.1%}, tool changes {m['TCT']}, smoothness {m['smoothness_index']:g}. Loads: {loads}."
    )
    return Attempt(iteration, stations, True, [], value, m, feedback)


def _evaluate(client: Any, context: str, attempt: Attempt) -> str:
    content = (
        f"Judge this proposal.\n\n{context}\n\nProposal (iteration {attempt.iteration}): {json.dumps(attempt.stations)}\n"
        f"Checker and metrics: {attempt.feedback}\n\nAnswer as JSON: {{\"judgement\": \"...\"}}"
    )
    messages = [{"role": "system", "content": EVALUATOR_SYSTEM}, {"role": "user", "content": content}]
    return client.complete_json(messages, EVALUATOR_SCHEMA).data["judgement"].strip()


def _reflect(client: Any, context: str, attempt: Attempt, lessons: list[Lesson]) -> str:
    known = "\n".join(f"- {x.text}" for x in lessons) or "- (none yet)"
    content = (
        f"Reflect on this attempt and write one lesson.\n\n{context}\n\n"
        f"Proposal (iteration {attempt.iteration}): {json.dumps(attempt.stations)}\n"
        f"Feedback: {attempt.feedback}\n\nLessons already known:\n{known}\n\n"
        'Answer as JSON: {"lesson": "..."}'
    )
    messages = [{"role": "system", "content": REFLECTION_SYSTEM}, {"role": "user", "content": content}]
    return client.complete_json(messages, REFLECTION_SCHEMA).data["lesson"].strip()
