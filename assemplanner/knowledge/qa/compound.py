"""Two questions in one ("what is step 3 of cm5 and which tool does it use", "how many steps does cm16 have and
which one is the last", "what are the first and the last operations of cm1", "times for op 10 and op 20 of prv1"):
split into the two questions, each asked on its own (engine.QAEngine._embedded), and answered only when both are.

Answering one half would answer a different question than the one asked, so a question is split only where
the second half starts like a question of its own (or the two halves are "the first and the last", "op 10
and op 20"), and the product the first half names is carried into the second ("... and which tool does it use").
"""

from __future__ import annotations

import re
from typing import Optional

_SECOND = re.compile(r"^(?P<a>.{6,}?)\s*[,;]?\s+(?:and|&)\s+(?:also\s+)?(?P<b>(?:what|which|how|where|when|with\s+(?:what|which))\b.{4,})$", re.I)
# "what tool is that and how long does it take": one step, described with both (parse.py answers it whole)
# one question with two answers per item: "what tools and how long", "which part numbers, and how many of each"
_ONE_STEP = re.compile(r"\b(?:what|which)\s+tools?\b.*\band\s+how\s+long\b|\bhow\s+long\b.*\band\s+(?:what|which)\s+tools?\b"
                       r"|\bhow\s+many\s+of\s+each\b", re.I)
_ENDS = re.compile(r"\b(?:the\s+)?first\s+and\s+(?:the\s+)?(?:last|final)\b", re.I)
_TWO_STEPS = re.compile(r"\b(?P<w>op|operation|step)s?\s*(?P<x>\d+)\s+and\s+(?:(?:op|operation|step)\s*)?(?P<y>\d+)\b", re.I)
_PRONOUN = re.compile(r"\b(?:it|its|this\s+one|that\s+one|the\s+same\s+(?:product|connector|valve))\b", re.I)


def split(question: str, product_id: Optional[str]) -> Optional[tuple[str, str]]:
    """The two questions a question asks, or None when it asks one. `product_id` is the product the whole
    question names, carried into a half that names none ("... and which tool does it use")."""
    q = question.strip()
    if _ONE_STEP.search(q):
        return None
    if m := _ENDS.search(q):
        # "the first and the last operations": the first, and the last
        one, two = (_singular(q[:m.start()] + w + q[m.end():]) for w in ("the first", "the last"))
        return one, two
    if ((m := _TWO_STEPS.search(q)) and m.group("x") != m.group("y")
            and not re.search(r"\b(?:before|after|between|wait|waits|precede|precedes|follow|follows|together|combined|plus|sum|total|add|adding|added|one\s+station|same\s+station|one\s+cell|in\s+all|both\s+(?:steps|operations|ops))\b", q, re.I)):
        word = m.group("w").lower()
        one = q[:m.start()] + f"{word} {m.group('x')}" + q[m.end():]
        two = q[:m.start()] + f"{word} {m.group('y')}" + q[m.end():]
        return _singular(one), _singular(two)
    if m := _TAKE_AND.match(q):
        # "how long does the release test take on QSB4 and the rivet step": the time of each
        return (f"{m.group('ask')} {m.group('x')} take {m.group('on')} {m.group('pid')}",
                f"{m.group('ask')} {m.group('y')} take {m.group('on')} {m.group('pid')}")
    m = _SECOND.match(q)
    if not m:
        return None
    one, two = m.group("a").strip(" ,;"), m.group("b").strip()
    if _WHICH_ONES.match(two) and re.match(r"how\s+many\b", one, re.I):
        return None  # "how many tools does RLP7 take and which ones": a count names what it counts
    if re.fullmatch(r"how\s+many(?:\s+of\s+(?:them|each|it))?\s*[?.!]*", two, re.I) and re.search(r"\b(?:parts?|components?)\b", one, re.I):
        return None  # "which part, and how many of them": a step's parts are listed with their quantities
    step = re.search(r"\b(?:step|op|operation)\s*\d+\b", one, re.I)
    if step and not re.search(r"\b(?:steps?|ops?|operations?)\b", two, re.I):
        two = f"{two.rstrip(' ?.!')} in {step.group(0)}"  # "step 3 of prv1 - how many seconds, and with what tool"
    if product_id and product_id.lower() not in two.lower():
        link = "on" if re.match(r"how\s+many\b", two, re.I) else "of"  # "how many springs on LHJ5", not "springs of LHJ5"
        two = _PRONOUN.sub(product_id, two, count=1) if _PRONOUN.search(two) else f"{two.rstrip(' ?.!')} {link} {product_id}"
    return one, two


_TAKE_AND = re.compile(r"^(?P<ask>how\s+long\s+(?:does|do|will|should))\s+(?P<x>.+?)\s+take\s+(?P<on>on|for|in)\s+(?P<pid>[a-z]+-?\d+[a-z0-9-]*)"
                       r"\s+and\s+(?P<y>(?:the\s+)?[a-z][\w -]*?)\s*[?.!]*$", re.I)
