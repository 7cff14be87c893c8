"""A class of steps named by the words their operation names share ("the press-fit operations", "the two O-ring
jobs", "how many of its steps are O-ring installs"): their parts or tools, their number, their time together.

A class is named by one to four words right before a plural step noun; a step belongs to it when every one of those
words is a word of its operation's name. It must hold two steps or more (one step is a step question), and a number the
question gives ("the three tightening ops") must be the number of steps found, or the question is refused: the words
then name other steps than the asker means."""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Optional

from assemplanner.knowledge.qa.answer import Answer
from assemplanner.knowledge.qa.facts import OutlineStep, Unanswerable
from assemplanner.knowledge.qa.names import own_words
from assemplanner.knowledge.qa.parse import CARDINALS, Parsed
from assemplanner.knowledge.qa.parts import step_set_items
from assemplanner.knowledge.qa.text import STOP, canon, cap, join, word_match
from assemplanner.knowledge.qa.times import summed_steps

if TYPE_CHECKING:
    from assemplanner.knowledge.qa.engine import QAEngine

_NOUNS = frozenset({"operations", "ops", "steps", "jobs", "tasks", "installs", "installations"})
# words that say which steps by their place or scope, not by their work ("the remaining steps", "the assembly ops")
_NOT_CLASS = frozenset("""previous next following remaining other others earlier later first last all every each both
    assembly process production its their those these which what many much total whole entire separate different
    individual numbered manual main upstream downstream preceding subsequent prior further single several any same
    some more fewer most top bottom listed named above below final initial middle""".split())
_NUMBERED_STEPS = re.compile(r"\(\s*(?:ops?|operations?|steps?)?\s*\d+\s*(?:,|and|&|\+|plus)")  # "(60, 70 and 120)" say which
_COUNTS_STEPS = re.compile(r"\bhow\s+many\s+(?:of\s+(?:the|its|their)\s+(?:[a-z0-9-]+\s+)?)?(?:steps|ops|operations|jobs)\b")  # "how many of the prv1 steps use ..."
_ASKS_COUNT = re.compile(r"\bhow\s+many\b")
_ASKS_SUM = re.compile(r"\b(?:together|combined|altogether|in\s+total|add(?:s|ed)?\s+up|sum(?:med)?|total(?:led)?|how\s+long|how\s+much\s+time|seconds|minutes)\b")
_ASKS_TOOLS = re.compile(r"\b(?:tools?|tooling|equipment)\b")
_ASKS_PARTS = re.compile(r"\b(?:parts?|components?|part\s+numbers?|pieces|items)\b")


def class_words(text: str, exclude: set[str]) -> Optional[tuple[list[str], Optional[int], str]]:
    """The words naming a class of steps, the number said before them and the noun after them ("the two O-ring
    operations" -> (["o", "ring"], 2, "operations")), or None. A run that reaches a word of the product, a joining word
    or a scope word is no class."""
    from assemplanner.knowledge.qa.grammar import generic

    tokens = canon(text).split()
    stops = STOP | _NOT_CLASS | _NOUNS | generic() | set(CARDINALS) | exclude
    for i, token in enumerate(tokens):
        if token not in _NOUNS or i == 0:
            continue
        j = i
        while j > 0 and i - j < 4 and tokens[j - 1] not in stops and not tokens[j - 1].isdigit():
            j -= 1
        words = tokens[j:i]
        before = tokens[j - 1] if j > 0 else ""
        if not words or before in exclude or before in ("and", "or", "nor", "not", "non"):
            continue  # "the press-fit and torque steps", "the prv1 ops": not one class
        if all(len(w) < 3 for w in words) or any(w in _NOT_CLASS for w in words):
            continue
        said = CARDINALS.get(before) if before in CARDINALS else int(before) if before.isdigit() else None
        return words, said, token
    return None


# "which tool is used to fit the O-rings": the steps that fit them, each a step of the class its operation names
_FITTED_PLURAL = re.compile(r"\b(?:fit|fits|fitting|fitted|install|installs|installing|installed|insert|inserts|inserting|mount|mounts|mounting|put\s+in|putting\s+in)"
                            r"\s+(?:the\s+|all\s+(?:the\s+)?|both\s+(?:the\s+)?)([a-z][a-z-]*[a-z]s)\b(?!\s+(?:and|or|&|into|onto)\b)")


def _fitted_plural(text: str, outline: list[OutlineStep]) -> Optional[tuple[list[str], Optional[int], str]]:
    """The class of "fit the O-rings" (["o", "ring"], no number said, noun "steps") when two or more operation names
    hold the thing fitted in the singular; else None."""
    m = _FITTED_PLURAL.search(text.lower())
    if not m:
        return None
    words = canon(m.group(1)[:-1]).split()
    return (words, None, "steps") if words and len(class_steps(words, outline)) >= 2 else None


def class_steps(words: list[str], outline: list[OutlineStep]) -> list[OutlineStep]:
    """The steps whose operation name holds every class word."""
    return [s for s in outline if all(any(word_match(w, o) for o in canon(s.operation).split()) for w in words)]


