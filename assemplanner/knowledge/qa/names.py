"""Operation names in the question's own words, resolved against the product's own steps."""

from __future__ import annotations

import re

from assemplanner.knowledge.qa.facts import OutlineStep, ProductRef
from assemplanner.knowledge.qa.text import STOP, canon, word_match


def match_operation(phrase: str, outline: list[OutlineStep]) -> list[OutlineStep]:
    """Steps whose operation the phrase names: exact name, name inside the phrase, all words, then type."""
    from assemplanner.knowledge.optypes import classify

    p = canon(phrase)
    if not p:
        return []
    exact = [s for s in outline if canon(s.operation) == p]
    if exact:
        return exact
    inside = [s for s in outline if canon(s.operation) and re.search(rf"(?:^| ){re.escape(canon(s.operation))}(?: |$)", p)]
    if inside:
        longest = max(len(canon(s.operation)) for s in inside)
        return [s for s in inside if len(canon(s.operation)) == longest]
    words = [w for w in p.split() if w not in STOP]
    # Every word of the phrase, then only its content words ("the pawl goes in" names "Fit pawl";
    # "we can close the tube" names "Close tube"): grammar words never name an operation.
    for ws in (words, content_words(phrase)):
        if ws:
            allw = [s for s in outline if all(any(word_match(w, o) for o in canon(s.operation).split()) for w in ws)]
            if len({canon(s.operation) for s in allw}) > 1:
                # "the fan is fitted": "Fit fan" is named completely, "Fit fan cover" is not.
                whole = [s for s in allw if all(any(word_match(w, o) for w in ws) for o in canon(s.operation).split() if o not in STOP)]
                if one_operation(whole):
                    return whole
            if allw:
                return allw
    op_type = classify(phrase)
    # by its kind of work, unless another word names another step's operation and none of these ("the damper is
    # pressed in" is no press-fit step when "Insert rotary damper" is named by "damper": the loose words decide)
    if op_type not in ("other", "insertion"):
        typed = [s for s in outline if s.op_type == op_type]
        things = [w for w in content_words(phrase) if classify(w) == "other"]
        others = [s for s in outline if s not in typed]
        elsewhere = any(_in_operations(w, others) for w in things) and not any(_in_operations(w, typed) for w in things)
        # "the latch bolt is slid in" is no snap-fit step when "Insert latch bolt" holds every word the type came from
        # "the sleeve gets coupled to the rod with the clips": a verb of another step's operation ("Couple sleeve to
        # rod") is that step's, whatever type the other words give
        verbs = [w for w in things if re.search(r"(?:ed|ing)$", w)]
        if any(_in_operations(v, others) for v in verbs) and not any(_in_operations(v, typed) for v in verbs):
            return []
        typing = [w for w in content_words(phrase) if w not in things]
        elsewhere = elsewhere or (bool(typing) and any(all(_in_operations(w, [o]) for w in typing) for o in others)
                                  and not any(_in_operations(w, typed) for w in typing + things))
        if elsewhere:
            return []
        # of the steps of that kind, the ones the phrase's other words name ("the valve sleeve is pressed in": not
        # every press-fit step)
        named = [s for s in typed if any(_in_operations(w, [s]) for w in things)]
        if len(named) > 1:
            # what is worked on, not where it goes ("the valve sleeve is pressed into the main valve seat")
            moved = [w for w in content_words(re.split(r"\b(?:into|onto|inside|in|on|to|over)\b", phrase)[0]) if w in things]
            named = [s for s in named if any(_in_operations(w, [s]) for w in moved)] or named
        return named or typed
    return []



def content_words(text: str, exclude: set[str] = frozenset()) -> list[str]:
    """The words that could name an operation: not grammar words, IDs, numbers or the product's."""
    from assemplanner.knowledge.qa.grammar import generic

    skip = generic() | exclude
    out = []
    for w in canon(text).split():
        if w in skip or any(ch.isdigit() for ch in w) or len(w) < 3:
            continue
        if w not in out:
            out.append(w)
    return out


