"""Yes/no questions about the order of two steps: "is step 3 done before step 5", "does op 60 wait for op 40",
"can the diaphragm go in before the valve seat is pressed", "is it correct that step 4 follows step 2 directly".

The question is split at its order word (grammar.json `sequence`): one step stands on each side, named
by number, operation code, first/last or the operation's own words (the same resolution as everywhere
else; a side that names no step, or two, is refused). The answer is read from the precedence graph, not
from the step numbers: "before" means the later step waits for the earlier one, directly or through
others; two steps on separate branches wait for neither, so "must A be done before B" is no and "can A
be done before B" is yes. "Directly" asks for a direct predecessor only.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Optional

from assemplanner.knowledge.qa import order
from assemplanner.knowledge.qa.answer import Answer, Evidence
from assemplanner.knowledge.qa.facts import OutlineStep, ProductRef, Unanswerable
from assemplanner.knowledge.qa.names import find_step, one_operation, own_words
from assemplanner.knowledge.qa.parse import Parsed
from assemplanner.knowledge.qa.queries import node, ORDER_PAIRS_QUERY
from assemplanner.knowledge.qa.text import code_number, join

if TYPE_CHECKING:
    from assemplanner.knowledge.qa.engine import QAEngine


_NUMBERED = re.compile(r"\b(?:(step|task|stage)|(operation|op))\s*(?:no\.?\s*|number\s+|#\s*)?(\d+)\b")
_SIDE_FILLER = re.compile(r"\b(?:need|needs|have|has|got)\s+to\s+be(?:\s+(?:in|on|done|fitted|finished|complete))?\b|\balready\b|\bfirst\s+of\s+all\b")
_ENDS = re.compile(r"\b(?:the\s+)?(first|last|final|initial)\s+(?:step|operation|task|stage|one)\b")


class _Alike(Unanswerable):
    """One side's words name several operations alike ("the plug": Install plug, Pre-tighten plug)."""

    def __init__(self, steps: list[OutlineStep], words: list[str], product: ProductRef):
        listed = join([f"step {s.index} ({s.operation})" for s in steps])
        super().__init__(f"\"{' '.join(words)}\" could mean {listed} of {product.label}; say which step.")
        self.steps = steps


def step_named(eng: "QAEngine", text: str, product: ProductRef, answer: Answer, whole: str) -> OutlineStep:
    """The one step one side of the question names."""
    outline = eng.outline(product, answer)
    text = _SIDE_FILLER.sub(" ", text)  # "does the hinge pin need to be in already before ..."
    if m := _NUMBERED.search(text):
        n = int(m.group(3))
        if m.group(1) or not any(s.code for s in outline):
            found = [s for s in outline if s.index == n]
        else:
            found = [s for s in outline if s.code and code_number(s.code) == n]
        if not found:
            raise Unanswerable(f"{product.label.capitalize()} has no {m.group(0)}.")
        return found[0]
    if m := _ENDS.search(text):
        return outline[0] if m.group(1) in ("first", "initial") else outline[-1]
    found, words = find_step(text, outline, own_words(product))
    if one_operation(found):
        return found[0]
    loose = eng.loose_words(text, product)
    tie: Optional[Unanswerable] = None
    try:
        st = eng.located(loose, product, answer, whole) if loose else None
    except Unanswerable as e:
        st, tie = None, e
    if found:
        # "torquing the bonnet": Pre-tighten bonnet or Apply torque by name; the one all the words describe
        if st is not None and st.index in {s.index for s in found}:
            return next(s for s in outline if s.index == st.index)
        raise _Alike(found, words, product)
    if tie is not None:
        raise tie
    if st is None:
        raise Unanswerable(f"\"{text.strip()}\" names none of the steps of {product.label}; name them by number or operation.")
    return next(s for s in outline if s.index == st.index)


def _ancestors(eng: "QAEngine", product: ProductRef, answer: Answer) -> tuple[dict[str, set[str]], dict[str, set[str]]]:
    """Each step's direct predecessors and all of them (one query)."""
    direct: dict[str, set[str]] = {}
    for row in eng.select(answer, ORDER_PAIRS_QUERY, prod=node(product.iri)):
        direct.setdefault(row["s"].value, set()).add(row["pre"].value)
    closure: dict[str, set[str]] = {}

    def walk(s: str) -> set[str]:
        if s not in closure:
            closure[s] = set()  # a cycle stops here (kb validate reports cycles)
            out = set(direct.get(s, ()))
            for p in list(out):
                out |= walk(p)
            closure[s] = out
        return closure[s]

    for s in list(direct):
        walk(s)
    return direct, closure


