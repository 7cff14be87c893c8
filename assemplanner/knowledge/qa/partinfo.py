"""A question about one part number and nothing else: "part p2405?", "what is p2305", "where does p2407 go".

Such a question is about that part: what it is, which products and steps use it, how many and in
what role. Answering with every part of the product that uses it (or refusing it as not
understood) answers a different question, so the engine routes it here when the question's
other words are only the ones a part question is made of (PROFILE_WORDS); any other word (a
torque, a supplier, a step) leaves the question to the family that understood it, or to a refusal.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Optional

from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.qa.answer import Answer, Evidence
from assemplanner.knowledge.qa.facts import StepData, Unanswerable
from assemplanner.knowledge.qa.parse import Parsed
from assemplanner.knowledge.qa.queries import PROFILE_QUERY
from assemplanner.knowledge.qa.render import ROLE_SHORT
from assemplanner.knowledge.qa.text import canon, cap, join, natural, num, stem, word_match

if TYPE_CHECKING:
    from assemplanner.knowledge.qa.engine import QAEngine

# Intents a bare part question is misread as (a product-wide parts list, not understood, the
# products only): the ones this family may take over. Every other intent keeps its question.
TAKES_OVER = {"parts", "unknown", "products_requiring", "count", "quantity", "process", "tools"}

PROFILE_WORDS = set("""
what whats what's is it its it's are was the a an this that part component item piece
number no nr pn p/n id where wheres where's does do did go goes gone going used use uses using get gets got put
which step steps operation operations op ops task stage product products in on into of for at to and or
tell me about info information details detail describe show find look up please can could you i we
installed install fitted fit mounted mount needed need needs required require requires belong belongs appear
appears come comes when kind sort type name named called
how many much pieces piece pcs quantity qty per single one each unit units total altogether
role roles base assembly tooling reference carrier play plays take takes taken actually built
again exactly denote denotes designated designation assigned call calls quantity quantities component components
fits fitting per have has build builds unit units process routing line else
refer refers stand stands mean means thing things them they these those sorry exactly again just
""".split())
# A step question about a part that also asks what the part is, how many or its role: the profile answers all of it.
ALSO_ABOUT_PART = re.compile(r"\bwhat\s+(?:is|part|component|products?)\b|\bhow\s+many\b|\brole\b|\bwhich\s+products?\b")


_WORD = re.compile(r"[a-z0-9][a-z0-9'/-]*")
# "is p203 the valve body", "is it correct that p9002 is the lever handle": whether the part is the thing named
NAME_CLAIM = re.compile(r"^(?:is|are)\s+(?:it\s+(?:correct|true|right|the\s+case)\s+that\s+)?(?:part\s+)?(p-?\d+)\s+(?:is\s+)?"
                        r"(?:the|a|an)\s+((?!base\b|reference\b|assembly\b|tooling\b|carrier\b|datum\b)[a-z][a-z -]*?)"
                        r"(?:\s+(?:part|one))?(?:\s+(?:of|in|on|for)\s+(?:the\s+|a\s+|an\s+)?(?:[a-z-]+\s+){0,3}?[a-z]+-?\d+[a-z0-9-]*(?:\s+[a-z-]+)?)?\s*$")


def part_question(text: str, part_ids: set[str], product_words: set[str], name_words: set[str] = frozenset()) -> Optional[str]:
    """The one part number a question is only about (its own name's words allowed: "p2850 bolts"), or None."""
    if len(part_ids) != 1:
        return None
    (pn,) = part_ids
    rest = [w.strip("'") for w in _WORD.findall(text.lower()) if w != pn]
    if all(w in PROFILE_WORDS or w in product_words or w in name_words or w.rstrip("s") in name_words for w in rest):
        return pn
    return None


def part_profile(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    pn = answer.entities["part_number"]
    catalog = eng.catalog()
    rows = [r for r in eng.select(answer, PROFILE_QUERY, pn=pn)
            if r["pid"].value in catalog and r["g"].value == catalog[r["pid"].value].graph]
    if parsed.product:
        rows = [r for r in rows if r["pid"].value == parsed.product]
    if not rows:
        where = f" in {catalog[parsed.product].label}" if parsed.product else ""
        raise Unanswerable(f"The knowledge base does not mention that part number{where}.")
    names = sorted({r["name"].value for r in rows if r.get("name")})
    uses = []
    for pid in sorted({r["pid"].value for r in rows}, key=natural):
        product = catalog[pid]
        steps = []
        for r in (r for r in rows if r["pid"].value == pid):
            extra = []
            if r.get("qty"):
                qty = num(float(r["qty"].value))
                # "2 O-rings": the count with the part's own name, as the document writes it
                pieces = f"{qty} piece{'s' if qty != '1' else ''}"
                extra.append(f"{pieces} ({qty} {r['name'].value})" if r.get("name") and qty != "1" else pieces)
            role = v.ROLE_FROM_IRI.get(r["role"].value) if r.get("role") else None
            if role:
                extra.append(ROLE_SHORT[role])
            steps.append(f"step {r['index'].value} ({r['op'].value}" + (f", {', '.join(extra)}" if extra else "") + ")")
        pieces = [float(r["qty"].value) for r in rows if r["pid"].value == pid and r.get("qty")]
        total = f", {num(sum(pieces))} pieces in total" if len(pieces) > 1 and len(pieces) == len(steps) else ""
        uses.append(f"{product.label} in {join(steps)}{total}")
        for r in (r for r in rows if r["pid"].value == pid):
            answer.evidence.append(Evidence(f"{pid} step {r['index'].value}", "uses part", pn))
    what = f" ({' / '.join(names)})" if names else ""
    answer.text = f"Part {pn}{what} is used by {join(uses)}."
    answer.answerable = True
    if len({(r["pid"].value, r["index"].value) for r in rows}) == 1:  # "what's p212 and how long is the step it goes in"
        answer.entities["step"] = {"index": int(rows[0]["index"].value), "operation": rows[0]["op"].value}
        answer.entities["product"] = rows[0]["pid"].value
    if _ASKS_TOOL.search(parsed.message or parsed.text):
        # "p16462 - what is it and which tool goes with it": the tools of the steps that use it
        said = [f"step {st.index} of {pid} uses {join(st.tools)}" if st.tools else f"step {st.index} of {pid} names no tool"
                for pid, st in _used_in(eng, rows, answer)]
        answer.text += " " + cap("; ".join(said)) + "."
    if claimed := answer.entities.get("claimed_name"):
        if not names:
            raise Unanswerable(f"The documents give no name for that part number, so they cannot say whether it is the {claimed}.")
        claimed, how = _claimed_use(claimed)
        said = {stem(w) for w in canon(claimed).split()}
        fits = any(said <= {stem(x) for x in canon(n).split()} for n in names)
        if fits and how:
            # "the plug screwed into the valve seat": the name fits; the use must be the documents' own words too
            written = set().union(*(_step_words(st) for _, st in _used_in(eng, rows, answer)))
            if not _says(how, written):
                if other := _same_name_used_so(eng, rows, pn, names, how, answer):
                    # "is p201 the O-ring that goes on the valve stem": no, that O-ring is another part number
                    answer.text = f"No: part {pn} is the {' / '.join(names)} of another step; the one {how} is {other}. " + answer.text
                    return
                raise Unanswerable(f"That part number is the {' / '.join(names)}, but the documents do not describe it as {how}.")
        answer.text = (f"Yes: part {pn} is the {' / '.join(names)}. " if fits else
                       f"No: part {pn} is the {' / '.join(names)}, not the {claimed}. ") + answer.text


_ASKS_TOOL = re.compile(r"\b(?:which|what)\s+tools?\b|\bwith\s+what\s+tool\b")
# "the plug screwed into the valve seat", "the ring that seals the bonnet": a name, then how it is used
_CLAIMED_USE = re.compile(r"^(.+?)\s+((?:that|which|who)\s.+|(?:[a-z]+(?:ed|en)|slid|put|set|fit|laid|held|stuck|spun|wound|bent|cut|hung)\s+(?:into|onto|in|on|to|over|through|under|around|from|with|by|between|against)\s.+)$")
_USE_FILLER = frozenset("that which who is are gets get goes go the a an into onto in on to over through under around from with by between against".split())


def _used_in(eng: "QAEngine", rows: list, answer: Answer) -> list[tuple[str, StepData]]:
    """The steps that use the part, each with its product's ID, from the part's usage rows."""
    catalog, used = eng.catalog(), []
    for pid in sorted({r["pid"].value for r in rows}, key=natural):
        at = {int(r["index"].value) for r in rows if r["pid"].value == pid}
        used += [(pid, st) for st in eng.step_profiles(catalog[pid], answer) if st.index in at]
    return used


def _step_words(st: StepData) -> set[str]:
    """A step's own words: its operation's name and its instruction."""
    return set(canon(f"{st.operation} {st.description}").split())


def _says(how: str, written: set[str]) -> bool:
    """Whether every word of a claimed use is one of the step's own words (in any of its forms)."""
    return all(any(word_match(w, x) for x in written) for w in canon(how).split() if w not in _USE_FILLER)


def _same_name_used_so(eng: "QAEngine", rows: list, pn: str, names: list[str], how: str, answer: Answer) -> str:
    """Another part number of the same name in the same product whose step says the claimed use, as
    "p208 (step 8 of prv1)"; "" when there is none (or several)."""
    catalog, found = eng.catalog(), []
    for pid in sorted({r["pid"].value for r in rows}, key=natural):
        for st in eng.step_profiles(catalog[pid], answer):
            found += [f"{u.number} (step {st.index} of {pid})" for u in st.usages
                      if u.number and u.number.lower() != pn and u.name in names and _says(how, _step_words(st))]
    return found[0] if len(set(found)) == 1 else ""


def _claimed_use(claimed: str) -> tuple[str, str]:
    """The name a claim gives a part, and what it says of the part's use ("" when nothing)."""
    m = _CLAIMED_USE.match(claimed)
    return (m.group(1), m.group(2)) if m else (claimed, "")


HANDLERS = {"part_profile": part_profile}
