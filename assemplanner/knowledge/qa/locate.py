"""A step found by loose words ("which step puts the nozzle on", "where do the bearings get pressed in").

The grammar names a step by its operation's own words; engineers also name it by what it
does to what ("lubricates the spindle" for "Grease spindle", "the battery goes in" for
"Insert battery"). Here every step of the product is scored against the question's content
words over the step's whole vocabulary: its operation name, its parts' names, its tools and
its description (weights in `WEIGHTS`, a word counts once, by its best field). A verb the
documents do not use counts for a step of its operation type ("lubricates" for a grease
step, operation_types.json), and a plain joining verb ("put", "fit", "insert") for any step.

Precision first: a step is named only when every content word is accounted for by that
step (a word that fits nothing, "which step paints the housing", names no step), at least
one word is an operation or part word of it, and it scores clearly above every other step.
Two steps alike are refused, never guessed.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Optional

from assemplanner.knowledge.qa.facts import StepData, Unanswerable
from assemplanner.knowledge.qa.names import PLACE_IN_NAME, placed_words
from assemplanner.knowledge.qa.text import canon, stem, word_match

if TYPE_CHECKING:
    from assemplanner.knowledge.qa.answer import Answer
    from assemplanner.knowledge.qa.engine import QAEngine
    from assemplanner.knowledge.qa.parse import Parsed

WEIGHTS = {"operation": 3.0, "part": 2.0, "tool": 1.5, "description": 1.0}
TYPE_WEIGHT = 1.5  # a verb of the step's operation type the documents do not use
TYPE_AGREES = 1.0  # a verb the step's words hold, of the step's own operation type
MARGIN = 1.0  # the best step must beat the second by this much
JOINING = "insertion"  # the operation type of plain joining verbs: they fit any step
# Where something goes: a word of the step's text when it has it, no word against a step that does not
# ("the little spring goes in under the cap" for "Insert the return spring and snap the push cap over it")
PLACE_WORDS = frozenset({"under", "underneath", "beneath", "below", "above", "over", "behind", "onto", "into", "inside",
                         "around", "through", "between", "next", "from", "off", "out", "away", "back", "together", "against"})


@dataclass
class Located:
    step: StepData
    words: list[str]  # the question's words that named it
    score: float


class Tie(Exception):
    """The words fit several steps alike."""

    def __init__(self, steps: list[StepData], words: list[str]):
        super().__init__("several steps fit")
        self.steps = steps
        self.words = words


def _fields(st: StepData) -> list[tuple[float, list[str]]]:
    out = [(WEIGHTS["operation"], canon(st.operation).split())]
    out += [(WEIGHTS["part"], canon(u.name).split()) for u in st.usages if u.name and not u.previous]
    out += [(WEIGHTS["tool"], canon(t).split()) for t in st.tools]
    if st.description:
        out.append((WEIGHTS["description"], canon(st.description).split()))
    return out


SYNONYM_WEIGHT = 1.5  # a verb of the operation's synonym group ("hook up" for "Connect hose")
HEAD_BONUS = 0.5  # the operation's last word is what it works on
VERB_MISMATCH = 2.0  # a joining verb said of a step whose operation is another kind of work
_FINAL = re.compile(r"\b(?:final|finally|full|fully|last)\b")
# "snugged up before it gets its final torque": the final work is what comes after the step meant
_BEFORE_FINAL = re.compile(r"\b(?:before|until|prior\s+to|ahead\s+of)\b[^.;?]*?\b(?:final|full|fully|last)\b")
PLACED_HEAD = 2.0  # what the operation works on is where the question puts something
RELAXED_TOTAL = 5.0  # a step named this strongly (an operation word and a part word) may leave one word unaccounted
RELAXED_MARGIN = 2.0  # ... when it is this far ahead of every other step
# Words that ask something of the step rather than describe it ("is followed by", "already done by the time",
# "how far", "in feet"): never the one word let pass
NEVER_RELAXED = frozenset({"follow", "follows", "followed", "following", "already", "time", "wait", "waits", "waiting",
                           "depend", "depends", "feed", "feeds", "lead", "leads", "straight", "direct", "chain", "begun",
                           "far", "feet", "foot", "inch", "inches", "deep", "wide", "high", "tall", "thick", "size",
                           "hard", "tight", "tightly", "strong", "firm", "firmly", "loose", "much",
                           "bom", "pn", "pns", "list", "number", "numbers", "count", "quantity", "total", "name", "called"})


def _groups() -> list[list[str]]:
    from assemplanner.knowledge.qa.grammar import tables

    return tables()["verb_synonyms"]["groups"]


@lru_cache(maxsize=4096)
def _synonyms(word: str) -> tuple[bool, tuple[str, ...]]:
    """(whether the word is a plain joining verb, the other verbs of its groups)."""
    # the verb itself in its forms ("pulled" is "pull"), not a longer word it begins ("pulley")
    base = stem(word)
    groups = [g for g in _groups() if any(base in (stem(v), stem(v).rstrip("e")) or word == v for v in g)]  # "closing": close
    joining = bool(groups) and groups[0] is _groups()[0]
    return joining, tuple(v for g in groups for v in g if stem(v) != stem(word))


# The joining verbs that say nothing about the work: "which components get fitted on bsv3" asks for all its parts
BARE_JOINING = frozenset({"fit", "fitted", "mount", "mounted", "install", "installed", "attach", "attached", "assemble",
                          "assembled", "put", "place", "placed", "add", "added", "go", "goes", "gone", "come", "comes", "done",
                          "fed", "feed", "feeds"})


def _word_type(word: str) -> str:
    from assemplanner.knowledge.optypes import classify

    t = classify(word)
    return classify(stem(word)) if t == "other" else t  # "fits" is "fit"


def _modifier(word: str, following: str, text: str) -> bool:
    """A word that stands right before the next one as its modifier ("pressure relief"), not a verb ("paints the")."""
    if re.search(r"(?:[^s]s|ed|ing)$", word):
        return False
    return re.search(rf"\b{re.escape(word)}[\s-]+{re.escape(following)}\b", text) is not None


def _score(words: list[str], st: StepData, types: dict[str, str], text: str,
           relax: bool = False) -> Optional[tuple[float, list[str]]]:
    """(score, the words it matched by name) when every word is accounted for by the step, else None.
    With `relax`, one word may fit nothing when the others name the step strongly by its operation."""
    fields = _fields(st)
    total, named, strong, loose, by_synonym, alone = 0.0, [], False, [], False, True
    op_words = fields[0][1]  # the operation's words (_fields puts them first)
    op_head = op_words[-1:]
    for i, w in enumerate(words):
        verbish = types[w] not in ("other", JOINING)  # "the greasing": a grease step, not the grease nipple
        best = max(((weight / 2 if verbish and weight == WEIGHTS["part"] else weight) for weight, fw in fields
                    if any(word_match(w, f) for f in fw)), default=0.0)
        if best and op_head and word_match(w, op_head[0]):
            best += HEAD_BONUS  # "the motor is put in": "Install drive motor", not "Press motor bearing"
        if best and verbish and st.op_type == types[w]:
            best += TYPE_AGREES  # "the gear gets clipped": "Secure worm gear" (a snap fit) over "Place worm gear"
        if best:
            total += best
            named.append(w)
            # a plain joining verb ("fits" of "Snap-fit") names no step by itself
            strong = strong or (best >= WEIGHTS["part"] and not _synonyms(w)[0])
            continue
        t = types[w]
        joining, synonyms = _synonyms(w)
        if t not in ("other", JOINING) and st.op_type == t:
            total += TYPE_WEIGHT
        elif synonyms and any(word_match(v, o) for v in synonyms for o in op_words):
            total += SYNONYM_WEIGHT
            by_synonym = True
            alone = alone and not joining
        elif synonyms and not joining and st.description and any(word_match(v, d) for v in synonyms for d in fields[-1][1]):
            total += WEIGHTS["description"]  # "the spring gets squeezed" for "Compress the return spring and set it over the rod"
        elif t != JOINING and not joining and w not in PLACE_WORDS:
            loose.append(i)
    if _FINAL.search(_BEFORE_FINAL.sub(" ", text)) and re.search(r"\bpre-?\w", st.operation.lower()):
        return None  # "the final tightening of the bonnet" is not "Pre-tighten bonnet"
    if other_verb(st.operation, st.op_type, text):
        total -= VERB_MISMATCH
    if len(op_words) > 1 and op_head and any(word_match(p, op_head[0]) for p in placed_words(text)) and not _puts_named(st.operation, text):
        # "the stem is slid up through the bearings": not "Press stem bearings" (but "the wheel goes into the fork"
        # is "Mount wheel in fork": the step puts what the question puts where it puts it)
        total -= PLACED_HEAD
    # One unaccounted word may modify the name that follows it ("pressure relief valve" for the relief valve),
    # when the step is named strongly without it; any other unaccounted word ("paints the jaw plates") names no step.
    if loose and not (len(loose) == 1 and loose[0] + 1 < len(words) and words[loose[0] + 1] in named
                      and total >= 1.5 * WEIGHTS["operation"] and _modifier(words[loose[0]], words[loose[0] + 1], text)):
        if not (relax and len(loose) == 1 and len(named) >= 2 and total >= RELAXED_TOTAL and types[words[loose[0]]] == "other"
                and words[loose[0]] not in _unsupported() and words[loose[0]] not in NEVER_RELAXED
                and not _verb_like(words[loose[0]], text)
                and any(word_match(w, o) for w in named for o in op_words)):
            return None
    # Named by description words alone: three of them ("checking the spray pattern"), or every word of the question ("the ptfe tape").
    strong = strong or (len(named) >= 3 and total >= 3 * WEIGHTS["description"]) or (len(named) >= 2 and not loose and len(named) == len(words))
    # "which step does the pressure check" for "Leak and stroke test: pressurise the valve": the operation's verb
    # by a synonym, and what it works on by the step's words
    strong = strong or (by_synonym and bool(named) and not loose)
    # "where the software goes on" for "Flash firmware": a short operation named by a synonym alone
    strong = strong or (by_synonym and alone and not loose and len(op_words) <= 2 and len(words) <= 2)
    return (total, named) if strong else None


def _puts_named(operation: str, text: str) -> bool:
    """Whether the operation names its own place ("Mount wheel in fork") and what it puts there is in the question."""
    op = canon(operation)
    m = PLACE_IN_NAME.search(op)
    if not m:
        return False
    moved = op[:m.start()].split()[1:]  # the words between the verb and the place
    said = canon(text).split()
    return bool(moved) and any(word_match(w, x) for w in moved for x in said)


def _verb_like(word: str, text: str) -> bool:
    """Whether the word stands as the question's verb ("which step paints the jaw plates", "the seal gets squeezed
    in"): a kind of work no step does is never let pass, only a name the documents do not use ("the cushion")."""
    if re.search(r"(?:ed|ing)$", word):
        return True
    if re.search(r"[^s]s$", word) and re.search(rf"\b{re.escape(word)}\s+(?:the|a|an|its|their|this|that|each|all|both|up|in|on)\b", text):
        return True  # "which step of the vice paints the relief valve"
    return re.search(rf"\b(?:step|steps|op|operation|that|which|who|to|gets?|got|is|are|be|been|being|they|we|you|i)\s+{re.escape(word)}\b",
                     text) is not None


