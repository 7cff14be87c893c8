"""Questions about numbers: how many steps, how long a step takes, the total assembly time."""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.qa.answer import Answer, Evidence
from assemplanner.knowledge.qa.facts import OutlineStep, ProductRef, Unanswerable
from assemplanner.knowledge.qa.names import find_step, own_words
from assemplanner.knowledge.qa.parse import THE_TWO, Parsed, StepRef
from assemplanner.knowledge.qa.queries import COUNT_QUERY, node, PROCESS_QUERY, TIMES_QUERY
from assemplanner.knowledge.qa.render import step_head
from assemplanner.knowledge.qa.sequence import step_named
from assemplanner.knowledge.qa.text import canon, cap, join, natural, num

if TYPE_CHECKING:
    from assemplanner.knowledge.qa.engine import QAEngine


def count(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    product = eng.product(parsed, answer)
    if parsed.counted in ("tools", "parts") and parsed.step is not None and not parsed.step.relation:
        return _count_in_step(eng, parsed, product, answer)
    if parsed.counted == "tools":
        return _count_tools(eng, product, answer)
    if parsed.counted == "parts":
        return _count_parts(eng, product, answer)
    if parsed.step is not None and parsed.step.relation:
        return _count_related(eng, parsed, product, answer)
    if parsed.step is None and len(named := _tool_or_part_named(eng, parsed, product, answer)) == 1:
        return _count_using(eng, named[0], product, answer)  # "in how many steps is the thread tightening tool used"
    if (none := re.search(r"\b(?:no|without)\s+(?:any\s+)?(parts?|tools?)\b", parsed.text)) and parsed.step is None:
        # "how many operations of prv1 list no parts at all": the steps that name none
        tools = none.group(1).startswith("tool")
        empty = [st for st in eng.step_profiles(product, answer)
                 if not (st.tools if tools else [u for u in st.usages if not u.previous or u.role])]
        answer.text = (f"{len(empty)} step{'s' if len(empty) != 1 else ''} of {product.label} name{'s' if len(empty) == 1 else ''} no "
                       f"{'tool' if tools else 'part'}" + (f": {join([f'step {st.index} ({st.operation})' for st in empty])}." if empty else "."))
        answer.entities["figure"] = len(empty)
        answer.answerable = True
        return
    rows = eng.select(answer, COUNT_QUERY, prod=node(product.iri))
    n = int(rows[0]["n"].value) if rows else 0
    answer.evidence.append(Evidence(product.iri, "ap:hasStep", f"{n} steps", v.document_name_from_graph(product.graph)))
    answer.text = f"{cap(product.label)} has {n} step{'s' if n != 1 else ''}."
    answer.answerable = True
    answer.entities["figure"] = n


def _tool_or_part_named(eng: "QAEngine", parsed: Parsed, product: ProductRef, answer: Answer) -> list[str]:
    """The tool or part names of the product the question names (not its kind)."""
    from assemplanner.knowledge.qa.focus import named_things

    own = {canon(n) for st in eng.step_profiles(product, answer) for n in [*st.tools, *(u.name for u in st.usages if u.name)]}
    return [n for n in named_things(parsed.text, own) if n not in canon(product.kind)]


def _count_using(eng: "QAEngine", name: str, product: ProductRef, answer: Answer) -> None:
    from assemplanner.knowledge.qa.features import feature_matches

    steps = sorted({(h["index"], h["op"]) for h in feature_matches(eng, answer, name, product) if h["how"] in ("tool", "part")})
    if not steps:
        raise Unanswerable(f"No step of {product.label} names {name}.")
    n = len(steps)
    answer.text = (f"{n} step{'s' if n != 1 else ''} of {product.label} use{'s' if n == 1 else ''} the {name}: "
                   + join([f"step {i} ({op})" for i, op in steps]) + ".")
    answer.answerable = True


# A wait the material needs ("how long must the glue cure before the grip test", "drying time of the paint"): not
# the time of the step that applies it, unless a step's own words are the wait ("Cure adhesive", "dwell 30 s")
_WAIT = re.compile(r"\b(?:cur(?:e|es|ed|ing)|dr(?:y|ies|ied|ying)|harden\w*|dwell\w*|settl\w+|soak\w*)\b")


def duration(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    product = eng.product(parsed, answer)
    sentences = []
    known = False
    found = eng.targets(parsed, product, answer)
    if (m := _WAIT.search(parsed.text)) and not any(_WAIT.search(f"{st.operation} {st.description}".lower()) for st in found):
        raise Unanswerable(f"The documents state no {m.group(0)} time for {product.label}: the step times they state are "
                           "the times of the operations, not of what the material needs afterwards.")
    for st in found:
        if st.duration is None:
            sentences.append(f"The document does not state the duration of {step_head(st, product)}.")
        else:
            known = True
            sentences.append(f"{cap(step_head(st, product))} takes {num(st.duration)} s.")
    answer.text = " ".join(sentences)
    answer.answerable = known
    if len(found) == 1 and known:
        answer.entities["figure"] = found[0].duration


# What a summed-time question says besides its two steps
_SUM_WORDS = re.compile(r"\b(?:both\s+(?:times|steps|operations|ops)|(?:the\s+)?times?\s+(?:of|for)|summed|sum\s+of|added\s+(?:up|together)|combined|together|"
                        r"in\s+total|total|how\s+(?:many\s+(?:seconds|minutes)|long|much\s+time)|(?:do|does|will|would)\s+(?:they|these|those|it|that)\s+take|take|takes|"
                        r"what\s+is|what\s+are|what's|give\s+me|tell\s+me|seconds|minutes|time|duration)\b")
_SUM_SPLIT = re.compile(r"\s*(?:,\s*)?(?:\bplus\b|\+|\band\b|\btogether\s+with\b)\s*")


_ALL_TIMES = re.compile(r"\b(?:step\s+times|(?:assembly|build|work|total)\s+time|all\s+(?:the\s+|its\s+)?(?:\w+\s+)?(?:steps|ops|operations))\b")
# "(ops 60 and 70)", "the three thread-tightening ops (60, 70 and 120)": the numbers in brackets say which steps
_NUMBERED = re.compile(r"(?:\b(?P<w>ops?|operations?|steps?)\s*)?\(\s*(?:(?P<w2>ops?|operations?|steps?)\s*)?"
                       r"(?P<ns>\d+(?:\s*(?:,|and|&|\+|plus)\s*(?:(?:ops?|operations?|steps?)\s*)?\d+)+)\s*\)")


def summed_time(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    """The times of two named steps added up; each side named as a yes/no order question names one (sequence.py)."""
    product = eng.product(parsed, answer)
    if (m := _NUMBERED.search(parsed.text)) and (m.group("w") or m.group("w2")):
        # "pre-tighten plus final torque on the bonnet (ops 60 and 70)": the numbers say which steps
        word = "op" if (m.group("w") or m.group("w2")).startswith("op") else "step"
        steps = [step_named(eng, f"{word} {n}", product, answer, parsed.text) for n in dict.fromkeys(re.findall(r"\d+", m.group("ns")))]
        if len({s.index for s in steps}) == len(steps):
            return summed_steps(eng, steps, product, answer)
    text = re.sub(rf"(?<![\w-]){re.escape(product.id.lower())}(?![\w-])", " ", parsed.text)
    text = re.sub(r"^\s*(?:on|for|in|at)\s+[,:]?|\s*[,:;]\s*(?:on|for|in|at)?\s*$", " ", _SUM_WORDS.sub(" ", text))
    sides = [s.strip(" ,;:-") for s in _SUM_SPLIT.split(text)]
    sides = [s for s in sides if re.search(r"[a-z]{3,}|\d", s) and not re.fullmatch(r"(?:on|for|in|at|the|of|step|steps)", s)]
    if len(sides) != 2 and (m := THE_TWO.search(parsed.text)):
        # "the two O-ring fitting jobs on prv1 ... together": the two steps those words name
        outline, own = eng.outline(product, answer), own_words(product)
        found, _ = find_step(m.group(1), outline, own)
        if len({s.index for s in found}) != 2:  # "the two O-ring fitting jobs": the thing they work on names them
            found, _ = find_step(re.sub(r"(?<![\w-])[a-z]{3,}(?:ing|ed)\b", " ", m.group(1)), outline, own)
        if len({s.index for s in found}) == 2:
            return summed_steps(eng, sorted({s.index: s for s in found}.values(), key=lambda s: s.index), product, answer)
    if len(sides) != 2 and _ALL_TIMES.search(parsed.text) and not find_step(" ".join(sides), eng.outline(product, answer), own_words(product))[0]:
        return total_time(eng, parsed, answer)  # "what do the step times of SKM6 add up to": every step's
    if len(sides) != 2:
        raise Unanswerable("The question adds up step times, but its steps are not two clear ones; ask for each step's time.")
    steps = [step_named(eng, side, product, answer, parsed.text) for side in sides]
    if steps[0].index == steps[1].index:
        raise Unanswerable(f"Both sides of the sum name step {steps[0].index} of {product.label}; name two steps.")
    summed_steps(eng, steps, product, answer)


ASKS_TIME = re.compile(r"\bhow\s+(?:long|much\s+time|many\s+(?:seconds|minutes|secs|mins))\b|\b(?:time|duration|seconds|minutes)\b")


def summed_steps(eng: "QAEngine", steps: list[OutlineStep], product: ProductRef, answer: Answer) -> None:
    """The times of two steps or more added up ("op 60 and op 70", "the first three steps", "the press-fit operations")."""
    profiles = {st.index: st for st in eng.step_profiles(product, answer)}
    missing = [s for s in steps if profiles[s.index].duration is None]
    if missing:
        raise Unanswerable(f"The document does not state the duration of {step_head(profiles[missing[0].index], product)}.")
    times = [profiles[s.index].duration for s in steps]
    answer.text = (f"{cap(step_head(profiles[steps[0].index], product))} takes {num(times[0])} s and "
                   + join([f"step {s.index} ({s.operation}) {num(t)} s" for s, t in zip(steps[1:], times[1:])])
                   + f": {num(sum(times))} s together.")
    answer.entities["figure"] = sum(times)
    answer.entities["steps"] = [s.index for s in steps]
    answer.answerable = True


# "the three tightening ops together": some of the steps, counted, not the whole product
_SOME_STEPS = re.compile(r"\bthe\s+(?:two|three|four|five|six|seven|\d)\s+(?:[a-z-]+\s+){0,2}(?:ops|operations|steps|jobs|tasks|(?!(?:routings|things|buildings|settings|drawings|listings|readings)\b)[a-z]+ings)\b"
                         r"|\b(?:those|these)\s+(?:two|three|four|2|3|4)\b|\bin\s+(?:two|three|four|2|3|4)\s+(?:ops|operations|steps|goes|stages)\b")


def total_time(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    product = eng.product(parsed, answer)
    if _SOME_STEPS.search(parsed.message or parsed.text) and not re.search(r"\b(?:all|every|whole|entire)\b", parsed.message or parsed.text):
        raise Unanswerable(f"The question adds up some of the steps of {product.label}, not all of them; ask for each step's "
                           "time, or name the steps (\"op 60 and op 70 together\").")
    rows = eng.select(answer, TIMES_QUERY, prod=node(product.iri))
    n = len(eng.outline(product, answer))
    if not rows:
        raise Unanswerable(f"The document does not state step times for {product.label}.")
    doc = v.document_name_from_graph(product.graph)
    total = 0.0
    for row in rows:
        total += float(row["dur"].value)
        answer.evidence.append(Evidence(row["s"].value, "ap:duration", row["dur"].value, doc))
    if len(rows) < n:
        answer.text = (
            f"The document states times for only {len(rows)} of the {n} steps of {product.label}; "
            f"those add up to {num(total)} s."
        )
        answer.answerable = False
        return
    answer.text = f"The total assembly time of {product.label} is {num(total)} s over its {n} steps."
    answer.answerable = True
    answer.entities["figure"] = total



def _count_tools(eng: "QAEngine", product: ProductRef, answer: Answer) -> None:
    from assemplanner.knowledge.qa.parts import tools_of

    tools, _ = tools_of(eng, product, answer)
    n = len(tools)
    answer.text = f"{cap(product.label)} uses {n} different tool{'s' if n != 1 else ''}" + (f": {join(list(tools))}." if tools else ".")
    answer.answerable = True
    answer.entities["figure"] = n


def _count_parts(eng: "QAEngine", product: ProductRef, answer: Answer) -> None:
    rows = eng.select(answer, PROCESS_QUERY, prod=node(product.iri))
    numbers = sorted({row["pn"].value for row in rows if row.get("pn")}, key=natural)
    if not numbers:
        raise Unanswerable(f"The document of {product.label} gives no part numbers.")
    n = len(numbers)
    used = [u for st in eng.step_profiles(product, answer) for u in st.usages if u.number and not u.previous]
    pieces = sum(u.quantity if u.quantity is not None else 1 for u in used)
    # "counting every piece": the quantities added up too, when they differ from the count of numbers
    extra = f"; {num(pieces)} pieces in all, counting each part's quantity" if pieces > n and all(u.quantity is not None for u in used) else ""
    answer.text = (f"{cap(product.label)} uses {n} different part number{'s' if n != 1 else ''} "
                   f"({n} different part{'s' if n != 1 else ''}{extra}): {join(numbers)}.")
    answer.answerable = True
    answer.entities["numbers"] = n  # "exactly eight distinct parts": the numbers, whatever the pieces
    if pieces == n:  # else "5 parts" may count numbers or pieces: no one figure
        answer.entities["figure"] = n


def _count_in_step(eng: "QAEngine", parsed: Parsed, product: ProductRef, answer: Answer) -> None:
    """"How many parts go into step 5", "how many tools does op 30 need": the step's own, counted."""
    st = eng.targets(parsed, product, answer)[0]
    head = cap(step_head(st, product))
    if parsed.counted == "tools":
        named = st.tools + [u.label() for u in st.usages if u.role == "tooling"]
        n = len(named)
        answer.text = f"{head} uses {n} tool{'s' if n != 1 else ''}" + (f": {join(named)}." if named else ".")
        answer.entities["figure"] = n
    else:
        used = [u for u in st.usages if not u.previous and u.role != "tooling"]
        n = len(used)
        pieces = sum(u.quantity if u.quantity is not None else 1 for u in used)
        extra = f" ({num(pieces)} pieces)" if pieces != n else ""
        answer.text = f"{head} uses {n} different part{'s' if n != 1 else ''}{extra}" + (f": {join([u.label() for u in used])}." if used else ".")
        if pieces == n:
            answer.entities["figure"] = n
    answer.answerable = True


def _count_related(eng: "QAEngine", parsed: Parsed, product: ProductRef, answer: Answer) -> None:
    """"How many steps come before step 12": everything before it (directly or through others), not one."""
    ref = parsed.step
    after = ref.relation in ("next", "after_all")
    parsed.step = StepRef(ref.kind, ref.value, ref.text, "after_all" if after else "before_all")
    steps = eng.targets(parsed, product, answer)
    base = answer.entities["step"]
    named = join([f"step {st.index} ({st.operation})" for st in steps])
    n = len(steps)
    answer.text = (f"{n} step{'s' if n != 1 else ''} of {product.label} {'come' if n != 1 else 'comes'} "
                   f"{'after' if after else 'before'} step {base['index']} ({base['operation']}), directly or through others: {named}.")
    answer.answerable = True



def extreme_time(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    """"Which step takes longest / is the quickest": the step time the documents state, ties named together."""
    product = eng.product(parsed, answer)
    rows = eng.select(answer, TIMES_QUERY, prod=node(product.iri))
    if not rows:
        raise Unanswerable(f"The document does not state step times for {product.label}.")
    times = {int(r["index"].value): (r["op"].value, float(r["dur"].value), r["s"].value) for r in rows}
    want = max if parsed.feature == "longest" else min
    best = want(t for _, t, _ in times.values())
    steps = [(i, op) for i, (op, t, _) in sorted(times.items()) if t == best]
    doc = v.document_name_from_graph(product.graph)
    for i, (op, t, s_iri) in times.items():
        if t == best:
            answer.evidence.append(Evidence(s_iri, "ap:duration", num(t), doc))
    named = join([f"step {i} ({op})" for i, op in steps])
    note = "" if len(times) == len(eng.outline(product, answer)) else f" (of the {len(times)} steps whose time the document states)"
    tie = f"{len(steps)} steps tie as the {parsed.feature}" if len(steps) > 1 else f"the {parsed.feature} step"
    answer.text = f"{cap(tie)} of {product.label}{note}: {named}, {num(best)} s{' each' if len(steps) > 1 else ''}."
    answer.entities["steps"] = [i for i, _ in steps]
    answer.answerable = True


HANDLERS = {"count": count, "duration": duration, "summed_time": summed_time, "total_time": total_time, "extreme_time": extreme_time}
