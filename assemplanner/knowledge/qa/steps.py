"""Questions about the order of work: a step, the step after or before it (directly or transitively), first and last, the whole process."""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any

from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.qa.answer import Answer, Evidence
from assemplanner.knowledge.qa.facts import Unanswerable
from assemplanner.knowledge.qa.parse import Parsed
from assemplanner.knowledge.qa.queries import END_STEPS_QUERY, node, PROCESS_QUERY, START_STEPS_QUERY
from assemplanner.knowledge.qa.render import describe
from assemplanner.knowledge.qa.text import canon, cap, join

if TYPE_CHECKING:
    from assemplanner.knowledge.qa.engine import QAEngine


def step(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    product = eng.product(parsed, answer)
    steps = eng.targets(parsed, product, answer)
    relation = parsed.step.relation if parsed.step else None
    base = answer.entities["step"]["index"]
    if relation == "next" and len(steps) == 1:
        st = steps[0]
        answer.text = describe(st, product, f"The next step after step {base} of {product.label} is step {st.index},")
    elif relation == "next":
        named = join([f'step {st.index} "{st.operation}"' + (f" ({st.code})" if st.code else "") for st in steps])
        answer.text = f"{len(steps)} steps of {product.label} follow step {base} directly (they wait for it): {named}."
    elif relation in ("after_all", "before_all"):
        named = join([f'step {st.index} "{st.operation}"' + (f" ({st.code})" if st.code else "") for st in steps])
        base_op = answer.entities["step"]["operation"]
        if relation == "before_all":
            answer.text = (f"Before step {base} ({base_op}) of {product.label}, {len(steps)} step{'s' if len(steps) != 1 else ''} "
                           f"must be done (its predecessors, directly or through others): {named}.")
        else:
            answer.text = (f"After step {base} ({base_op}) of {product.label}, {len(steps)} step{'s' if len(steps) != 1 else ''} "
                           f"depend{'s' if len(steps) == 1 else ''} on it, directly or through others: {named}.")
    elif relation == "previous" and len(steps) == 1:
        st = steps[0]
        if st.index == base - 1:
            lead = f"The step before step {base} of {product.label} is step {st.index},"
        else:  # an explicit precedence graph: the predecessor is not the line above
            lead = f"Step {base} of {product.label} comes after step {st.index},"
        answer.text = describe(st, product, lead)
    elif relation == "previous":
        named = join([f'step {st.index} "{st.operation}"' + (f" ({st.code})" if st.code else "") for st in steps])
        answer.text = f"Step {base} of {product.label} comes after {len(steps)} steps (its predecessors): {named}."
    else:
        answer.text = describe(steps[0], product)
    answer.answerable = True


def process(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    product = eng.product(parsed, answer)
    rows = eng.select(answer, PROCESS_QUERY, prod=node(product.iri))
    steps: dict[int, dict[str, Any]] = {}
    for row in rows:
        i = int(row["index"].value)
        st = steps.setdefault(i, {"op": row["op"].value, "parts": [], "iri": row["s"].value, "line": None})
        if row.get("pn") and row["pn"].value not in st["parts"]:
            st["parts"].append(row["pn"].value)
        if row.get("line"):
            st["line"] = int(row["line"].value)
    doc = v.document_name_from_graph(product.graph)
    items = []
    for i in sorted(steps):
        st = steps[i]
        parts = f" ({', '.join(st['parts'])})" if st["parts"] else ""
        items.append(f"{i}. {st['op']}{parts}")
        answer.evidence.append(Evidence(st["iri"], "ap:operationName", st["op"], doc, st["line"]))
    n = len(items)
    if parsed.span:
        end, k = parsed.span
        if k > n:
            raise Unanswerable(f"{cap(product.label)} has only {n} step{'s' if n != 1 else ''}.")
        part = items[:k] if end == "first" else items[n - k:]
        answer.evidence = answer.evidence[:k] if end == "first" else answer.evidence[n - k:]
        answer.text = f"The {end} {k} of the {n} steps of {product.label}: " + "; ".join(part) + "."
        answer.answerable = True
        return
    answer.text = f"{cap(product.label)} is assembled in {n} step{'s' if n != 1 else ''}: " + "; ".join(items) + "."
    answer.answerable = True


def boundary_steps(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    """"Which operations have no predecessor / can start straight away" (or nothing waits for): every such step,
    not the first in document order (a precedence graph can have several)."""
    product = eng.product(parsed, answer)
    start = parsed.intent == "start_steps"
    rows = [r for r in eng.select(answer, START_STEPS_QUERY if start else END_STEPS_QUERY, prod=node(product.iri))
            if r["g"].value == product.graph]
    if not rows:
        raise Unanswerable(f"The document of {product.label} gives no steps.")
    listed = join([f'step {r["index"].value} "{r["op"].value}"' for r in rows])
    n = len(rows)
    if start:
        answer.text = (f"{n} step{'s' if n != 1 else ''} of {product.label} wait{'s' if n == 1 else ''} for no other step "
                       f"(can start at once): {listed}.")
    else:
        answer.text = f"{n} step{'s' if n != 1 else ''} of {product.label} {'have' if n != 1 else 'has'} no step waiting for {'them' if n != 1 else 'it'}: {listed}."
    for r in rows:
        answer.evidence.append(Evidence(r["s"].value, "ap:operationName", r["op"].value, v.document_name_from_graph(product.graph)))
    if (asked := _one_step_asked(eng, parsed, product, answer)) is not None:
        # "can Install spring seat be one of the starting operations", "is op 120 a final operation nothing depends on"
        holds = any(r["s"].value == asked.iri for r in rows)
        answer.text = f"{'Yes' if holds else 'No'}: {answer.text}"
        answer.entities["holds"] = holds
    answer.answerable = True


_YES_NO = re.compile(r"^(?:(?:on|for|in)\s+\S+\s*,\s*)?(?:audit\s+check\s*:\s*)?(?:can|could|does|do|is|are|must|may|has|have)\b")


def _one_step_asked(eng: "QAEngine", parsed: Parsed, product: Any, answer: Answer) -> Any:
    """The one step a yes/no question about the start or end steps names, by its operation's whole name or its op
    code, or None."""
    if not _YES_NO.match(parsed.text):
        return None
    said = f" {canon(parsed.text)} "
    outline = eng.outline(product, answer)
    named = [st for st in outline if canon(st.operation) and f" {canon(st.operation)} " in said]
    longest = max((len(canon(st.operation)) for st in named), default=0)
    named = [st for st in named if len(canon(st.operation)) == longest]
    coded = [st for st in outline if st.code and re.search(rf"\b{re.escape(st.code.lower())}\b", parsed.text)]
    found = {st.iri: st for st in named + coded}
    return next(iter(found.values())) if len(found) == 1 else None


HANDLERS = {"step": step, "process": process, "start_steps": boundary_steps, "end_steps": boundary_steps}
