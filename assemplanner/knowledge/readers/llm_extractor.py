"""`kb ingest --extractor llm`: free-form process documents to the document model, by a model.

For documents no rule-based reader understands (issue 3, "The LLM gateway"), the model
reads the text, with its lines numbered so that it can say where each step is written,
and answers with the document model itself (`model.DOCUMENT_SCHEMA`), validated through
`LLMClient.complete_json`. Structured extraction of this kind is the knowledge-graph
construction step of the paper (§3.3): the graph must hold only what the document says,
so the extractor refuses to invent. Every part number, product ID and line number the
model returns must occur in the document; otherwise the model is shown what it invented
and asked again (bounded), and if it persists the document is rejected with an
InputError that names the part.
"""

from __future__ import annotations

import re
from typing import Any, Optional

from assemplanner.errors import ExternalError, InputError
from assemplanner.knowledge.model import DOCUMENT_SCHEMA, ROLE_LABELS, Product, products_from_dict

NAME = "llm"

SYSTEM = (
    "You convert assembly process documents into structured data. Use only what the document states: "
    "never invent products, steps, part numbers, tools, quantities or times; leave a field out when the "
    "document does not give it. The document's lines are numbered ('12| text'); give each product and each "
    "step the number of the line where it is written ('line'). Keep steps in document order and number them "
    "from 1 ('index'). 'predecessors' lists step indices only when the document states them. Part roles: "
    + "; ".join(f"{role} = {label}" for role, label in ROLE_LABELS.items())
    + "; mark 'the previous step assembly' (the work piece so far) with previous_assembly true and no "
    "part number. Durations are in seconds."
)


def number_lines(text: str) -> str:
    """The text with 1-based line numbers, the form the model sees and cites."""
    lines = text.splitlines()
    width = len(str(len(lines))) if lines else 1
    return "\n".join(f"{i:>{width}}| {line}" for i, line in enumerate(lines, start=1))


def extract(text: str, source: str, client: Any, *, max_reasks: int = 2) -> list[Product]:
    """Products read from `text` by the model behind `client` (an `assemplanner.llm.LLMClient`).

    Raises InputError (naming `source`) when the document is empty or the model keeps
    returning a part that is not in it, and ExternalError when the model fails otherwise.
    """
    lines = text.splitlines()
    if not any(line.strip() for line in lines):
        raise InputError("the document is empty", source)
    messages = [
        {"role": "system", "content": SYSTEM},
        {
            "role": "user",
            "content": f"Extract every product and its assembly steps from the document {source!r}.\n\n"
            + number_lines(text),
        },
    ]
    last: dict[str, Optional[str]] = {"problem": None, "part": None}

    def check(data: Any) -> Optional[str]:
        problem, part = _ungrounded(data, text, len(lines))
        last["problem"], last["part"] = problem, part
        return problem

    try:
        reply = client.complete_json(messages, DOCUMENT_SCHEMA, max_reasks=max_reasks, check=check)
    except ExternalError as exc:
        # Inventing is a fact about the document and the model together, not a provider failure:
        # the user must see which part, and the file it was meant to come from.
        if last["problem"] and str(exc).endswith(last["problem"]):
            if last["part"]:
                raise InputError(
                    f"the model keeps naming part {last['part']}, which does not occur in the document "
                    f"({max_reasks + 1} tries); extract it with a rule-based reader or fix the document",
                    source,
                ) from None
            raise InputError(f"the model's extraction is not grounded in the document: {last['problem']}", source) from None
        raise
    products = products_from_dict(reply.data, where=source)
    for product in products:
        for step in product.steps:
            if not step.text and step.line and 1 <= step.line <= len(lines):
                # The source line is the evidence QA cites; take it from the document, not the model.
                step.text = lines[step.line - 1].strip()
    return products


def _occurs(needle: str, text: str) -> bool:
    # Part numbers are codes like p44 or 7-301: match whole tokens, not substrings of longer codes.
    pattern = r"(?<![A-Za-z0-9])" + re.escape(needle.strip()) + r"(?![A-Za-z0-9])"
    return re.search(pattern, text, re.IGNORECASE) is not None


def _ungrounded(data: Any, text: str, n_lines: int) -> tuple[Optional[str], Optional[str]]:
    """(a sentence for the re-ask, the invented part number or None); (None, None) when grounded."""
    for product in data.get("products", []):
        pid = product.get("id", "")
        if not _occurs(pid, text):
            return f"product ID {pid!r} does not occur in the document; use the ID the document writes", None
        for key, line in [("product " + pid, product.get("line"))] + [
            (f"step {s.get('index', i)} of {pid}", s.get("line")) for i, s in enumerate(product.get("steps", []), 1)
        ]:
            if line is not None and not 1 <= line <= n_lines:
                return f"{key} cites line {line}, but the document has lines 1 to {n_lines}", None
        for i, step in enumerate(product.get("steps", []), start=1):
            for usage in step.get("parts", []):
                number = usage.get("part_number")
                if number and not _occurs(number, text):
                    return (
                        f"part number {number!r} (step {step.get('index', i)} of {pid}) does not occur in the "
                        "document; give only part numbers the document writes, or none",
                        number,
                    )
    return None, None
