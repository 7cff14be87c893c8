"""Questions the engine does not answer, and why: precision first, so it never answers a different question.

A query posing as a question (never run), a question about what no process document states
(people, prices, physical values), two questions in one, and a question it cannot read.
Each ends as an answer with `answerable: false` that names no part.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from assemplanner.knowledge.qa.answer import Answer
from assemplanner.knowledge.qa.facts import Unanswerable
from assemplanner.knowledge.qa.parse import Parsed
from assemplanner.knowledge.qa.text import canon, word_match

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


def unsupported(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    # The asked-for thing in the question's words, without part numbers: a refusal names no part.
    asked = " ".join(w for w in (parsed.feature or "").split() if not re.fullmatch(r"[a-z]{0,3}-?\d+[\w-]*", w)) or "this"
    answer.entities["asked"] = asked
    if _stated_value(eng, parsed, answer, asked):
        return
    raise Unanswerable(
        f"The process documents do not state \"{asked}\": the knowledge base holds steps, their order, parts, "
        "tools, part roles and times, so it cannot answer this question."
    )


def ambiguous(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    what = parsed.notes[0] if parsed.notes else "the question asks two things"
    if what.startswith("the question asks both"):
        raise Unanswerable(f"This is two questions in one ({what}); ask them one at a time.")
    raise Unanswerable(f"The embedded engine does not answer a question of this form ({what}); ask about one product and one step at a time.")


def several_steps(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    raise Unanswerable(
        f"The embedded engine gives the time or count of one step or of the whole product, not of \"{parsed.feature}\"; "
        "ask for each step."
    )


HANDLERS = {"several_steps": several_steps, "rejected": rejected, "unknown": unknown, "unsupported": unsupported, "ambiguous": ambiguous}


_NUMBER = r"\d+(?:[.,]\d+)?"


def _stated_value(eng: "QAEngine", parsed: Parsed, answer: Answer, asked: str) -> bool:
    """"What temperature is the heat shrink equipment preheated to on cm19": a physical value is answered only
    where the description of the one step the question names states a number in its unit, quoted as written."""
    from assemplanner.knowledge.qa import grammar, locate
    from assemplanner.knowledge.qa.render import step_evidence

    unit = grammar.tables()["stated_values"].get(asked)
    if unit is None or not parsed.product:
        return False
    unit_re = re.compile(unit[3:] if unit.startswith("re:") else re.escape(unit), re.IGNORECASE)
    product = eng.product(parsed, answer)
    stating = []
    for st in eng.step_profiles(product, answer):
        for sentence in re.split(r"(?<=[.;])\s+", st.description or ""):
            if any(re.search(_NUMBER + r"[^.;]{0,25}$", sentence[:m.start()]) for m in unit_re.finditer(sentence)):
                stating.append((st, sentence.strip()))
    steps = {st.iri: st for st, _ in stating}
    if len(steps) > 1:
        # the question's other words name one of them ("the heat shrink equipment")
        words = [w for w in eng.loose_words(parsed.text, product) if w not in asked.split()]
        try:
            found = locate.locate(words, list(steps.values()), parsed.text) if words else None
        except locate.Tie:
            found = None
        if found is None:
            return False
        stating = [(st, s) for st, s in stating if st.iri == found.step.iri]
    if not stating:
        return False
    st = stating[0][0]
    if len(steps) == 1:
        # the one step that states a value is the step asked about only if the question names no other one ("what
        # torque are the cap screws on the piston cover tightened to" is not the bypass valve's 20 Nm)
        words = [w for w in eng.loose_words(parsed.text, product) if w not in asked.split()]
        try:
            other = locate.locate(words, eng.step_profiles(product, answer), parsed.text) if words else None
        except locate.Tie:
            other = None
        said = canon(f"{st.operation} {st.description or ''}").split()
        if (other is not None and other.step.iri != st.iri and other.score >= 2 * locate.WEIGHTS["operation"]
                and not any(word_match(w, x) for w in canon(other.step.operation).split() for x in said)):
            return False
    quoted = " ".join(s for _, s in stating)
    answer.entities["step"] = {"index": st.index, "iri": st.iri, "operation": st.operation}
    answer.evidence.extend(step_evidence(st))
    answer.text = f"Step {st.index} of {product.label} ({st.operation}) states: \"{quoted}\""
    answer.answerable = True
    return True

