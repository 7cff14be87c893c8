"""Questions about the order of work: a step, the step after or before it (directly or transitively), first and last, the whole process."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.qa.answer import Answer, Evidence
from assemplanner.knowledge.qa.facts import Unanswerable
from assemplanner.knowledge.qa.parse import Parsed
from assemplanner.knowledge.qa.queries import node, PROCESS_QUERY
from assemplanner.knowledge.qa.render import describe
from assemplanner.knowledge.qa.text import cap, join

if TYPE_CHECKING:
    from assemplanner.knowledge.qa.engine import QAEngine


def rejected(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    raise Unanswerable(
        "This looks like a query or an update rather than a question about an assembly process, "
        "so it was not run; ask in words, e.g. \"What is step 1 of connector cm1?\"."
    )


def unknown(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    if parsed.unknown_product and not parsed.product:
        raise Unanswerable(f"{parsed.unknown_product} is not in the knowledge base.")
    note = "" if eng.has_model else " With --model, an LLM answers from the retrieved evidence."
    raise Unanswerable(
        "The embedded engine could not interpret this question as one about a product's steps, parts, tools, roles, "
        f"times or operations; the closest facts in the knowledge base are listed as evidence.{note}"
    )


def step(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    product = eng.product(parsed, answer)
    steps = eng.targets(parsed, product, answer)
    relation = parsed.step.relation if parsed.step else None
    base = answer.entities["step"]["index"]
    if relation == "next":
        st = steps[0]
        answer.text = describe(st, product, f"The next step after step {base} of {product.label} is step {st.index},")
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
    answer.text = f"{cap(product.label)} is assembled in {n} step{'s' if n != 1 else ''}: " + "; ".join(items) + "."
    answer.answerable = True


HANDLERS = {"rejected": rejected, "unknown": unknown, "step": step, "process": process}