@lru_cache(maxsize=1)
def _unsupported() -> frozenset[str]:
    """The words of things no document states ("supplier", "temperature"): never let pass unaccounted."""
    from assemplanner.knowledge.qa.grammar import tables

    return frozenset(tables()["unsupported"]["words"])


@lru_cache(maxsize=1)
def _order_words() -> "re.Pattern[str]":
    from assemplanner.knowledge.qa.order import words_pattern

    return words_pattern()


@lru_cache(maxsize=1)
def _not_joining() -> frozenset[str]:
    """The kinds of work that join nothing (grease, test, mark, blow): no joining method, not generic, not the
    placing of the base part in its fixture (operation_types.json)."""
    import json
    from pathlib import Path

    table = json.loads((Path(__file__).parent.parent / "operation_types.json").read_text(encoding="utf-8"))
    return frozenset(t["type"] for t in table["types"] if not t.get("method") and not t.get("generic") and t["type"] != "fixturing")


def other_verb(operation: str, op_type: Optional[str], text: str) -> bool:
    """Whether the question's verbs are plain joining ones and the step's operation is a kind of work that joins
    nothing and none of its words names ("when we put the ball into the socket" is not "Grease ball socket", though
    both nouns are its)."""
    op_words = canon(operation).split()
    verb = op_words[0] if op_words else ""
    if not verb or op_type not in _not_joining() or _word_type(verb) != op_type:
        return False
    said = canon(text).split()
    if not any(w in BARE_JOINING or _synonyms(w)[0] for w in said):
        return False
    return not any(_word_type(w) == op_type or word_match(w, verb) or any(word_match(v, verb) for v in _synonyms(w)[1])
                   for w in said)


