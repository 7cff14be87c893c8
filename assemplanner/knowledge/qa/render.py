"""How answers name things: a step described in one sentence, a part with its role, a step's evidence triples."""

from __future__ import annotations

from typing import Optional

from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.qa.answer import Evidence
from assemplanner.knowledge.qa.facts import ProductRef, StepData, Usage
from assemplanner.knowledge.qa.text import join, num


def describe(st: StepData, product: ProductRef, lead: Optional[str] = None) -> str:
    """'Step 3 of connector cm1 is "Install insulator": ...' (or `lead` instead of 'Step 3 of connector cm1 is')."""
    text = (lead if lead is not None else f"Step {st.index} of {product.label} is") + f' "{st.operation}"'
    if st.code:
        text += f" ({st.code})"
    text += f": {st.description}" if st.description else "."
    if not text.endswith((".", "!", "?")):
        text += "."
    said = (st.description or "").lower()
    missing = [u for u in st.usages if u.number and u.number.lower() not in said]
    if missing or (st.usages and not st.description):
        labels = [with_role(u) for u in st.usages if not u.previous or u.role]
        if labels:
            text += f" Parts: {join(labels)}."
    tools = [t for t in st.tools if t.lower() not in said]
    if tools:
        text += f" Tools: {join(tools)}."
    if st.duration is not None:
        text += f" Time: {num(st.duration)} s."
    if st.document:
        text += f" (Source: {st.document}" + (f", line {st.line})" if st.line else ")")
    return text


ROLE_SHORT = {"base": "base part", "assembly": "assembly part", "tooling": "tooling", "product": "product"}


def with_role(u: Usage) -> str:
    label = u.label()
    if u.role:
        label += f" ({ROLE_SHORT[u.role]})"
    if not u.number and not u.previous:
        label += " (no part number given)"
    return label


def step_evidence(st: StepData) -> list[Evidence]:
    return [Evidence(s, compact(p), o, st.document, st.line) for s, p, o in st.triples]


def compact(iri: str) -> str:
    for prefix, ns in v.PREFIXES.items():
        if iri.startswith(ns):
            return f"{prefix}:{iri[len(ns):]}"
    return iri


def step_head(st: StepData, product: ProductRef) -> str:
    """How every answer names a step: "step 8 of connector cm1 (insert pin)"."""
    return f"step {st.index} of {product.label} ({st.operation})"