_WHICH_ONES = re.compile(r"(?:which|what)\s+(?:ones|are\s+they|they\s+are|are\s+(?:their|the)\s+(?:part\s+)?(?:numbers|nos|nrs|pns|ids|names))\s*[?.!]*$", re.I)
_STEP_PRONOUN = re.compile(r"\b(?:it|that(?!\s+\w+s\b)|this)\b(?!\s+(?:step|op|operation)s?\b)", re.I)


# "... and which part?", "and how long": a second half that names nothing of its own asks about the first half's step
BARE_ASK = re.compile(r"^(?:and\s+)?(?:(?:which|what)\s+(?:parts?|part\s+numbers?|tools?|tooling)|how\s+long|how\s+many\s+seconds)\s*[?.!]*$", re.I)
# "that step", "this operation", "the same one": the first half's step, said outright
STEP_SAID = re.compile(r"\b(?:that|this|the\s+same)\s+(?:step|operation|op|one)\b"
                       r"|\bthe\s+(?:step|operation|op)\s+(?:it|they)\s+(?:goes|go|is|are|gets|get)\s+(?:in|into|on|onto|fitted\s+in|used\s+in)\b", re.I)


def refers_back(second: str, step: str = "") -> str:
    """A second half that speaks of the first half's thing ("how long does it take"): "" when it does not; with `step`,
    the half with that step put in for the word that refers back."""
    if not _STEP_PRONOUN.search(second):
        return ""
    return _STEP_PRONOUN.sub(step, second, count=1) if step else second


def per_product(question: str, ids: list[str], kinds: dict[str, str]) -> list[str]:
    """One question for each product a question names by ID ("how many steps does CPL3 have, and how many does
    CCB8", "the opening operation of each (TBP8, DCH4)"): the other products' IDs, and their kinds where written
    out, replaced by this one's, so each question names one product in the words of the whole."""
    asked = []
    if m := EXCEPT.search(question):
        # "which tool does ICL47 need that the CRL19 release latch doesn't use at all": each one's own list, then the difference
        question = question[:m.start()].rstrip(" ,") + "?"
    for pid in ids:
        q = question
        for other in ids:
            if other == pid:
                continue
            if words := [w for w in (kinds.get(other) or "").lower().split() if w not in (kinds.get(pid) or "").lower().split()]:
                # "the base knuckle ABK9" of a desk lamp base knuckle: its own kind words go with it
                q = re.sub(rf"\b(?:(?:{'|'.join(map(re.escape, words))})\s+){{1,3}}(?={re.escape(other)}(?![\w-]))", "", q, flags=re.I)
            q = re.sub(rf"(?<![\w-]){re.escape(other)}(?![\w-])", pid, q, flags=re.I)
            kind = kinds.get(other) or ""
            if kind and kind.lower() not in (kinds.get(pid) or "").lower():
                q = re.sub(rf"\b{re.escape(kind)}\b", kinds.get(pid) or pid, q, flags=re.I)
        # "which of CPL3 and CCB8 uses a torque driver": does each
        q = re.sub(rf"\bwhich\s+(?:one\s+)?of\s+(?:the\s+)?({re.escape(pid)})\s+(use|need|require|take|have)s?\b", r"does \1 \2", _once(q, pid), flags=re.I)
        # "the two step hinges FSH62 (and SSH74) have in common": each one's own list ("which tools do FSH62 use")
        q = re.sub(rf"\b(?:the\s+)?(?:two|both)\s+(?:[a-z-]+\s+){{0,3}}(?={re.escape(pid)}\b)", "", q, flags=re.I)
        q = re.sub(r"\bhave\s+in\s+common\b|\b(?:share|shares)\b(?!\s+with)", "use", q, flags=re.I)
        # "which tools are shared between PRM3 and RRC2", "the parts common to PCS4 and BFT7": each one's own list
        q = re.sub(r"\b(?:are|is)\s+(?:shared|common)\s+(?:between|by|across|to)\b|\b(?:are|is)\s+common\s+to\b", "are used on", q, flags=re.I)
        # "what's the combined time" of one of them is its total
        asked.append(re.sub(r"\b(?:the\s+)?combined\s+(?:assembly\s+|build\s+|work\s+)?time\b", "the total time", q, flags=re.I))
    return asked