def order_check(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    product = eng.product(parsed, answer)
    t = order.check_tables()
    low = t["confirm"].sub(" ", parsed.text).strip()
    m = order.check_word(low)
    if m is None:
        raise Unanswerable("The question does not say which order it asks about.")
    word = m.group(0)
    lefts, left_alike = _either(eng, low[:m.start()], product, answer, low)
    rights, right_alike = _either(eng, low[m.end():], product, answer, low)
    graph = _ancestors(eng, product, answer)  # once, for every pair below
    if left_alike or right_alike:
        # "is the torque applied before the plug is screwed in": the plug is Install plug or Pre-tighten plug;
        # when every reading gives the same answer, that is the answer, else say which step
        if left_alike and right_alike:
            raise left_alike
        said = [_check(graph, product, answer, t, word, low, a, b) for a in lefts for b in rights]
        if len({v for v, _ in said}) > 1:
            raise left_alike or right_alike
        alike = (left_alike or right_alike).steps
        listed = " or ".join(f"step {s.index} ({s.operation})" for s in alike)
        answer.text = f"{said[0][0]}: on {product.label}, whichever of {listed} is meant: " + "; ".join(w for _, w in said) + "."
        answer.answerable = True
        return
    if len(lefts) > 1 and len(rights) > 1:
        raise Unanswerable("The question names several steps on both sides; ask about one step at a time.")
    if len(lefts) > 1 or len(rights) > 1:
        # "does X wait for both op 30 and op 50": each pair, and the answer is yes only if every pair says yes
        pairs = [(a, b) for a in lefts for b in rights]
        said = [_check(graph, product, answer, t, word, low, a, b) for a, b in pairs]
        verdict = "Yes" if all(v == "Yes" for v, _ in said) else "No"
        answer.text = f"{verdict}: on {product.label}, " + "; ".join(why for _, why in said) + "."
    else:
        verdict, why = _check(graph, product, answer, t, word, low, lefts[0], rights[0])
        answer.text = f"{verdict}: on {product.label}, {why}."
    answer.answerable = True


def _sides(eng: "QAEngine", text: str, product: ProductRef, answer: Answer, whole: str) -> list[OutlineStep]:
    """The steps one side names: several only by number or code ("both op 30 and op 50")."""
    numbered = list(_NUMBERED.finditer(text))
    if len(numbered) > 1:
        return [step_named(eng, n.group(0), product, answer, whole) for n in numbered]
    return [step_named(eng, text, product, answer, whole)]


def _either(eng: "QAEngine", text: str, product: ProductRef, answer: Answer, whole: str) -> tuple[list[OutlineStep], Optional[_Alike]]:
    """The steps one side names, or the operations its words fit alike (with the refusal to give if they disagree)."""
    try:
        return _sides(eng, text, product, answer, whole), None
    except _Alike as alike:
        return alike.steps, alike


def _check(graph: tuple[dict[str, set[str]], dict[str, set[str]]], product: ProductRef, answer: Answer, t: dict,
           word: str, low: str, a: OutlineStep, b: OutlineStep) -> tuple[str, str]:
    """The verdict (Yes, No, Neither, Before) of "is a <word> b" and why, from the precedence graph (_ancestors)."""
    m_at = low.find(word)
    if a.iri == b.iri:
        raise Unanswerable(f"Both sides of the question name step {a.index} ({a.operation}) of {product.label}.")
    direct, closure = graph
    name = {s.iri: f'step {s.index} ("{s.operation}")' for s in (a, b)}
    # "directly or indirectly", "directly or through other steps", "direct or via others": either reach
    is_direct = bool(t["direct"].search(re.sub(r"\bdirect(?:ly)?\s*,?\s+or\s+(?:indirect(?:ly)?|through|via|by\s+way\s+of|further|not)\b", " ", low)))
    preds = direct if is_direct else closure
    for s in (a, b):
        answer.evidence.append(Evidence(s.iri, "ap:operationName", s.operation, None, s.line))
    answer.entities["steps"] = [{"index": s.index, "iri": s.iri, "operation": s.operation} for s in (a, b)]
    a_first, b_first = a.iri in preds.get(b.iri, ()), b.iri in preds.get(a.iri, ())
    how = "directly" if is_direct else "directly or through other steps"
    if t["either"].search(word):
        if not (a_first or b_first):
            return "Neither", (f"{name[a.iri]} and {name[b.iri]} do not wait for each other"
                               + (" directly" if is_direct else "; they can be done in either order"))
        first, then = (a, b) if a_first else (b, a)
        return ("Before" if a_first else "After"), f"{name[first.iri]} comes before {name[then.iri]}, which waits for it ({how})"
    if t["after"].fullmatch(word):
        a, b, a_first, b_first = b, a, b_first, a_first  # "is A after B" is "is B before A"
    possible = bool(t["possible"].search(low[:m_at]))
    if a_first:
        verdict = "Yes"
        why = f"{name[b.iri]} waits for {name[a.iri]} ({how})"
    elif b_first:
        verdict = "No"
        why = f"{name[a.iri]} waits for {name[b.iri]} ({how}), so it comes after it"
    elif possible:
        verdict = "Yes"
        why = f"neither waits for the other: {name[a.iri]} and {name[b.iri]} can be done in either order"
    elif is_direct and a.iri in closure.get(b.iri, ()):
        verdict = "No"
        why = f"{name[b.iri]} waits for {name[a.iri]}, but through other steps, not directly"
    else:
        verdict = "No"
        why = f"neither waits for the other: {name[a.iri]} and {name[b.iri]} can be done in either order"
    return verdict, why


_END_WORDS = re.compile(r"\b(?:the\s+)?(?:very\s+)?(?:first|last|final|initial)\b(?:\s+(?:step|operation|thing|task|one|job))?"
                        r"|\b(?:start|starts|started|begin|begins|end|ends|finish|finishes|close|closes|conclude|concludes)"
                        r"\s+(?:off\s+|up\s+)?(?:by|with)\b|\b(?:work|assembly|the\s+build|the\s+process)\s+(?:on|of)\b")


_LISTED = re.compile(r"\b(?:in|on)\s+the\s+(?:[a-z0-9-]+\s+)?(?:list|sheet|document|table|routing\s+sheet|listing)\b|\blisted\b"
                     r"|\bdocument\s+order\b|\b(?:top|bottom)\s+of\s+the\s+(?:list|sheet|table|page)\b|\bas\s+written\b")


def end_check(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    """"Is it correct that volume calibration is the last thing done on EPP4", "does work on IDR2 start by
    fitting the inner glass": the named step against the steps nothing waits for (last) or that wait for nothing (first)."""
    product = eng.product(parsed, answer)
    end = parsed.feature
    low = order.check_tables()["confirm"].sub(" ", parsed.text, count=1)
    st = step_named(eng, _END_WORDS.sub(" ", low), product, answer, low)
    direct, _ = _ancestors(eng, product, answer)
    outline = eng.outline(product, answer)
    if _LISTED.search(parsed.message or parsed.text):
        # "is apply torque the last step in the prv1 list": the document's own order, not the precedence graph
        ends = [outline[0] if end == "first" else outline[-1]]
    elif end == "first":
        ends = [s for s in outline if not direct.get(s.iri)]
    else:
        waited = {p for ps in direct.values() for p in ps}
        ends = [s for s in outline if s.iri not in waited]
    answer.evidence.append(Evidence(st.iri, "ap:operationName", st.operation, None, st.line))
    answer.entities["step"] = {"index": st.index, "iri": st.iri, "operation": st.operation}
    word = "first" if end == "first" else "last"
    named = join([f'step {s.index} ("{s.operation}")' for s in ends])
    if st in ends and len(ends) == 1:
        answer.text = f'Yes: step {st.index} ("{st.operation}") is the {word} step of {product.label}.'
    elif st in ends:
        answer.text = (f'Yes: step {st.index} ("{st.operation}") is one of the {len(ends)} steps of {product.label} that '
                       + ("wait for no other step" if end == "first" else "no other step waits for") + f": {named}.")
    else:
        answer.text = f'No: the {word} step of {product.label} is {named}, not step {st.index} ("{st.operation}").'
        if len(ends) > 1:
            answer.text = (f'No: step {st.index} ("{st.operation}") is not {word}; the steps of {product.label} that '
                           + ("wait for no other step" if end == "first" else "no other step waits for") + f" are {named}.")
    answer.answerable = True


HANDLERS = {"order_check": order_check, "end_check": end_check}