def _field_words(st: StepData) -> list[str]:
    return [w for _, fw in _fields(st) for w in fw]


def other_work(words: list[str], st: StepData) -> list[str]:
    """The words naming a kind of work the step does not do ("laser-mark" of "Load housing"): a verb of an
    operation type other than the step's, found in none of its fields and no synonym of its operation."""
    fields = _field_words(st)
    out = []
    for w in words:
        t = _word_type(w)
        if t in ("other", JOINING) or t == st.op_type or any(word_match(w, f) for f in fields):
            continue
        joining, synonyms = _synonyms(w)
        if joining or any(word_match(v, o) for v in synonyms for o in fields):
            continue
        out.append(w)
    return out


def other_steps_word(words: list[str], st: StepData, steps: list[StepData]) -> list[str]:
    """The words that are the head of another step's operation ("diaphragm" of "Install diaphragm") and in none
    of this step's fields."""
    fields = _field_words(st)
    names = [canon(o.operation).split() for o in steps if o.index != st.index and canon(o.operation)]
    heads = [n[-1] for n in names]
    # or a word that sets another step's object apart ("the inner tube" of "Insert inner cylinder" is not "Clamp outer tube")
    modifiers = {w for n in names for w in n[1:-1] if len(w) > 2}
    return [w for w in words if not any(word_match(w, f) for f in fields)
            and (any(word_match(w, h) for h in heads) or w in modifiers)]