def find_step(text: str, outline: list[OutlineStep], exclude: set[str] = frozenset()) -> tuple[list[OutlineStep], list[str]]:
    """The steps a question names by its operation's own words ("the piston mounting", "fit the fan").

    Each step scores the words of its operation name that the question contains (stems:
    "mounting" names "Mount"); a step is named when at least half of its words are there. The
    steps with the most named words win; among them one whose name is named completely wins
    ("fit the fan" is "Fit fan", not "Fit fan cover"). Returns the best steps (several when the
    words fit several operations alike, "the fitting" of Fit cylinder and Fit check valve: the
    caller refuses unless they share one operation name) and the question's words that named them.
    """
    asked = content_words(text, exclude)
    if not asked:
        return [], []
    scored = []
    for s in outline:
        op_words = list(dict.fromkeys(w for w in canon(s.operation).split() if w not in STOP and len(w) > 1))  # "push-push": once
        if not op_words:
            continue
        hit = [w for w in op_words if any(word_match(a, w) for a in asked)]
        if hit:
            scored.append(((len(hit), len(hit) / len(op_words)), s, hit))
    if not scored:
        return [], asked
    # "when the stem is slid up through the bearings": the bearings are where the stem goes, so "Press stem
    # bearings", whose operation works on the bearings, is not the step named while another step is
    placed = placed_words(text) - exclude  # "the cams are mounted on the cam cleat": the product is no place
    scored = [x for x in scored if not _works_on(x[1].operation, placed)]
    if not scored:
        return [], asked  # "the connectors on the motor wires": "Seat motor" works on where they go
    # (locate imports this module: its helpers are imported here, when a question is read)
    from assemplanner.knowledge.qa.locate import _not_joining, _synonyms, other_verb

    # "when we put the ball into the socket": not "Grease ball socket", whose work joins nothing (locate.other_verb)
    kept = [x for x in scored if not other_verb(x[1].operation, x[1].op_type, text)]
    scored = kept or scored
    most = max(k[0] for k, _, _ in scored)
    top = [(k, s, h) for k, s, h in scored if k[0] == most]
    whole = [(k, s, h) for k, s, h in top if k[1] == 1.0]
    if whole and len({canon(s.operation) for _, s, _ in whole}) == 1:
        top = whole  # the question names one operation completely ("fit the fan", not "Fit fan cover")
    elif len({canon(s.operation) for _, s, _ in top}) > 1:
        # Grammar words count here: "install the spring assembly" names "Install spring assembly", not "Install spring seat".
        said = canon(text).split()
        full = [(k, s, h) for k, s, h in top
                if all(any(word_match(q, o) for q in said) for o in _object_words(s.operation))]
        if len({canon(s.operation) for _, s, _ in full}) == 1:
            return [s for _, s, _ in full], top[0][2]  # named completely, grammar words included
    if len({canon(s.operation) for _, s, _ in top}) == 1 and top[0][0][1] < 0.5:
        # One word of a long name ("cylinder" of "Clean cylinder tube") names no step, unless it is
        # the operation's own verb and no other step has that verb ("the calibration": "Calibrate idle stop").
        verb = canon(top[0][1].operation).split()[0]
        same = [s for s in outline if canon(s.operation).split()[:1] and word_match(verb, canon(s.operation).split()[0])]
        if not (verb in top[0][2] and len({canon(s.operation) for s in same}) == 1 and len(verb) >= 4):
            return [], asked
        # the verb's own word said as a noun ("crimp the hose clamp" is no "Clamp regulator body"; "the calibration"
        # still names "Calibrate idle stop")
        if re.search(rf"\b(?:the|a|an|this|that|its|their|each|both)\s+(?:[a-z-]+\s+)?{re.escape(verb)}s?\b", canon(text)):
            return [], asked
        # nor when another word of the question names another step's verb by its synonyms ("loading the software":
        # "Flash firmware", not "Load front bezel")
        heads = {canon(s.operation).split()[0] for s in outline if s is not top[0][1] and canon(s.operation)}
        others = [w for w in asked if not any(word_match(w, h) or word_match(h, w) for h in top[0][2]) and not _synonyms(w)[0]]
        if any(word_match(v, h) for w in others for v in _synonyms(w)[1] for h in heads):
            return [], asked
        # nor a test's verb said as joining ("the sleeve gets pushed into the bore" is no "Push-out force test")
        words = canon(text)
        if top[0][1].op_type in _not_joining() and re.search(r"\b(?:into|onto|in|on)\b", words) and not re.search(r"\b(?:test|check|inspect)", words):
            return [], asked
    return [s for _, s, _ in top], top[0][2]


# ("in", "on" and "to" are left out: "pressing in the guide bushing", "clipping on the cover", "up to spec torque")
_PLACE = re.compile(r"\b(?:through|into|onto|inside|under|underneath|over|against|between|behind|beneath|around)\s+(?:the\s+|a\s+|an\s+|its\s+|their\s+|both\s+|each\s+)?"
                    r"([a-z][a-z-]*)(?:\s+(?!of\b)([a-z][a-z-]*))?"
                    # "onto the foot of the base arm": the base arm is the place too
                    r"(?:\s+of\s+(?:the\s+|a\s+|an\s+|its\s+|their\s+)?([a-z][a-z-]*)(?:\s+([a-z][a-z-]*))?)?")


