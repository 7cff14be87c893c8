"""Questions about what a step or a whole product needs: parts, tools, roles, quantities."""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Optional

from assemplanner.knowledge import vocab as v

from assemplanner.knowledge.qa.answer import Answer, Evidence
from assemplanner.knowledge.qa.facts import ProductRef, Unanswerable
from assemplanner.knowledge.qa.parse import CARDINALS, Parsed, ROLE_NAMES, left_out_items
from assemplanner.knowledge.qa.queries import node, PROCESS_QUERY, ROLES_QUERY, TOOLS_QUERY
from assemplanner.knowledge.qa.render import step_head, with_role
from assemplanner.knowledge.qa.text import PART_NUMBER, canon, cap, code_number, join, natural, num, singular, stem, word_match

if TYPE_CHECKING:
    from assemplanner.knowledge.qa.engine import QAEngine


def parts(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    product = eng.product(parsed, answer)
    if parsed.step is None and parsed.left_out and not _asks_parts(parsed.text) and parsed.left_out in {
            t.lower() for t in tools_of(eng, product, answer)[0]}:
        return needs(eng, parsed, answer)  # "what else besides the rubber mallet do I need": a tool left out, so tools too
    if parsed.step is None:
        if (thing := _number_of_thing(parsed.text, product)) and not any(
                u.number and any(word_match(thing[-1], w) for w in canon(u.name or "").split()[-1:])
                for st in eng.step_profiles(product, answer) for u in st.usages):
            # "what's the part number of the glue used on the QDV6": no numbered part of it is glue ("the clutch
            # cable": "cable ferrules" are ferrules)
            raise Unanswerable(f"No numbered part of {product.label} is called \"{' '.join(thing)}\".")
        return product_parts(eng, product, answer, without_tooling=parsed.without_tooling or parsed.components,
                             left_out=parsed.left_out, skip_steps=frozenset(parsed.skip_steps),
                             with_quantities=bool(_WITH_QUANTITIES.search(parsed.message or parsed.text)))
    sentences = []
    found = eng.targets(parsed, product, answer)
    if _ASKS_NUMBER.search(parsed.text) and not any(u.number for st in found for u in st.usages):
        # "what's the part number of the sensor cable that gets routed": the document gives none
        raise Unanswerable(f"The document gives no part number for {join([step_head(st, product) for st in found])}.")
    if ((m := _NUMBER_OF.search(parsed.text)) and (head := _thing_words(m.group(1))[-1:])
            and not any(u.number and any(word_match(head[0], w) for w in canon(u.name or "").split()) for st in found for u in st.usages)):
        # "what's the part number of the valve stem": no numbered part of the step is a stem (the step only mentions one)
        raise Unanswerable(f"The documents give no part number for a {m.group(1)} of {product.label}.")
    for st in found:
        head = cap(step_head(st, product))
        parts = [with_role(u) for u in st.usages if not (u.previous and not u.role)
                 and not (parsed.without_tooling and u.role == "tooling")]
        if not parts and not st.tools:
            sentences.append(f"{head} names no parts or tools.")
            continue
        text = f"{head} uses the parts: {join(parts)}." if parts else f"{head} names no parts."
        text += f" Tools: {join(st.tools)}." if st.tools else " No other tool is named."
        sentences.append(text)
    answer.text = " ".join(sentences)
    answer.answerable = True


_ASKS_NUMBER = re.compile(r"^(?:(?:what|which)(?:'s|\s+is|\s+are)?\s+)?(?:the\s+)?(?:part\s+(?:numbers?|no\.?|#|ids?|codes?)|p-?numbers?|pns?)\b")


# "the part number of the valve stem in the tpv6": the thing whose number is asked
_NUMBER_OF = re.compile(r"\bpart\s+(?:numbers?|no\.?|#|ids?|codes?)\s+(?:of|for)\s+(?:the\s+|a\s+|an\s+)?([a-z][a-z0-9 -]*?)"
                        r"(?=\s+(?:in|on|of|for|used|that|which|at|during|from|the|a|an|we|you|they|gets?|is|are|being)\b|\s*[?.!]*$)")


_WHOLE = frozenset({"part", "parts", "component", "components", "item", "items", "each", "every", "all", "everything", "whole",
                    "product", "assembly", "unit", "kit", "bom", "list", "build", "one"})


def _thing_words(phrase: str) -> list[str]:
    """A thing's words without a word that only says it is one ("the TPA piece": tpa)."""
    words = canon(phrase).split()
    return [w for w in words if w not in ("piece", "pieces", "bit", "bits", "thing", "things")] or words


def _number_of_thing(text: str, product: ProductRef) -> Optional[list[str]]:
    """The words of the one thing whose part number a product-wide question asks ("the glue"), None when it asks
    for the product's parts ("the part numbers for cfk8", "of each part")."""
    m = _NUMBER_OF.search(text)
    words = _thing_words(m.group(1)) if m and re.search(r"\sof\s", m.group(0)) else []  # "part numbers for ...": the product's
    kind = set(canon(product.kind or "").split()) | {product.id.lower()}
    if not words or any(w in _WHOLE or w == product.id.lower() for w in words) or all(w in kind for w in words):
        return None
    return words


def _named(phrase: str, name: str) -> bool:
    """Whether a tool or part name is one that "besides X (and Y)" leaves out (every word of X in it: "the screws" of "M5 screws")."""
    words = canon(name).split()
    return any(all(any(word_match(w, n) for n in words) for w in canon(item).split()) for item in left_out_items(phrase))


def names_item(eng: "QAEngine", product: ProductRef, item: str, answer: Answer) -> bool:
    """Whether a phrase names a tool or a part of the product (not a step): "the torque driver", "the screws", "p9656"."""
    tools, tooling = tools_of(eng, product, answer)
    names = [u.name for st in eng.step_profiles(product, answer) for u in st.usages if u.name]
    numbers = {u.number.lower() for st in eng.step_profiles(product, answer) for u in st.usages if u.number}
    return all(one.lower() in numbers or any(_named(one, n) for n in [*tools, *tooling, *names]) for one in left_out_items(item))


# "with quantities", "w/ qty", "and how many of each": each number's count in the product too
_WITH_QUANTITIES = re.compile(r"\b(?:quantit(?:y|ies)|qty|qtys|qties|how\s+many\s+of\s+each|counts?\s+of\s+each)\b")


def product_parts(eng: "QAEngine", product: ProductRef, answer: Answer, without_tooling: bool = False,
                  left_out: Optional[str] = None, skip_steps: frozenset[int] = frozenset(),
                  with_quantities: bool = False) -> None:
    rows = eng.select(answer, PROCESS_QUERY, prod=node(product.iri))
    numbers: dict[str, list[int]] = {}
    for row in rows:
        if row.get("pn") and int(row["index"].value) not in skip_steps:  # "not counting the test step"
            numbers.setdefault(row["pn"].value, []).append(int(row["index"].value))
    if not numbers:
        raise Unanswerable(f"The document of {product.label} gives no part numbers.")
    # each number with the name its first step gives it ("p2407 sensor chamber (step 5)")
    names = {}
    roles: dict[str, set] = {}
    counts: dict[str, Optional[float]] = {}  # a number's pieces over its steps; None where a step gives no count
    for st in eng.step_profiles(product, answer):
        for u in st.usages:
            if u.number and u.name and u.name.lower() != u.number.lower():
                names.setdefault(u.number, u.name)
            if u.number:
                roles.setdefault(u.number, set()).add(u.role)
            if u.number and not u.previous and st.index not in skip_steps:
                had = counts.get(u.number, 0.0)
                counts[u.number] = None if had is None or u.quantity is None else had + u.quantity
    left_out_name, left_out = left_out, []
    if without_tooling:
        # a number used only as tooling is no part of the product ("not the inspection tooling")
        left_out = sorted((pn for pn in numbers if roles.get(pn) == {"tooling"}), key=natural)
        numbers = {pn: idx for pn, idx in numbers.items() if pn not in left_out}
    besides = []
    if left_out_name and not skip_steps:  # "the parts other than the screws"
        asked = {one.lower() for one in left_out_items(left_out_name)}
        besides = [pn for pn in numbers if pn.lower() in asked or (pn in names and _named(left_out_name, names[pn]))]
        numbers = {pn: idx for pn, idx in numbers.items() if pn not in besides}
    def count(pn: str) -> str:
        q = counts.get(pn)
        return "" if not with_quantities else ", quantity not stated" if q is None else f", {num(q)} piece{'s' if q != 1 else ''}"

    listed = [
        f"{pn}{' ' + names[pn] if pn in names else ''} (step{'s' if len(set(idx)) > 1 else ''} {', '.join(str(i) for i in sorted(set(idx)))}{count(pn)})"
        for pn, idx in sorted(numbers.items(), key=lambda kv: natural(kv[0]))
    ]
    answer.text = f"{cap(product.label)} uses {len(numbers)} numbered parts: {join(listed)}."
    answer.entities["parts"] = {pn: names.get(pn, "") for pn in sorted(numbers, key=natural)}
    if with_quantities and numbers and all(counts.get(pn) is not None for pn in numbers):
        answer.text += f" {num(sum(counts[pn] for pn in numbers))} pieces in all."  # "how many individual pieces, counting quantities"
    if left_out:
        answer.text += f" Left out as tooling: {len(left_out)} part number{'s' if len(left_out) != 1 else ''}."
    if skip_steps:
        answer.text += f" Left out, as asked: {_steps_note(list(skip_steps))}."
    elif left_out_name:
        # by name, not number: a part list answer names the numbers it lists and no other
        answer.text += f" Left out, as asked: {join([names.get(pn, 'one part number') for pn in besides])}." if besides else ""
    answer.answerable = True


def tools(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    product = eng.product(parsed, answer)
    if parsed.step is None:
        return product_tools(eng, product, answer, left_out=parsed.left_out, skip_steps=frozenset(parsed.skip_steps))
    sentences = []
    any_tool = False
    holder = _HOLDER.search(parsed.message or parsed.text)
    for st in eng.targets(parsed, product, answer):
        tooling = [u.label() for u in st.usages if u.role == "tooling"]
        named = st.tools + tooling
        head = step_head(st, product)
        if holder and named and not any(_HOLDER_WORD.search(n) for n in named):
            # "what fixture do the assemblies sit in": not the screwdriver the step uses
            holding = [u for u in st.usages if u.role != "tooling" and u.name and _HOLDING_PART.search(u.name)]
            if holding:  # "screw bottoming tooling p65", given as the step's base part: what the work sits in
                any_tool = True
                sentences.append(f"{cap(head)} holds the work in {join([with_role(u) for u in holding])}; its tools: {join(named)}.")
            else:
                sentences.append(f"The document names no {holder.group(1)} among the tools of {head}: it uses {join(named)}.")
            continue
        if named:
            any_tool = True
            sentences.append(f"{cap(head)} uses {join(named)}.")
        else:
            sentences.append(f"The document names no tool for {head}.")
    answer.text = " ".join(sentences)
    answer.answerable = any_tool


# "what fixture do the assemblies sit in", "which jig holds it": a tool that holds the work, not any tool
_HOLDER = re.compile(r"\b(?:which|what)\s+(?:kind\s+of\s+)?(fixture|jig|nest|holder|cradle)s?\b")
_HOLDING_PART = re.compile(r"\b(?:fixture|jig|nest|holder|cradle|tooling)s?\b", re.I)
_HOLDER_WORD = re.compile(r"\b(?:fixture|jig|nest|holder|cradle|tooling|clamp|vise|vice|base|seat|plate)s?\b", re.I)


# "on HBL7, which tool gets picked up in more than one step", "is there a tool on RTP4 used in more than one step"
SEVERAL_STEPS = re.compile(r"\btools?\b.*\b(?:in|on|at|for|by)\s+(?:more\s+than\s+one|several|multiple|two\s+or\s+more|two(?:\s+(?:different|diferent|separate|seperate|distinct))?)\s+(?:steps?|operations?|ops?|stations?)\b"
                           r"|^(?:(?:on|for)\s+\S+\s*,?\s*)?(?:which|what|is|are|does|do)\b(?!.*\beven\s+(?:if|though)\b).*\btools?\b.*\bused\s+twice\b")


# "which part numbers on prv1 are used in more than one operation"
PARTS_IN_SEVERAL = re.compile(r"\bpart(?:s|\s+numbers?)?\b.*\b(?:in|on|at|for|by)\s+(?:more\s+than\s+one|several|multiple|two\s+or\s+more)\s+(?:steps?|operations?|ops?|stations?)\b")


def tools_in_several(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    """The tools (or, asked so, the part numbers) of a product that more than one of its steps use."""
    product = eng.product(parsed, answer)
    if PARTS_IN_SEVERAL.search(parsed.message or parsed.text) and not SEVERAL_STEPS.search(parsed.message or parsed.text):
        noun = "numbered part"
        used: dict[str, list[int]] = {}
        names: dict[str, str] = {}
        for st in eng.step_profiles(product, answer):
            for u in st.usages:
                if u.number and not u.previous and st.index not in used.get(u.number, []):
                    used.setdefault(u.number, []).append(st.index)
                    names.setdefault(u.number, f"{u.number} {u.name}" if u.name and u.name.lower() != u.number.lower() else u.number)
        items = {names[pn]: idx for pn, idx in sorted(used.items(), key=lambda kv: natural(kv[0]))}
    else:
        noun = "tool"
        items, _ = tools_of(eng, product, answer)
    if not items:
        raise Unanswerable(f"The document of {product.label} names no {noun}s.")
    several = {t: idx for t, idx in items.items() if len(idx) > 1}
    answer.entities["tools" if noun == "tool" else "parts"] = list(several)
    from assemplanner.knowledge.qa.features import asks_yes_no

    yes_no = asks_yes_no(parsed)  # "is any tool used on more than one step?"
    said = (f"{len(several)} {noun}{'s' if len(several) != 1 else ''} of {product.label} {'are' if len(several) != 1 else 'is'} "
            "used in more than one step: " + join([f"{t} ({_steps_note(idx)})" for t, idx in several.items()]) + "."
            if several else f"no {noun} of {product.label} is used in more than one step.")
    answer.text = (("Yes: " if several else "No: ") + said) if yes_no else cap(said)
    answer.answerable = True


# "how many steps don't list any parts", "which ops have no tool": the steps whose document names none
STEPS_WITHOUT = re.compile(r"\b(?:steps?|ops?|operations?)\b[^?.!]*?\b(?:don'?t|do\s+not|does\s+not|doesn'?t|have\s+no|has\s+no|with\s+no|without|(?:list|lists|name|names|use|uses|need|needs)\s+no)"
                           r"\s+(?:list\s+|name\s+|use\s+|have\s+|need\s+|give\s+|state\s+)?(?:any\s+)?(?P<what>parts?|tools?|times?)\b")


def steps_without(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    """The steps of a product whose document lists no part (tool, time), counted and named."""
    product = eng.product(parsed, answer)
    what = STEPS_WITHOUT.search(parsed.message or parsed.text).group("what").rstrip("s")
    has = {"part": lambda st: any(u.number or u.name for u in st.usages if not u.previous),
           "tool": lambda st: bool(st.tools), "time": lambda st: st.duration is not None}[what]
    bare = [st for st in eng.step_profiles(product, answer) if not has(st)]
    answer.entities["steps"] = [st.index for st in bare]
    listed = join([f"step {st.index} ({st.operation})" for st in bare])
    answer.text = (f"{len(bare)} step{'s' if len(bare) != 1 else ''} of {product.label} list{'' if len(bare) != 1 else 's'} no {what}: {listed}."
                   if bare else f"Every step of {product.label} lists a {what}.")
    answer.answerable = True


_STEP_WORD = r"(?:ops?|operations?|steps?)"
# "ops 80 to 110", "steps 1 to 4", "from op 10 through op 80", "just ops 10, 20 and 30"
_STEP_RANGE = re.compile(rf"\b(?P<w>{_STEP_WORD})\s*(?P<a>\d+)\s*(?:to|-|\u2013|through|thru|till|until)\s*(?:{_STEP_WORD}\s*)?(?P<b>\d+)\b")
_STEP_LIST = re.compile(rf"\b(?P<w>{_STEP_WORD})\s*(?P<ns>\d+(?:\s*,\s*(?:{_STEP_WORD}\s*)?\d+)*\s*,?\s*(?:and|&)\s*(?:{_STEP_WORD}\s*)?\d+)\b")
_STEP_ENDS = re.compile(r"\b(first|last|final)\s+(two|three|four|five|\d+)\s+(?:steps|operations|ops|stations)\b")
_ASKS_TOOLS = re.compile(r"\b(?:tools?|tooling|equipment|kit|gear)\b")


def step_set(eng: "QAEngine", parsed: Parsed, answer: Answer, items: bool = True) -> Optional[list]:
    """The steps a tool or part question (any question, with `items` False) names as a range or list of two or more
    ("which tools are needed across ops 80 to 110", "the first three steps"), or None."""
    m = _STEP_RANGE.search(parsed.message) or _STEP_LIST.search(parsed.message)
    ends = _STEP_ENDS.search(parsed.message)
    if not (m or ends) or not parsed.product or (items and not (_ASKS_TOOLS.search(parsed.message) or _asks_parts(parsed.message))):
        return None
    product = eng.product(parsed, answer)
    outline = eng.outline(product, answer)
    if not m:  # "the last two steps of SCX5": in document order
        n = int(ends.group(2)) if ends.group(2).isdigit() else CARDINALS.get(ends.group(2), 0)
        wanted = outline[:n] if ends.group(1) == "first" else outline[-n:] if n else []
        return wanted if 2 <= len(wanted) < len(outline) else None
    by_code = m.group("w").startswith("op") and any(o.code for o in outline)
    key = (lambda o: code_number(o.code) if o.code else None) if by_code else (lambda o: o.index)
    if m.re is _STEP_RANGE:
        lo, hi = int(m.group("a")), int(m.group("b"))
        wanted = [o for o in outline if key(o) is not None and lo <= key(o) <= hi]
    else:
        numbers = {int(n) for n in re.findall(r"\d+", m.group("ns"))}
        wanted = [o for o in outline if key(o) in numbers]
        if len(wanted) != len(numbers):
            raise Unanswerable(f"{cap(product.label)} has no {m.group('w').rstrip('s')} "
                               f"{join(sorted(str(n) for n in numbers - {key(o) for o in wanted}))}.")
    return wanted if len(wanted) >= 2 else None


def step_set_items(eng: "QAEngine", parsed: Parsed, answer: Answer, wanted: list, tools: Optional[bool] = None) -> None:
    """The tools (or parts) of the steps of a range or list, each with the steps that use it."""
    product = eng.product(parsed, answer)
    profiles = {st.index: st for st in eng.step_profiles(product, answer)}
    if tools is None:  # "which parts does that kit need": the parts; a kit of tools only when no parts are asked for
        tools = _ASKS_TOOLS.search(parsed.message) is not None and not _asks_parts(parsed.message)
    items: dict[str, list[int]] = {}
    for o in wanted:
        st = profiles[o.index]
        named = ([*st.tools, *(u.label() for u in st.usages if u.role == "tooling")] if tools else
                 [f"{u.number} {u.name}" if u.number else u.name for u in st.usages if not u.previous and u.role != "tooling" and (u.number or u.name)])
        for n in named:
            items.setdefault(n, []).append(o.index)
    codes = [o.code for o in wanted if o.code]
    which = f"steps {join([str(o.index) for o in wanted])}" + (f" ({join(codes)})" if len(codes) == len(wanted) else "")
    kind = "tools" if tools else "parts"
    answer.entities["steps"] = [o.index for o in wanted]
    answer.entities[kind] = list(items)
    answer.text = (f"{cap(which)} of {product.label} use {len(items)} {kind if len(items) != 1 else kind.rstrip('s')}: "
                   + join([f"{n} ({_steps_note(idx)})" for n, idx in items.items()]) + "." if items
                   else f"{cap(which)} of {product.label} name no {kind}.")
    answer.answerable = True


def _asks_parts(text: str) -> bool:
    """"Which parts / components are fitted": a question for the parts (plural), not for the one assembly part."""
    return re.search(r"\b(?:which|what)\s+(?:parts|components|part\s+numbers|items|pieces)\b", text) is not None


def role(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    product = eng.product(parsed, answer)
    role = parsed.role or "base"
    answer.entities["role"] = role
    if parsed.step is None and role == "base":
        # "which part is the base part of FFL6"; "which parts only ever serve as the base and are never assembled"
        only = bool(re.search(r"\bonly\b|\bnever\b.*\bassembl|\bexclusively\b", parsed.message or parsed.text))
        _product_role(eng, product, role, answer, only=only)
        asked = {n.lower() for n in PART_NUMBER.findall(parsed.text)}
        if len(asked) == 1 and (re.match(r"(?:is|are|was)\b", parsed.text) or re.search(r"\bconfirm\b", parsed.message or "")):
            # "can you confirm p6531 is the base part of CRB8": yes or no first
            answer.text = ("Yes. " if asked <= set(PART_NUMBER.findall(answer.text.lower())) else "No. ") + answer.text
        return
    if parsed.step is None and role == "assembly":
        # "what components are assembled in cm6 (not counting the check tooling)": its parts
        return product_parts(eng, product, answer, without_tooling=parsed.without_tooling or parsed.components)
    if parsed.step is None:
        raise Unanswerable(f"The question does not say which step of {product.label} it means.")
    sentences = []
    stated = False
    holding: set[str] = set()  # the part numbers that have the role, for a yes/no question
    for st in eng.targets(parsed, product, answer):
        holders = [u for u in st.usages if u.role == role]
        holding |= {u.number.lower() for u in holders if u.number}
        head = step_head(st, product)
        name = ROLE_NAMES[role]
        if holders:
            stated = True
            labels = []
            for u in holders:
                if u.previous:
                    labels.append(f"the previous step assembly (the work piece from the steps before step {st.index})")
                elif u.number:
                    labels.append(f"the {u.label()}")
                elif role == "product" or u.name.lower() in (product.kind.lower(), "product"):
                    labels.append(f"the {u.name} ({product.label} itself)")
                else:
                    labels.append(f"the {u.name} (named without a part number in this step)")
            plural = len(holders) > 1 or (
                holders[0].name.endswith("s") and not holders[0].name.endswith("ss") and not holders[0].previous
            )
            verb = "are" if plural else "is"
            noun = name + ("s" if plural and name.endswith("part") else "")
            sentences.append(f"The {noun} of {head} {verb} {join(labels)}.")
        elif role == "tooling" and st.tools:
            stated = True
            sentences.append(f"The document names no tooling part for {head}; the step uses {join(st.tools)}.")
        elif role == "assembly" and not any(u.role for u in st.usages) and any(u.number for u in st.usages) and (
                _asks_parts(parsed.text) or (len([u for u in st.usages if u.number and not u.previous]) == 1
                                             and re.search(r"\b(?:which|what)\s+part\b", parsed.text) and "role" not in parsed.text)):
            # "which parts are fitted in step 4", "what part is fitted when the clip gets snapped on" (the step's one
            # part): with no roles stated, the parts the step fits are its parts
            stated = True
            sentences.append(f"{cap(head)} fits {join([u.label() for u in st.usages if not u.previous])} "
                             "(the document states no part roles for this step).")
        else:
            roles = sorted({ROLE_NAMES[u.role] for u in st.usages if u.role})
            also = f" It states only the {join(roles)}." if roles else " It states no part roles for this step."
            sentences.append(f"The document does not state the {name} of {head}.{also}")
    answer.text = " ".join(sentences)
    answer.answerable = stated
    asked = set(PART_NUMBER.findall(parsed.text))
    if stated and len(asked) == 1 and re.match(r"(?:is|are|was)\b", parsed.text):
        # "is p58 the base part of the snap-fit": the answer says yes or no before it names the part
        answer.text = ("Yes. " if asked <= holding else "No. ") + answer.text


def _product_role(eng: "QAEngine", product: ProductRef, role: str, answer: Answer, only: bool = False) -> None:
    """"Which part is the base part of FFL6": the numbered parts any of its steps gives that role, with the steps;
    with `only`, those no step gives another role ("only ever the base, never the part being assembled")."""
    holders: dict[str, list[int]] = {}
    labels: dict[str, str] = {}
    other: set[str] = set()
    for st in eng.step_profiles(product, answer):
        for u in st.usages:
            if u.role == role and u.number:
                holders.setdefault(u.number, []).append(st.index)
                labels.setdefault(u.number, u.label())
            elif u.number and not u.previous:
                other.add(u.number)  # another role, or none stated: not only ever the base
    if only:
        holders = {pn: idx for pn, idx in holders.items() if pn not in other}
    if not holders:
        raise Unanswerable(f"The document of {product.label} gives no numbered part the role of {ROLE_NAMES[role]}.")
    listed = [f"the {labels[pn]} ({_steps_note(idx)})" for pn, idx in sorted(holders.items(), key=lambda kv: natural(kv[0]))]
    name = ROLE_NAMES[role] + ("s" if len(listed) > 1 and ROLE_NAMES[role].endswith("part") else "")
    answer.text = (f"The parts of {product.label} that are only ever {ROLE_NAMES[role]}s (no step gives them another role): "
                   f"{join(listed)}." if only else f"The {name} of {product.label} {'are' if len(listed) > 1 else 'is'} {join(listed)}.")
    answer.answerable = True


def part_role(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    product = eng.product(parsed, answer)
    name = parsed.feature or ""
    answer.entities["part"] = name
    sentences = []
    stated = False
    for st in eng.targets(parsed, product, answer):
        head = step_head(st, product)
        wanted = canon(name)
        found = [
            u for u in st.usages
            if (u.number and u.number.lower() == wanted)
            or (wanted and (canon(u.name) == wanted or canon(u.name).endswith(" " + wanted) or wanted.endswith(" " + canon(u.name))))
            or (u.previous and "previous" in wanted)
        ]
        if not found:
            sentences.append(f"{cap(head)} does not mention the {name}.")
            continue
        asked = parsed.role if re.match(r"^(?:is|are|was)\b", parsed.text) and parsed.role else None
        for u in found:
            if u.role and asked:
                stated = True
                yes = "Yes" if u.role == asked else "No"
                sentences.append(f"{yes}: in {head}, the {u.label().removeprefix('the ')} is the {ROLE_NAMES[u.role]}.")
            elif u.role:
                stated = True
                sentences.append(f"In {head}, the {u.label().removeprefix('the ')} is the {ROLE_NAMES[u.role]}.")
            else:
                sentences.append(f"The document does not state the role of the {u.name} in {head}.")
    answer.text = " ".join(sentences)
    answer.answerable = stated


def _name_stem(word: str) -> str:
    """A part name's word stemmed the same in the singular and the plural ("bearings" and "bearing": stem() takes the
    "-ing" off the one and the "-s" off the other)."""
    return stem(singular(word))


def quantity(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    product = eng.product(parsed, answer)
    name = parsed.feature or ""
    answer.entities["part"] = name
    sentences = []
    known = False
    wanted = " ".join(_name_stem(w) for w in canon(name).split())
    if parsed.step is None:
        return _product_quantity(eng, product, name, wanted, answer)
    for st in eng.targets(parsed, product, answer):
        head = step_head(st, product)
        found = [u for u in st.usages if wanted and " ".join(stem(w) for w in canon(u.name).split()).endswith(wanted)]
        if not found:
            sentences.append(f"{cap(head)} does not mention {name}.")
            continue
        for u in found:
            if u.quantity is not None:
                known = True
                sentences.append(f"{cap(head)} uses {num(u.quantity)} {u.name}" + (f" {u.number}." if u.number else "."))
            else:
                sentences.append(f"The document does not give the quantity of the {u.name} in {head}.")
    answer.text = " ".join(sentences)
    answer.answerable = known



def _in_order(words: list[str], within: list[str]) -> bool:
    it = iter(within)
    return all(any(w == x for x in it) for w in words)


def _product_quantity(eng: "QAEngine", product: ProductRef, name: str, wanted: str, answer: Answer) -> None:
    """"How many rivets does dl5 use": the quantities of every step that uses the part, added up."""
    from assemplanner.knowledge.qa.queries import STEP_QUERY

    found, loose = [], []
    # "how many p6204 go into one SMG4", "how many of the p9143 O-rings": the part number says which
    numbers = {n.lower() for n in PART_NUMBER.findall(name)}
    asked = wanted.split()
    for o in eng.outline(product, answer):
        for st in eng.subgraphs(answer, STEP_QUERY, s=node(o.iri)):
            for u in st.usages:
                by_number = bool(u.number) and (u.number.lower() == name.lower() or u.number.lower() in numbers)
                said = [_name_stem(w) for w in canon(u.name).split()]
                if by_number or (not numbers and wanted and " ".join(said).endswith(wanted)):
                    found.append((st, u))
                elif not numbers and len(asked) > 1 and said[-1:] == asked[-1:] and _in_order(asked, said):
                    loose.append((st, u))  # "M3 screws" of "M3 stainless screws": every word, in order, the same head
    found = found or loose
    if not found:
        raise Unanswerable(f"No step of {product.label} names {name}.")
    if any(u.quantity is None for _, u in found):
        raise Unanswerable(f"The document of {product.label} does not give the quantity of every {name}.")
    total = sum(u.quantity for _, u in found)
    where = join([f"{num(u.quantity)} {u.name}" + (f" {u.number}" if u.number else "") + f" in step {st.index} ({st.operation})" for st, u in found])
    answer.text = f"{cap(product.label)} uses {num(total)} {name}: {where}."
    answer.answerable = True
    answer.entities["figure"] = total


def tools_of(eng: "QAEngine", product: ProductRef, answer: Answer) -> tuple[dict[str, list[int]], dict[str, list[int]]]:
    """Every tool of a product and every tooling part (by part number), each with the steps that use it."""
    doc = v.document_name_from_graph(product.graph)
    tools: dict[str, list[int]] = {}
    for row in eng.select(answer, TOOLS_QUERY, prod=node(product.iri)):
        if row["g"].value != product.graph:
            continue
        i = int(row["index"].value)
        steps = tools.setdefault(row["tool"].value, [])
        if i not in steps:
            steps.append(i)
            answer.evidence.append(Evidence(row["s"].value, "ap:usesTool", row["tool"].value, doc))
    tooling: dict[str, list[int]] = {}
    for row in eng.select(answer, ROLES_QUERY, prod=node(product.iri)):
        if row["g"].value != product.graph or v.ROLE_FROM_IRI.get(row["role"].value) != "tooling":
            continue
        label = f"{row['name'].value} {row['pn'].value}"
        steps = tooling.setdefault(label, [])
        if int(row["index"].value) not in steps:
            steps.append(int(row["index"].value))
    return tools, tooling


def _steps_note(idx: list[int]) -> str:
    idx = sorted(set(idx))
    return f"step{'s' if len(idx) > 1 else ''} {', '.join(str(i) for i in idx)}"


def product_tools(eng: "QAEngine", product: ProductRef, answer: Answer, left_out: Optional[str] = None,
                  skip_steps: frozenset[int] = frozenset()) -> None:
    tools, tooling = tools_of(eng, product, answer)
    if skip_steps:  # "not counting the pressure test": the tools of the other steps
        tools, tooling = ({t: k for t, i in d.items() if (k := [x for x in i if x not in skip_steps])} for d in (tools, tooling))
    besides = []
    if left_out and not skip_steps:  # "which tools besides the torque driver"
        besides = [t for t in list(tools) + list(tooling) if _named(left_out, t)]
        tools = {t: i for t, i in tools.items() if t not in besides}
        tooling = {t: i for t, i in tooling.items() if t not in besides}
    if not tools and not tooling:
        raise Unanswerable(f"The document of {product.label} names no tools.")
    text = f"{cap(product.label)} uses {len(tools)} tool{'s' if len(tools) != 1 else ''}: " + join(
        [f"{t} ({_steps_note(idx)})" for t, idx in tools.items()]) + "." if tools else f"The document of {product.label} names no tools."
    if tooling:
        text += " Tooling parts (fixtures): " + join([f"{t} ({_steps_note(idx)})" for t, idx in tooling.items()]) + "."
    if besides:
        text += f" Left out, as asked: {join(besides)}."
    elif skip_steps:
        text += f" Left out, as asked: {_steps_note(list(skip_steps))}."
    answer.entities["tools"] = list(tools)
    answer.text = text
    answer.answerable = True


def needs(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    """"What do I need on the bench to put together an ECC3": its tools and its parts, both."""
    product = eng.product(parsed, answer)
    said = []
    for listing in (product_tools, product_parts):
        try:
            listing(eng, product, answer, left_out=parsed.left_out, skip_steps=frozenset(parsed.skip_steps))
            said.append(answer.text)
        except Unanswerable as exc:
            said.append(exc.text)
    answer.text = " ".join(said)
    answer.answerable = True


HANDLERS = {"parts": parts, "tools": tools, "tools_in_several": tools_in_several, "steps_without": steps_without, "role": role, "part_role": part_role, "quantity": quantity, "needs": needs}


# "which O-rings does prv1 use", "which of the prv1 parts are o-rings", "what springs go into cn9": the parts of one
# family, named by the plural of a word their names hold
_FAMILY = re.compile(r"\b(?:which|what)\s+(?:of\s+(?:the|its)\s+(?:[\w-]+\s+)?(?:parts|components)\s+(?:are|is)\s+(?:the\s+|an?\s+)?(?P<a>[a-z][\w-]*s)\b"
                     r"|(?P<b>[a-z][\w-]*s)\b(?:\s*\(\s*part\s+numbers?\s*\))?\s+(?:does|do|are|is|go|goes|get|gets)\b)")
_NOT_FAMILY = frozenset({"parts", "components", "tools", "steps", "operations", "ops", "products", "items", "pieces",
                         "numbers", "times", "jobs", "tasks", "stations", "roles", "things", "bits", "kinds", "types"})


def part_family(eng: "QAEngine", parsed: Parsed, answer: Answer) -> bool:
    """Answer "which O-rings does prv1 use": the product's numbered parts whose names hold the word; False when the
    question asks no family or the word names none of its parts (one step's parts are another question)."""
    m = _FAMILY.search(parsed.message or parsed.text) or _FAMILY.search(parsed.text)  # (or as the rewrites read it)
    if not m or parsed.intent not in ("parts", "unknown", "step", "quantity") or (parsed.step is not None and re.search(r"\d", parsed.step.text)):
        return False
    word = m.group("a") or m.group("b")
    if word in _NOT_FAMILY or not parsed.product:
        return False
    product = eng.product_or_none(parsed, answer)
    if product is None:
        return False
    family = singular(word).split()
    members: dict[str, tuple[str, list[int]]] = {}
    for st in eng.step_profiles(product, answer):
        for u in st.usages:
            if not u.number or u.previous or not u.name:
                continue
            # the family is the head of the name ("pressure spring", "O-ring 18x2"; not "spring seat")
            name = [w for w in singular(u.name).split() if not any(ch.isdigit() for ch in w)]
            if len(name) >= len(family) and all(
                    word_match(w, n) for w, n in zip(family, name[len(name) - len(family):])):
                members.setdefault(u.number, (u.name, []))[1].append(st.index)
    if not members:
        return False
    answer.intent = "part_family"
    listed = [f"{pn} {name} ({_steps_note(idx)})" for pn, (name, idx) in sorted(members.items(), key=lambda x: natural(x[0]))]
    answer.text = f"{cap(product.label)} uses {len(members)} numbered {word if len(members) != 1 else singular(word)}: {join(listed)}."
    answer.entities["parts"] = {pn: name for pn, (name, _) in members.items()}
    answer.answerable = True
    return True