def _once(question: str, pid: str) -> str:
    """The question with the product named once: "on DCH4 and on DCH4" → "on DCH4", "the GTP4 routing and the GTP4
    routing" → "the GTP4 routing", "both" dropped; "how many steps does CPL3 have, and how many does CPL3 have" →
    its first half, when the second repeats its words."""
    q = re.sub(rf"(?<![\w-])({re.escape(pid)})((?:\s+[a-z]+)?)(?:\s*(?:,|and|&|or|as\s+well\s+as|plus)\s*(?:(?:on|for|of|in|to|with)\s+)?"
               rf"(?:(?:the|one|a|an)\s+)?{re.escape(pid)}\2(?![\w-]))+", r"\1\2", question, flags=re.I)
    # "bearing pressing on the SSH9 plus bearing pressing on the SSH9": said once
    q = re.sub(r"(?P<x>\b[\w-]+(?:\s+[\w-]+){1,8})\s*(?:,|\band\b|\bplus\b|&|\+)\s*(?P=x)\b", r"\g<x>", q, flags=re.I)
    q = re.sub(r"\bboth\s+", "", q, flags=re.I)
    if (m := _SECOND.match(q)) and set(_words(m.group("b"))) <= set(_words(m.group("a"))) | {"also"}:
        return m.group("a").strip(" ,;") + "?"
    return q


def _words(text: str) -> list[str]:
    return re.findall(r"[a-z0-9]+", text.lower())


# "what is different between km4 and ek2", "which is longer": the products compared, which no answer about each of
# them in turn answers
CONTRASTED = re.compile(r"\b(?:differ\w*|difference|same|similar\w*|unlike|whereas|more|fewer|less|longer|shorter|faster|slower|quicker)\b", re.I)
_LONGER = re.compile(r"\b(?:longer|slower|more\s+(?:assembly\s+|build\s+|work\s+)?time)\b")
_SHORTER = re.compile(r"\b(?:shorter|quicker|faster|less\s+(?:assembly\s+|build\s+|work\s+)?time)\b")
_COUNTED = re.compile(r"\b(more|fewer|less)\s+(?:\w+\s+)?(steps|operations|ops|part\s+numbers|parts|components|tools)\b")


def compared_figure(low: str) -> Optional[tuple[str, bool]]:
    """The figure two products are compared by and whether the larger wins ("which takes longer": ("time", True),
    "fewer steps": ("steps", False)), or None when the question compares something else or two figures."""
    counted = _COUNTED.findall(low)
    timed = [True] * len(_LONGER.findall(low)) + [False] * len(_SHORTER.findall(low))
    if len(counted) + len(timed) != 1:
        return None
    if timed:
        return "time", timed[0]
    word, noun = counted[0]
    measure = {"operations": "steps", "ops": "steps", "part numbers": "parts", "components": "parts"}.get(re.sub(r"\s+", " ", noun), noun)
    return measure, word == "more"


# "which tools are common to both", "the parts SPC2 has in common with LMP7", "tools that show up in both routings":
# what every one of them has
COMMON = re.compile(r"\b(?:in\s+common|common\s+to|common|shared?|shares|sharing|(?:in|on|by|for|across)\s+both|both\s+(?:of\s+them\s+)?(?:use|need|have|require|take|call\s+for)|(?:are|is)\s+(?:using|needing)\s+both|(?:go|goes|used|fitted|needed)\s+(?:in|into|on|by)\s+both|both\s+[a-z -]{3,40},\s*[\w-]+\s+and\s+[\w-]+\s*,\s*(?:use|need|have|require|share))\b", re.I)


# "which tools does the KPD7 need that the LCY4 doesn't use", "parts of cm2 but not cm3": what the others lack
EXCEPT = re.compile(r"\b(?:that|which)\s+(?:the\s+)?(?P<a>[\w-]+)(?:\s+(?!doesn|does|don|do|never|lacks?)[a-z-]+){0,3}?\s+(?:doesn'?t|does\s+not|don'?t|do\s+not|never|lacks?)\b"
                    r"|\bbut\s+not\s+(?:on\s+|in\s+|for\s+|by\s+|with\s+)?(?:the\s+)?(?P<b>[\w-]+)"
                    r"|\bnot\s+(?:used|needed|required|found)\s+(?:on|in|by|for)\s+(?:the\s+)?(?P<c>[\w-]+)", re.I)


def excepted(question: str, ids: list[str]) -> Optional[str]:
    """The product a question subtracts ("that the LCY4 doesn't use": LCY4), or None."""
    m = EXCEPT.search(question)
    said = next((g for g in m.groups() if g), "") if m else ""
    return next((pid for pid in ids if pid.lower() == said.lower()), None)


# "the combined work content of the two", "how many steps between them": the figures added up
SUMMED = re.compile(r"\b(?:combined|together|altogether|in\s+total|total\s+of\s+(?:both|the\s+two)|between\s+them|sum|summed|add(?:ed)?\s+up|all\s+told|in\s+all|plus)\b", re.I)


def _singular(text: str) -> str:
    """"the first operations", "times for op 10": one step's words."""
    text = re.sub(r"\b(operations|steps|ops|tasks)\b", lambda w: w.group(1)[:-1], text, count=1)
    return re.sub(r"\btimes\b", "time", text, count=1)