def _counts_class(text: str, words: list[str]) -> bool:
    """Whether "how many" counts the class's steps ("how many press-fit operations", "how many of its steps are O-ring
    installs"), not something else the question names."""
    said = r"[\s-]*".join(re.escape(w) for w in words)
    nouns = "|".join(sorted(_NOUNS))
    return re.search(rf"\bhow\s+many\s+(?:(?:different|separate|distinct)\s+)?{said}[\s-]*(?:{nouns})\b"
                     rf"|\bhow\s+many\s+of\s+(?:its|the|their)\s+(?:{nouns})\s+(?:are|involve|do)\b", text, re.I) is not None


def _using_tool(words: list[str], outline: list[OutlineStep], profiles: list) -> list[OutlineStep]:
    """The steps one of whose tools is named by every class word."""
    using = {st.index for st in profiles
             if any(all(any(word_match(w, t) for t in canon(tool).split()) for w in words) for tool in st.tools)}
    return [s for s in outline if s.index in using]


def _wanted(intent: str, text: str) -> Optional[str]:
    """What a question asks of a class of steps: "tools", "parts", "count" or "time", or None."""
    if _COUNTS_STEPS.search(text) and intent in ("count", "quantity", "tools", "parts"):
        return "count"  # "how many of the prv1 steps use the general tool"
    if intent == "tools" or (_ASKS_TOOLS.search(text) and intent in ("parts", "step_set")):
        return "tools"
    if intent in ("parts", "needs") and _ASKS_PARTS.search(text):
        return "parts"
    if _ASKS_COUNT.search(text) and intent in ("count", "quantity"):
        return "count"
    if (intent in ("duration", "summed_time", "total_time") and _ASKS_SUM.search(text)
            and not re.search(r"\bhow\s+many\s+(?!seconds|secs|minutes|mins|hours)", text)):
        return "time"
    return None


def answer_class(eng: "QAEngine", parsed: Parsed, answer: Answer) -> bool:
    """Answer a parts, tools, count or time question about a class of steps; False when the question names none."""
    text = parsed.message or parsed.text
    wants = _wanted(parsed.intent, text)
    if wants is None or _NUMBERED_STEPS.search(text) or not parsed.product or parsed.step is not None and re.search(r"\d", parsed.step.text):
        return False
    product = eng.product_or_none(parsed, answer)
    if product is None:
        return False
    outline, profiles = eng.outline(product, answer), eng.step_profiles(product, answer)
    found = class_words(text, own_words(product, text)) or _fitted_plural(text, outline)
    steps: list[OutlineStep] = []
    if found is not None:
        words, said, noun = found
        matched = words + ["install"] * noun.startswith("install")  # "the O-ring installs": the steps that install O-rings
        steps, by = class_steps(matched, outline), "operation names"
        if not steps:  # "the two torque wrench operations": the steps that use the tool
            steps, by = _using_tool(matched, outline, profiles), "tools"
    if len(steps) < 2:  # "the HAC7 steps on the arbor press"
        # (or "which parts get put on with the arbor press": the parts of the steps that use it)
        before = r"\b(?:steps|ops|operations|jobs)\s+(?:on|with|using|at|that\s+use|which\s+use|needing|use|need)" if wants != "parts" else r"\b(?:with|using|by)"
        tool = next((t for st in profiles for t in st.tools if re.search(
            rf"{before}\s+(?:the\s+|an?\s+)?{re.escape(t.lower())}\b", text.lower())), None)
        if tool is None:
            return False
        words, said, by = canon(tool).split(), None, "tools"
        steps = _using_tool(words, outline, profiles)
    if len(steps) < 2:
        return False  # one step (or none) named: the question is about a step
    if wants == "count" and not (_counts_class(text, words) or (by == "tools" and _COUNTS_STEPS.search(text))):
        return False  # "how many positioning springs, counting both installation steps": parts counted, not steps
    listed = join([f"step {s.index} ({s.operation})" for s in steps])
    # as the question says it ("O-ring"), where its words stand together
    said_as = re.search(r"[\s-]*".join(re.escape(w) for w in words), text, re.I)
    phrase = said_as.group(0) if said_as else " ".join(words)
    if said is not None and said != len(steps):
        raise Unanswerable(f"The question speaks of {said} \"{phrase}\" steps, but the {by} of {product.label} "
                           f"say \"{phrase}\" in {len(steps)}: {listed}; name the steps it means.")
    answer.notes.append(f"the \"{phrase}\" steps: those whose {by} hold every word ({listed})")
    answer.entities["steps"] = [s.index for s in steps]
    if wants in ("tools", "parts"):
        answer.intent = "step_set"
        step_set_items(eng, parsed, answer, steps, tools=wants == "tools")
    elif wants == "count":
        answer.intent = "count"
        how = "that use" if by == "tools" else "named"
        answer.text = f"{cap(product.label)} has {len(steps)} steps {how} \"{phrase}\": {listed}."
        answer.entities["figure"] = len(steps)
        answer.answerable = True
    else:
        answer.intent = "summed_time"
        summed_steps(eng, steps, product, answer)
    return True