def locate(words: list[str], steps: list[StepData], text: str = "") -> Optional[Located]:
    """The one step the words (in the order of `text`, the question) name, None when none does; raises Tie when several fit alike."""
    if not words or not steps:
        return None
    types = {w: _word_type(w) for w in words}
    scored = [(s[0], st, s[1]) for st in steps if (s := _score(words, st, types, text)) is not None]
    if not scored and len(words) >= 3 and not _order_words().search(text):
        # one word fits nothing ("the part where they tweak the speed valve", "the spring is squeezed into the
        # housing"): the step the other words name by its operation and a part, far ahead of any other, or none.
        # Not in a question about order, whose order words ("waits on", "is followed by") are no step's words.
        # (the word let pass is no other step's operation word: "when the dial is pushed onto the sensing element
        # tube" names the dial's step, not "Insert sensing element")
        op_words = {st.index: canon(st.operation).split() for st in steps}
        relaxed = sorted(((s[0], st, s[1]) for st in steps if (s := _score(words, st, types, text, relax=True))
                          and not any(w not in s[1] and any(word_match(w, o) for i, ws in op_words.items() if i != st.index for o in ws)
                                      for w in words)),
                         key=lambda x: -x[0])
        if relaxed and (len(relaxed) == 1 or relaxed[0][0] - relaxed[1][0] >= RELAXED_MARGIN):
            return Located(relaxed[0][1], relaxed[0][2], relaxed[0][0])
    if not scored:
        return None
    scored.sort(key=lambda x: -x[0])
    best = scored[0]
    whole = [x for x in scored if len(x[2]) == len(words)]
    if len(whole) == 1 and best[0] - whole[0][0] <= MARGIN:
        # of two close steps, the one whose own text holds every word ("torquing the bonnet": Apply torque, "Tighten
        # the bonnet to the specified torque") before one credited for a word by its operation type (Pre-tighten bonnet)
        return Located(whole[0][1], whole[0][2], whole[0][0])
    close = [x for x in scored if best[0] - x[0] < MARGIN]
    if len({canon(x[1].operation) for x in close}) > 1:
        raise Tie([x[1] for x in close], best[2])
    return Located(best[1], best[2], best[0])