# "put the diaphragm on the stem assembly", "the drum gets locked on the axle": "on" and "in" place a thing only
# after the thing itself
_PLACE_AFTER_OBJECT = re.compile(r"\b(?:the|a|an|its|their)\s+[a-z][a-z-]*\s+(?:(?:gets?|got|is|are|was|were|been)\s+(?:[a-z]+ed|hung|put|set|fit|slid|laid|held|stuck|spun|wound|driven|shut|cut|sunk|struck|bent|drawn|ground|sewn|thrown|run)\s+)?(?:on|in)\s+(?:the|a|an|its|their)\s+([a-z][a-z-]*)(?:\s+([a-z][a-z-]*))?")


def placed_words(text: str) -> set[str]:
    """The words naming where something goes ("through the bearings", "into the housing", "the diaphragm on the
    stem assembly"): the one or two words after a place preposition."""
    said = canon(text)
    return {w for pattern in (_PLACE, _PLACE_AFTER_OBJECT) for m in pattern.finditer(said) for w in m.groups() if w and w not in STOP}


# An operation that names where it puts something: "Mount wheel in fork", "Seat handle in cradle"
PLACE_IN_NAME = re.compile(r"\s(?:in|into|on|onto|to|through|over|under|inside|between)\s+\S+$")


def _works_on(operation: str, placed: set[str]) -> bool:
    """Whether what the operation works on (its last word: "Press stem bearings") is a place in the question."""
    words = [w for w in canon(operation).split() if w not in STOP]
    if PLACE_IN_NAME.search(canon(operation)):
        return False  # "Mount wheel in fork" names the place itself
    return len(words) > 1 and any(word_match(p, words[-1]) for p in placed)


def _object_words(operation: str) -> list[str]:
    """The operation's words without a plain joining verb first ("Install spring assembly": spring, assembly):
    "we put the spring assembly" names it as well as "install the spring assembly" does."""
    from assemplanner.knowledge.qa.grammar import joining_verbs

    words = [o for o in canon(operation).split() if o not in STOP]
    return words[1:] if len(words) > 2 and words[0] in joining_verbs() else words  # "Insert coil" keeps its verb


def _in_operations(word: str, steps: list[OutlineStep]) -> bool:
    """Whether the word is a word of one of the steps' operation names."""
    return any(word_match(word, o) for s in steps for o in canon(s.operation).split())


def one_operation(steps: list[OutlineStep]) -> bool:
    """Whether the steps are one operation (a name may stand for several steps: cm16's six "Press-fit")."""
    return bool(steps) and len({canon(s.operation) for s in steps}) == 1


def names_all(words: list[str], step: OutlineStep) -> bool:
    """Whether the words name every word of the step's operation ("fitting the throttle plate": "Fit throttle plate")."""
    op_words = [w for w in canon(step.operation).split() if w not in STOP and len(w) > 1]
    return bool(op_words) and all(any(word_match(a, w) for a in words) for w in op_words)


_GRAMMAR_NEXT = (r"(?:is|are|was|were|has|have|had|does|did|need|needs|use|uses|take|takes|get|gets|goes|and|for|with|from|that|"
                 r"which|when|where|what|how|but|the|its|their|this|there|then|go|into|onto|got|will|would|should|can|must)\b")


def own_words(product: ProductRef, text: str = "") -> set[str]:
    """The words that name the product itself (its ID and kind): they name none of its steps. In a question, the
    noun right after "the <ID>" names it too ("the GTM4 tuner", "the dbk2 caliper")."""
    from assemplanner.knowledge.qa.grammar import generic

    kind = canon(product.kind).split()
    # "the OTR4 rail" of an opener t-rail: the word of a hyphened kind word names it too
    own = set(kind) | {product.id.lower()} | {p for w in kind if "-" in w for p in w.split("-") if len(p) >= 3}
    # a kind's word in the plural beside another of its words ("the splice kit for the mounting rails" of a mounting
    # rail splice kit; "the cells are in the holder" still names "Insert cells" of the cell holder module)
    words = canon(text).split()
    for i, w in enumerate(words):
        if w.endswith("s") and w not in own and (w[:-1] in own or w[:-2] in own) and (
                (i > 0 and words[i - 1] in own) or (i + 1 < len(words) and words[i + 1] in own)):
            own.add(w)
    # (not a word that qualifies the next one: "the ndv6 leak check" is the leak test)
    if text and (m := re.search(rf"\b(?:the|a|an|this|our|one)\s+{re.escape(product.id.lower())}\s+([a-z]{{3,}})\b(?!\s+(?:step|operation|op)\b)"
                                rf"(?!\s+(?!{_GRAMMAR_NEXT})[a-z]{{3,}})", text)):
        if m.group(1) not in generic() and not re.search(r"(?:ing|ed)$", m.group(1)):
            own.add(m.group(1))
    # "to build FCR52 valves": the kind in the plural right after the ID names the product
    if text and (m := re.search(rf"\b{re.escape(product.id.lower())}\s+([a-z]{{3,}})\b", text)):
        if re.sub(r"e?s$", "", m.group(1)) in own or m.group(1)[:-1] in own:
            own.add(m.group(1))
    return own