def told_apart(words: list[str], steps: list[StepData], text: str = "") -> Optional[StepData]:
    """Of steps of one operation ("Fit O-ring" twice), the one the words fit clearly better than the others, or None."""
    types = {w: _word_type(w) for w in words}
    scored = sorted(((s[0] if (s := _score(words, st, types, text)) else 0.0, st) for st in steps), key=lambda x: -x[0])
    if len(scored) > 1 and scored[0][0] > 0 and scored[0][0] - scored[1][0] >= MARGIN:
        return scored[0][1]
    return None


# a figure the question quotes from a step's instruction ("the step where 3-5 N-m goes onto the valve core")
# (a range, a decimal, or a number with its unit: a bare count such as "2 screws" is said in many steps' words)
_FIGURE = re.compile(r"(?<![\w.])(?<!step\s)(?<!op\s)(?<!operation\s)(\d+(?:[.,]\d+)?\s*[-\u2013~]\s*\d+(?:[.,]\d+)?|\d+[.,]\d+"
                     r"|\d+(?=\s*(?:n[-\u00b7.]?m|nm|mm|cm|bar|psi|kpa|mpa|kg|g|n|cn|kn|v|kv|ma|a|rpm|\u00b0[cf]?|deg|%|ml)(?![a-z])))")


def _figure_words(text: str) -> set[str]:
    return {re.sub(r"\s+", "", f.replace("\u2013", "-").replace("~", "-").replace(",", ".")) for f in _FIGURE.findall(text.lower())}


def _quoting(steps: list[StepData], figures: set[str]) -> list[StepData]:
    """The steps whose instruction holds one of the figures."""
    return [s for s in steps if figures & _figure_words(s.description or "")]


def by_figure(steps: list[StepData], text: str) -> Optional[StepData]:
    """Of steps the words fit alike, the one whose instruction alone holds a figure the question quotes, or None."""
    holding = _quoting(steps, _figure_words(text))
    return holding[0] if len(holding) == 1 else None


def _with_figure(st: StepData, steps: list[StepData], text: str, words: list[str], label: str) -> StepData:
    """The step found, or the one step whose instruction holds the figure the question quotes when the found one's
    does not (that step must hold one of the words too); refused when several do."""
    figures = _figure_words(text)
    if not figures or _quoting([st], figures):
        return st
    holding = _quoting(steps, figures)
    if not holding:
        return st
    fitting = [o for o in holding if any(word_match(w, f) for _, fw in _fields(o) for f in fw for w in words)]
    if len(fitting) == 1:
        return fitting[0]
    listed = ", ".join(f"step {o.index} ({o.operation})" for o in holding)
    raise Unanswerable(f"The figure the question quotes is in the instruction of {listed} of {label}, not of the step its "
                       f"words fit best (step {st.index}, {st.operation}); say which step.")


def located_step(eng: "QAEngine", parsed: "Parsed", answer: "Answer") -> None:
    """"Which step puts the nozzle on": the one step the loose words name, described."""
    from assemplanner.knowledge.qa.render import describe, step_evidence

    product = eng.product(parsed, answer)
    words = eng.loose_words(parsed.text, product)
    if not words:
        raise Unanswerable(f"The question does not say which step of {product.label} it means.")
    st = eng.located(words, product, answer, parsed.text)
    if st is None:
        raise Unanswerable(f"No step of {product.label} is called or described as \"{' '.join(words)}\".")
    st = _with_figure(st, eng.step_profiles(product, answer), parsed.message or parsed.text, words, product.label)
    answer.entities["step"] = {"index": st.index, "iri": st.iri, "operation": st.operation}
    answer.evidence.extend(step_evidence(st))
    answer.text = describe(st, product)
    answer.answerable = True


HANDLERS = {"locate": located_step}
