"""Question understanding for the embedded KnowledgeAgent (paper §3.3): text -> a structured request.

The parser is deterministic and knows nothing about a particular benchmark: it reads the
product, the step reference (number, ordinal word, first/last, operation code "op 60",
operation name, or a step relative to one: "the step after the laser marking"), the role,
the feature of a yes/no or list question, and the intent. It uses only the knowledge base's
catalog (product IDs and kinds) and, to resolve operation names, a product's outline; the
engine (qa.py) turns the result into SPARQL with every user-derived value bound safely.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Optional

from assemplanner.knowledge.qa import focus, grammar, order, spelling
from assemplanner.knowledge.qa.text import PART_NUMBER, canon, longest_first

ORDINALS = {
    "first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7, "eighth": 8,
    "ninth": 9, "tenth": 10, "eleventh": 11, "twelfth": 12, "thirteenth": 13, "fourteenth": 14,
    "fifteenth": 15, "sixteenth": 16, "seventeenth": 17, "eighteenth": 18, "nineteenth": 19, "twentieth": 20,
    "twenty-first": 21, "twenty-second": 22, "twenty-third": 23, "twenty-fourth": 24, "twenty-fifth": 25,
    "twenty-sixth": 26, "twenty-seventh": 27, "twenty-eighth": 28, "twenty-ninth": 29, "thirtieth": 30,
}
CARDINALS = {
    "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9,
    "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15, "sixteen": 16,
    "seventeen": 17, "eighteen": 18, "nineteen": 19, "twenty": 20,
}
ROLE_NAMES = {"base": "base (reference) part", "assembly": "assembly part", "tooling": "tooling", "product": "product"}

_ORD = "|".join(sorted(ORDINALS, key=len, reverse=True))
_CARD = "|".join(sorted(CARDINALS, key=len, reverse=True))
_STEPWORD = r"(?:step|operation|process\s+step|stage|task)"

# Text that is a query or an update rather than a question: never interpreted (and never run).
_INJECTION = re.compile(
    r"[{}]|<https?:|\b(?:drop|clear)\s+(?:silent\s+)?all\b|\b(?:drop|clear|load|create|insert|delete|copy|move|add)\s+(?:silent\s+)?(?:graph|data|default|named|where|\{)"
    r"|\bselect\s+(?:\*|\?|distinct|reduced)|\b(?:prefix|base)\s+\w*:?\s*<|\bunion\s*\{|\bfilter\s*\(|\?\w+\s+\?\w+|\bservice\s*<",
    re.IGNORECASE,
)


@dataclass
class StepRef:
    """How the question names a step; `relation` moves from it ("next", "previous")."""

    kind: str  # index | last | code | name | penultimate
    value: Any = None
    text: str = ""
    relation: Optional[str] = None  # None | next | previous | after_all | before_all (transitive)

    def to_dict(self) -> dict[str, Any]:
        d = {"kind": self.kind, "value": self.value, "text": self.text}
        if self.relation:
            d["relation"] = self.relation
        return d


@dataclass
class Parsed:
    question: str
    intent: str  # step parts tools role process count duration total_time requires products_requiring which_step
    #              quantity part_role | refusals: rejected unsupported ambiguous unknown
    #              | attribute (resolved by the engine: a step's name, or unsupported) | extreme_time
    product: Optional[str] = None  # a catalog product ID
    unknown_product: Optional[str] = None  # as the question writes it ("connector cm99")
    product_words: Optional[str] = None  # the kind that named the product when its ID is not written ("the hinge")
    step: Optional[StepRef] = None
    role: Optional[str] = None
    feature: Optional[str] = None
    kind_filter: Optional[str] = None  # "which valves need ...": the family asked about
    excluded: Optional[str] = None  # "used on anything other than the frame feeder": a product left out of the answer
    left_out: Optional[str] = None  # "which tools besides the torque driver": a tool, part or step left out (engine._leave_out)
    skip_steps: set[int] = field(default_factory=set)  # the steps a left-out phrase names, left out of a product's lists
    counted: Optional[str] = None  # what a count question counts: steps | tools | parts
    span: Optional[tuple[str, int]] = None  # "the first three steps": ("first", 3), for the process intent
    without_tooling: bool = False  # "the parts, not the inspection tooling": tooling parts left out of a parts list
    components: bool = False  # "which parts are assembled in cm2": a product's parts list without its tooling parts
    whole: bool = False  # the parts or tools of the whole product, whatever words the question holds (engine._whole_product)
    text: str = ""  # the normalised question, lower case, for resolving operation words against a product's steps
    message: str = ""  # the whole message, lower case, when the question was read out of a longer one (focus.py)
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"intent": self.intent}
        for key in ("product", "unknown_product", "role", "feature", "kind_filter"):
            if getattr(self, key):
                d[key] = getattr(self, key)
        if self.step:
            d["step"] = self.step.to_dict()
        return d


@dataclass
class Catalog:
    """What the parser may know: product IDs (exact spelling) and their kinds."""

    products: dict[str, str]  # id -> kind
    names: Optional[frozenset[str]] = None  # every operation, part and tool name of the knowledge base (canonical)
    words: frozenset[str] = frozenset()  # every word of its names and descriptions
    _lower: dict[str, str] = field(default_factory=dict)
    _prefixes: set[str] = field(default_factory=set)
    _kinds: set[str] = field(default_factory=set)
    _vocabulary: Optional[frozenset[str]] = None

    def __post_init__(self) -> None:
        self._lower = {pid.lower(): pid for pid in self.products}
        self._prefixes = {m.group(1) for pid in self._lower if (m := re.match(r"([a-z]+)\d", pid))}
        self._kinds = {k.lower() for k in self.products.values() if k}

    def find(self, token: str) -> Optional[str]:
        return self._lower.get(token.lower())

    def looks_like_product(self, token: str) -> bool:
        m = re.match(r"([a-z]+)\d+[a-z0-9-]*$", token.lower())
        return bool(m and m.group(1) in self._prefixes)

    @property
    def kinds(self) -> set[str]:
        return self._kinds

    def vocabulary(self) -> frozenset[str]:
        """The knowledge base's own words: of its names, kinds and product IDs (a typo is corrected to one of these)."""
        if self._vocabulary is None:
            words = {w for n in (self.names or ()) for w in n.split()} | set(self.words)
            self._vocabulary = frozenset(words | {w for k in self._kinds for w in k.split()} | set(self._lower))
        return self._vocabulary

    def in_names(self, word: str, low: str) -> bool:
        """Whether the word stands in the question inside one of the knowledge base's names ("the torque wrench")."""
        if not self.names:
            return False
        text = f" {canon(low)} "
        w = word.lower()
        return any(w in n.split() and f" {n} " in text for n in self.names)

    def _in_a_name(self, phrase: str) -> bool:
        return any(f" {phrase} " in f" {n} " for n in self.names or ())

    def names_part_before(self, kind: str, before: str) -> bool:
        """Whether the word before a kind word makes a name of the knowledge base with it ("the flight controller")."""
        m = re.search(r"([a-z][\w-]*)\s+$", before)
        if not m or self.names is None or m.group(1) in grammar.generic():
            return False
        return self._in_a_name(f"{m.group(1)} {kind}".replace("-", " "))

    def names_part(self, kind: str, rest: str) -> bool:
        """Whether a kind word and the word after it name a part, not the product ("the hinge cup").

        With the knowledge base's names: when the two words stand in one of its names. Without: when
        the next word is not a grammar word.
        """
        m = re.match(r"\s+([a-z][\w-]*)", rest)
        if not m or m.group(1) in grammar.generic():
            return False
        if self.names is None:
            return True
        phrase = f"{kind} {m.group(1)}".replace("-", " ")
        return self._in_a_name(phrase) or (phrase.endswith("s") and self._in_a_name(phrase[:-1]))


_TENS = {"twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60, "seventy": 70, "eighty": 80, "ninety": 90}
_SPOKEN = re.compile(r"(" + "|".join(_TENS) + r")(?:[\s-]+(" + "|".join(k for k, n in CARDINALS.items() if n < 10) + r"))?|("
                     + "|".join(sorted((k for k, n in CARDINALS.items() if n < 20), key=len, reverse=True)) + r")")


def _spoken_numbers(low: str, catalog: "Catalog") -> str:
    """A number said in words where it names a step or a product ("op ninety", "cm nineteen"): in digits."""
    def value(m: re.Match) -> int:
        return _TENS[m.group(1)] + (CARDINALS[m.group(2)] if m.group(2) else 0) if m.group(1) else CARDINALS[m.group(3)]

    def spoken(m: re.Match) -> str:
        n = _SPOKEN.fullmatch(m.group(2))
        if n is None:
            return m.group(0)
        if m.group(1) in ("step", "stage", "task") or (m.group(1) in ("op", "operation") and value(n) >= 10):
            return f"{m.group(1)} {value(n)}"  # ("operation one" stays the first operation, not op code 1)
        pid = f"{m.group(1)}{value(n)}"
        return pid if catalog.find(pid) else m.group(0)

    low = re.sub(r"\b([a-z]{1,9})\s+(?:number|no\.?|nr\.?|#)\s*(" + _SPOKEN.pattern + r")\b",
                 lambda m: f"{m.group(1)} {value(_SPOKEN.fullmatch(m.group(2)))}", low)  # "connector number two": connector 2
    return re.sub(r"\b([a-z]{1,9})\s+(" + _SPOKEN.pattern + r")\b", spoken, low)


def _split_ids(low: str, catalog: "Catalog") -> str:
    """A product ID written with a hyphen or a space in it ("CM-19", "cm 13"): as the catalog has it (cm19)."""
    def joined(m: re.Match) -> str:
        pid = f"{m.group(1)}{m.group(2)}"
        return pid if catalog.find(pid) and not catalog.find(m.group(0)) else m.group(0)

    return re.sub(r"(?<![\w-])([a-z]{1,5})(?:-|\s)(\d{1,4}[a-z]?)(?![\w-])", joined, low)


def normalise(question: str) -> str:
    q = question.replace("\u2019", "'").replace("\u2018", "'").replace("\u201c", '"').replace("\u201d", '"')
    q = q.replace("\u2013", "-").replace("\u2014", "-")
    q = re.sub(r"(?<![\w'])['\"]([^'\"]{2,80}?)['\"](?![\w'])", r"\1", q)  # "the operation 'Close cartridge'": the name, unquoted
    return re.sub(r"\s+", " ", q).strip()


def message(question: str, catalog: Catalog) -> str:
    """The whole message in the words the parser reads: normalised, lower case, spoken numbers and IDs as plants
    write them joined ("cm nineteen", "op ninety", "CM-19", "cm 13")."""
    return _split_ids(_spoken_numbers(normalise(question).lower(), catalog), catalog)


def parse(question: str, catalog: Catalog) -> Parsed:
    q = normalise(question)
    ql = message(question, catalog)
    asked = spelling.correct(focus.focus(ql, catalog.names or ()), catalog.vocabulary())
    asked = focus.claim(asked) or asked  # "so the seal goes in before the blade, right?"
    asked, excluded, left_out = _besides(asked.rstrip(" ?.!"), catalog)  # before the rewrites, which drop a lead phrase
    low = grammar.rewrite(asked).rstrip(" ?.!,")
    if excluded is None and left_out is None and low != asked.rstrip(" ?.!,"):
        low, excluded, left_out = _besides(low, catalog)  # "got the arbor press already, what other tools": a rewrite's "besides"
    # "cm2 part numbers, not the inspection tooling", "(leave out the check tooling)": parts without tooling parts
    without = _WITHOUT_TOOLING.search(ql)  # in a clarification too ("cm2 part numbers? not the inspection tooling")
    low = _WITHOUT_TOOLING.sub(" ", low).strip(" ,;-") if without else low
    # "which parts are assembled in cm2", "just the components": what the product is built of, not its fixtures
    components = bool(_COMPONENTS.search(ql) and not re.search(r"\b(?:tooling|fixtures?|jigs?|plates?|every\s+part\s+number)\b"
                                                                r"|\bpart\s+numbers?\s+(?:go|goes)\s+into\b", ql))
    low = _claim_as_question(low)  # "is it correct that a torque wrench is used on cgs3": "is a torque wrench used on cgs3"
    if not low:
        return Parsed(question, "unknown", notes=["empty question"])
    if _INJECTION.search(q):
        return Parsed(question, "rejected", notes=["the text looks like a SPARQL query or update, not a question"])

    parsed = Parsed(question, "unknown", text=low, message=ql, without_tooling=bool(without), components=components, excluded=excluded, left_out=left_out)
    if asked != ql:
        parsed.notes.append(f"read as: {low}")
    _find_product(low, catalog, parsed)
    if not (parsed.product or parsed.unknown_product or excluded):
        _find_product(ql.rstrip(" ?.!"), catalog, parsed)  # named in the context, or in words a rewrite took
    if (not (parsed.product or parsed.unknown_product or excluded) and len(catalog.products) == 1
            and (_WHICH_STEP.search(low) or not re.search(r"\b(?:products?|which\s+(?:ones?|models?|assemblies|builds))\b", low))):
        # "which op number is the one where the o-ring goes onto the stem": a step of the one product there is
        parsed.product = next(iter(catalog.products))
        parsed.notes.append(f"the knowledge base holds one product, {parsed.product}: the step is one of its steps")
    asked = grammar.unsupported(low)
    if (unit := _IN_UNIT.search(low)) and not _DURATION.search(low):
        # "what tension should the cable be set to, in newtons": a physical value (refusals._stated_value), whatever noun it has
        parsed.intent, parsed.feature = "unsupported", next(k for k, u in _UNITS.items() if re.fullmatch(u, unit.group(1)))
        return parsed
    if asked and asked.startswith("how many") and PART_NUMBER.search(low):
        asked = None  # "p3423 ... how many per unit": the quantity of a part, not a throughput
    # "torque driver" is a tool, not a torque value; "what torque setting is specified for the torque driver" asks the value
    setting = asked and re.search(rf"\b{re.escape(asked)}\s+(?:setting|value|spec|specification|level|limit|range|rating)\b", low)
    if asked and (setting or not catalog.in_names(asked, low)) and not any(asked in k.split() for k in catalog.kinds):
        # "torque wrench" is a tool, not a torque value; "which speaker steps" asks about the speaker
        parsed.intent = "unsupported"
        parsed.feature = asked
        return parsed
    named = {catalog.find(t.rstrip(".,;:")) for t in re.findall(r"[a-z0-9][a-z0-9._/-]*", low)} - {None}
    if len(named) <= 1 and order.asks_check(low):
        parsed.intent = "order_check"  # "is step 3 done before step 5", "does op 60 wait for op 40" (sequence.py)
        return parsed
    if len(named) <= 1 and (end := order.asks_end(low)):
        parsed.intent, parsed.feature = "end_check", end  # "is it correct that calibration is the last thing done"
        return parsed
    summed = (_SUMMED.search(low) and not re.search(r"\b(?:all|every|each|whole|entire|overall|full|complete)\b", low)
              and (not _TOTAL.search(low) or re.search(r"\s(?:and|plus|\+)\s", low))  # "add up the seat O-ring and the stem O-ring steps"
              and (_DURATION.search(low) or re.search(r"\b(?:seconds|minutes|times)\b", low)))
    if summed or (THE_TWO.search(low) and _TOGETHER.search(low) and (_DURATION.search(low) or re.search(r"\b(?:seconds|minutes|time|take)\b", low))):
        parsed.intent = "summed_time"  # "pre-tightening plus torquing the bonnet, both times summed" (times.py)
        return parsed
    if re.search(r"\b(?:what|which)\s+tools?\b.*\band\s+how\s+long\b|\bhow\s+long\b.*\band\s+(?:what|which)\s+tools?\b", low):
        parsed.intent = "step"  # "what tool is that and how long does it take": the step, described with both
        return parsed
    clash = _clash(low) or ("the question names two products" if len(named) > 1 else None)
    if clash:
        parsed.intent = "ambiguous"
        parsed.notes.append(clash)
        return parsed
    if m := re.search(r"\bseveral steps (\d+) to (\d+)\b", low):
        parsed.intent = "several_steps"  # "which tools are needed across ops 80 to 110": a range, not the product
        parsed.feature = f"steps {m.group(1)} to {m.group(2)}"
        return parsed
    m = re.search(rf"\b(first|last|final)\s+({_CARD}|\d+)\s+(?:process\s+|assembly\s+)?(?:steps|operations|tasks|stages|ops)\b", low)
    if m and (_COUNT.search(low) or _DURATION.search(low)):
        parsed.intent = "several_steps"  # "how long do the first two steps take": not one step, not the total
        parsed.feature = m.group(0)
        return parsed
    if m:
        n = CARDINALS.get(m.group(2)) or int(m.group(2))
        parsed.intent = "process"  # "the first two steps of tb8": that part of the process
        parsed.span = ("first" if m.group(1) == "first" else "last", n)
        return parsed
    parsed.step = _step_ref(_without_product(low, parsed, catalog))
    if parsed.step is not None and parsed.step.kind in ("last", "index") and not parsed.step.relation and (
        m := re.search(rf"\b{re.escape(parsed.step.text)}\s+([a-z][\w-]*)", low)
    ) and re.fullmatch(r"(?:final|last|first|initial|closing|opening|starting|ending|finishing)", parsed.step.text) and (
        m.group(1) not in grammar.generic() and not re.fullmatch(r"(?:steps?|ops?|operations?|tasks?|stages?|jobs?|one|ones|thing|things|work|action|station|process|routing|activity|activities|item|position)", m.group(1))
    ):
        parsed.step = None  # "its final torque", "the first coat": an adjective of another noun, not the end of the process
    # An operation named in words ("after the pin part installation") must not steer the
    # intent: its words ("part") say nothing about what is asked.
    if parsed.step is not None and parsed.step.kind == "name":
        low = low.replace(parsed.step.text, " ")
    # "every part number, base parts and the screw tooling included": a parts list, no question about roles
    parsed.role = _role(_ROLES_INCLUDED.sub(" ", low))

    counted = _counted(low)
    if _CATALOG.search(low) and not parsed.product and not PART_NUMBER.search(low):
        parsed.intent = "catalog"  # "how many products are there", "which products do you know"
    elif _PRODUCTS_LIST.search(low) or _kind_list(low, catalog, parsed) or (
        not parsed.product and not parsed.unknown_product and (_WHERE.search(low) or _WHAT_USES.search(low))
    ):
        parsed.intent = "products_requiring"
        parsed.feature = _feature_after_verb(low, parsed, catalog)
    elif _YESNO.match(low) and parsed.role == "base" and parsed.step is None and PART_NUMBER.search(low):
        parsed.intent = "role"  # "is p6531 the base part of CRB8": the product's base parts, yes or no first
    elif _YESNO.match(low) and parsed.role and parsed.step is not None and (who := _role_subject(low, parsed, catalog)):
        parsed.intent = "part_role"  # "is p2540 the base part of step 1": the role the document gives it
        parsed.feature = who
    elif _YESNO.match(low) and (feat := _yesno_feature(low, parsed, catalog)) and grammar.has("slots", "meta", feat):
        parsed.intent = "unknown"  # "does hg3 have times": about the document, not a feature of its steps
    elif _YESNO.match(low) and (feat := _yesno_feature(low, parsed, catalog)):
        parsed.intent = "requires"
        parsed.feature = feat
        if parsed.step is None and (subject := _yesno_subject(low, parsed, catalog)):
            # "does the installation of the gasket on wp6 use a nut runner": that step, not the whole product.
            parsed.step = StepRef("name", subject, subject)
    elif not counted and (m := _QUANTITY.search(low)) and (
            parsed.step is not None or parsed.product
            # "how many hanging lugs": no product named, but a part name the engine may find it by (engine._names_owner)
            or (not parsed.unknown_product and focus.named_things(_clean_feature(m.group(1) or m.group(2)) or "", catalog.names or ()))):
        parsed.intent = "quantity"
        parsed.feature = _clean_feature(m.group(1) or m.group(2))
    elif _extreme(parsed, parsed.text):
        parsed.intent = "extreme_time"  # "which step takes longest", "the shortest step"
        parsed.step = None
        parsed.feature = "longest" if grammar.has("slots", "longest", parsed.text) else "shortest"
    elif counted and (parsed.step is None or not parsed.step.relation):
        parsed.intent = "count"  # of a whole product, or of one step ("how many parts go into step 5")
        parsed.counted = counted
    elif _COUNT.search(low) and parsed.step is not None and parsed.step.relation:
        parsed.intent = "count"
        parsed.counted = "steps"
    elif _COUNT.search(low):
        parsed.intent = "count"
        parsed.counted = "steps"
    elif parsed.step is None and (parsed.product or PART_NUMBER.search(low)) and (_WHICH_STEP.search(low) or _WHERE.search(low)):
        # Without a product, a part number names it when only one product uses that part (the engine checks).
        parsed.intent = "which_step"
        parsed.feature = _which_step_feature(low, parsed, catalog)
    elif parsed.step is None and (_TOTAL.search(low) or _DURATION.search(low)) and (where := _STEP_WHERE.search(_without_product(low, parsed, catalog))):
        # "cycle time of the step where the force sensor gets bonded": that step's time, never the product's total
        parsed.intent = "duration"  # the engine finds the step by its words, or refuses (engine._named_step)
        parsed.notes.append(f"the time of the step named \"{where.group(1).strip()}\"")
    elif parsed.step is None and (_TOTAL.search(low) or (grammar.has("intents", "total", low) and _DURATION.search(low))):
        parsed.intent = "total_time"
    elif _TOTAL.search(low) or (_DURATION.search(low) and parsed.step is None):
        # No step named yet: the engine looks for one in the operation's own words
        # ("how long does the pressure test take") before it falls back to the total.
        parsed.intent = "total_time" if parsed.step is None else "duration"
        if parsed.step is None and not _TOTAL.search(low):
            parsed.intent = "duration"
            parsed.notes.append("step to be found by its operation's words")
    elif _DURATION.search(low) and parsed.step is not None:
        parsed.intent = "duration"
    elif (m := _PART_ROLE.search(low)) and parsed.step is not None:
        parsed.intent = "part_role"
        parsed.feature = _clean_feature(m.group(1)) or m.group(1).strip()
    elif parsed.role == "tooling" and parsed.step is None and parsed.product:
        parsed.intent = "tools"  # "what tooling does vp3 require": every tool and fixture of the product
    elif parsed.role == "assembly" and parsed.step is None and re.search(r"\b(?:which|what)\s+(?:parts|components)\b", low):
        parsed.intent = "parts"  # "which components get fitted on bsv3": the product's parts, not one step's
    elif parsed.role and (parsed.step is not None or parsed.product):
        parsed.intent = "role"
    elif (parsed.step is None and not _TOOL_WORD.search(low) and not _PART_WORD.search(low)
          and re.search(r"\bwhat\s+(?:do|does|will|would)\s+(?:i|you|we|they|an?\s+operator)\s+(?:need|have\s+to\s+(?:put|have|lay\s+out|get\s+ready))\b"
                        r"|\bwhat\s+(?:is|are)\s+(?:needed|required)\b", low)
          and re.search(r"\b(?:put\s+together|assemble|assembling|build|building|make|making|on\s+the\s+bench|at\s+the\s+(?:bench|station))\b", low)):
        parsed.intent = "needs"  # "what do I need on the bench to put together an ECC3": its tools and parts
    elif _PARTS.search(low) and not (_TOOL_WORD.search(low) and not _PART_WORD.search(low)):
        parsed.intent = "parts"
    elif _TOOLS.search(low):
        parsed.intent = "tools"
    elif parsed.step is not None:
        parsed.intent = "step"
    elif parsed.product and re.search(r"\b(?:next|after|follows?|following|before|previous|preceding|precedes?|predecessors?|prerequisites?|successors?)\b", low):
        parsed.intent = "step"
        parsed.notes.append("a step to start from is missing")
    elif parsed.product and grammar.has("intents", "describe_step", low) and not _PROCESS.search(low):
        parsed.intent = "step"  # "what does the pawl fitting involve": the engine finds the step
    elif (_PROCESS.search(low) or (parsed.product and _DESCRIBE.search(low))) and (
            _DESCRIBE.search(low) and not _PROCESS.search(low)
            and (re.search(r"\bthe\s+(?:step|bit|part|stage|operation|op|point)\s+where\b.*\bcalled\b", low)
                 # "what is the (HRK3) step where the clip is pushed in": that step, never the whole process
                 or re.match(r"(?:what|which)\s+(?:is|was)\s+the\s+(?:[\w-]+\s+)?(?:step|bit|stage|operation|op|job)\s+where\b", low))):
        parsed.intent = "locate"  # "what is the step where the handle goes under water called": that step, not the process
    elif _PROCESS.search(low) or (parsed.product and _DESCRIBE.search(low)):
        parsed.intent = "process"
        if not _PROCESS.search(low) and (asked := _asks_other_attribute(low)):
            # "What is the gear ratio of gx9" is not about its process; "describe the window glass
            # fitting of dm2" is about one step. The engine decides against the product's steps.
            parsed.intent = "attribute"
            parsed.feature = asked
    elif parsed.product and grammar.has("intents", "describe", low):
        parsed.intent = "step"  # "what happens during the relief valve installation": the engine finds the step
    if parsed.intent == "step" and (asked := _asks_other_noun(low)) and not any(asked in k.split() for k in catalog.kinds):
        parsed.intent = "unsupported"  # "which station does step 2 run on": not a question about the step itself
        parsed.feature = asked
    if (parsed.intent == "unknown" and parsed.product and parsed.step is None and _only_total(_without_product(low, parsed, catalog))
            and not re.search(r"\?\s*\w", ql)):  # ("ppf2 total? n how long's the flow test" asks more than the total)
        parsed.intent = "total_time"  # "bw207 total, all steps added up", "if I sum every step of gth6, what total do I get"
    if (parsed.intent == "unknown" and not (parsed.product or parsed.unknown_product) and _asks_where_used(low, ql, catalog)
            and not re.match(r"(?:which|what)\s+(?:step|operation|op|stage)\b(?!s)", low)
            and not re.search(r"\b(?:before|after|already|first|next|wait|waits)\b", low)):  # "before I can put the spindle in, what ...": no products  # "which step fixes the bracket ...": a step, not products
        parsed.intent = "products_requiring"  # the engine takes the one part or tool the question names
        parsed.notes.append("read as: which products use the part or tool the question names")
    if (parsed.intent == "products_requiring" and not parsed.product and order.words_pattern().search(low)
            and not re.search(r"\bproducts?\b", low)):
        parsed.intent = "unknown"  # "before I can put the winder spindle in, what has to be done already": a step's order, on no product named
    return parsed


# A question that says nothing but "in total" of a product: the rewrites leave "in total" of "all steps added up"
_TOTAL_ONLY = re.compile(r"\b(?:in\s+)?total\b")
_TOTAL_FILLER = frozenset("what which is it that do does i we you get give me of the a an for all every steps step ops op "
                          "operations times time up please so then".split())


def _only_total(rest: str) -> bool:
    """Whether the question without its product holds a total and nothing else ("in total of, what total do i get")."""
    return bool(_TOTAL_ONLY.search(rest)) and not set(re.findall(r"[a-z0-9]+", _TOTAL_ONLY.sub(" ", rest))) - _TOTAL_FILLER


# "the cycle time of the step where the force sensor gets bonded": a step named by what happens in it
_STEP_WHERE = re.compile(r"\b(?:step|operation|op|bit|stage|job|part|test|check)\s+(?:where|in\s+which|during\s+which|when)\s+(.+?)\s*(?:[,;?:]|-\s|$)")


# Where a part or tool is used, in the words the grammar has no entry for: "where-used for p9103", "P6061 goes
# into which assys", "which of our movements need the oiler", "hex key products", "what is the thread tape used on"
_WHERE_USED = re.compile(
    r"\bwhere[- ]?used\b|\bwhere\s+(?:all|else)\b|\bused\s+where\b|\bwhere\b.*\b(?:used|needed|required|consumed|fitted|goes|go)\b"
    r"|\b(?:used|needed|required|fitted)\s+(?:on|in|for|by)\s*(?:what|which)?\s*$|\bgo(?:es)?\s+into\s*(?:what|which)?\s*$|\bproducts?\s*$"
    r"|\b(?:every|each|all|any)\s+(?:the\s+)?products?\s+(?:in|on|for|with|where|that|which|using)\b"
    r"|\bproducts?\s+(?:containing|that\s+contains?)\b")
_WHICH_NOUN = re.compile(r"\b(?:which|what)\s+(?:of\s+(?:our|the|these|those)\s+|of\s+)?(?:[a-z-]+\s+)?(product's|products?|ones|[a-z-]{3,}s)\b")
_NOT_PRODUCTS = frozenset({"steps", "ops", "operations", "stages", "tasks", "jobs", "tools", "parts", "components", "times",
                           "seconds", "minutes", "things", "items", "numbers", "pieces", "bits", "materials", "consumables",
                           "fixtures", "sizes", "values", "settings", "does", "goes", "is", "was", "this", "has", "gets"})
_NOT_WHERE_USED = re.compile(r"\bhow\s+(?:many|much|long|often)\b|\bwhen\b|\b(?:step|op|operation|stage)\s*(?:number|no\.?|#|\d|$)"
                             r"|\bwhat\s+(?:is|are)\s+(?:it|they|this|that)\b|\btime\b|\bseconds?\b")


# A value asked in its unit, and the stated_values entry of that unit
_UNITS = {"force": r"newtons?|kn", "torque": r"n\s*[-·.]?\s*m|nm|newton[\s-]?met(?:er|re)s?", "pressure": r"bar|psi|kpa|mpa",
          "distance": r"mm|millimet(?:er|re)s?", "temperature": r"degrees?(?:\s+c(?:elsius)?)?|°\s*c|celsius", "voltage": r"volts?|kv",
          "mass": r"grams?|kg|kilograms?", "volume": r"ml|millilit(?:er|re)s?|lit(?:er|re)s?|cc"}
_IN_UNIT = re.compile(r"\b(?:in|as|how\s+many)\s+(" + "|".join(_UNITS.values()) + r")(?![\w-])")


def _asks_where_used(low: str, message: str, catalog: Catalog) -> bool:
    """Whether a question the grammar did not read asks which products use the part or tool it (or the message
    around it: "where is the O-ring tool needed - which product?") names."""
    if _NOT_WHERE_USED.search(low) or not (focus.named_things(low, catalog.names or ())
                                           or focus.named_things(message, catalog.names or ())):
        return False
    if _WHERE_USED.search(low):
        return True
    for m in _WHICH_NOUN.finditer(low):
        noun = m.group(1)
        if noun in _NOT_PRODUCTS:
            continue
        kind_word = any(noun.rstrip("s") in k.split() for k in catalog.kinds)
        # a product family the knowledge base has no word for, or any plural doing the using ("which of our
        # movements need the oiler")
        if (kind_word or noun in ("product's", "product", "products", "ones") or noun.rstrip("s") not in catalog.vocabulary()
                or re.match(rf"\s+(?:{_VERBS}|call\s+for|take|list)\b", low[m.end():])):
            return True
    return False


_CLAIMED = re.compile(r"^(?:please\s+)?(?:(?:can|could|would)\s+(?:you|u)\s+(?:please\s+)?)?(?:confirm|verify|check)\s+(?:that\s+)?"
                      r"|^is\s+it\s+(?:correct|true|right|the\s+case|so)\s+that\s+|^am\s+i\s+right\s+that\s+")
_CLAIM_BE = re.compile(r"((?:the\s+|a\s+|an\s+)?(?:[\w/-]+\s+){0,5}?)(is|are)\s+((?:[a-z]+ed|[a-z]+en|used|put|set|fit|done)\b.*)$")
_CLAIM_VERB = re.compile(r"((?:the\s+|a\s+|an\s+)?(?:[\w/-]+\s+){0,5}?)(uses|needs|requires|calls\s+for|takes|contains|includes)\s+(.+)$")
_BASE_FORM = {"uses": "use", "needs": "need", "requires": "require", "takes": "take", "contains": "contain", "includes": "include"}


def _claim_as_question(low: str) -> str:
    """A statement to confirm that is neither about the order of two steps nor about the ends of the process
    (sequence.py reads those) as the yes/no question it stands for: "is it correct that a torque wrench is used
    somewhere on cgs3" as "is a torque wrench used somewhere on cgs3", "confirm that cgs3 needs a hex key" as
    "does cgs3 need a hex key"."""
    m = _CLAIMED.match(low)
    said = low[m.end():] if m else ""
    if re.match(r"(?:which|what|how|when|where|who)\b", said):
        return said  # "please confirm which gauge is used ...": the question itself
    if m and (w := re.match(r"(?:whether|if)\s+", said)) and low.startswith(("confirm", "please", "can", "could", "would", "verify", "check")):
        said = said[w.end():]  # "confirm whether a torque driver is needed anywhere in idc9": the claim itself
    if q := re.match(r"(?:every|all|each)\s+(?:the\s+)?(steps?|operations?|ops?)\b|the\s+(?:quantity|number|count)\s+of\b", said):
        return ("which " + q.group(1) if q.group(1) else "how many") + said[q.end():]  # "confirm every operation that ..."
    if not said or re.match(r"(?:whether|if|is|are|does|do|can|must)\b", said) \
            or order.check_word(said) or grammar.cue("end_check").search(said):
        return low
    if be := _CLAIM_BE.match(said):
        return f"{be.group(2)} {be.group(1)}{be.group(3)}"
    if verb := _CLAIM_VERB.match(said):
        v = " ".join(_BASE_FORM.get(w, w) for w in verb.group(2).split()).replace("calls for", "call for")
        return f"does {verb.group(1)}{v} {verb.group(3)}"
    return low


def _asks_other_attribute(low: str) -> Optional[str]:
    m = re.match(r"^(?:what\s+is|what's|what\s+are|describe|tell\s+me\s+about|explain|show)\s+(?:me\s+)?(?:the\s+)?"
                 r"((?:[\w-]+\s+){0,2}?[\w-]+)\s+(?:of|for|in)\b", low)
    # "what is the pull test load on dkc6": a noun phrase of plain words, then the product
    m = m or re.match(r"^(?:what\s+is|what\s+are)\s+the\s+((?:(?!(?:and|or|it|this|that|step|called|for|on|at|in|of)\b)[a-z-]+\s+){1,3}"
                      r"(?!(?:and|or|it|this|that|step|called)\b)[a-z-]+)\s+(?:on|at|in|of)\s+(?:the\s+)?[a-z]+-?\d[\w-]*\b", low)
    if not m:
        return None
    if PART_NUMBER.fullmatch(m.group(1)) or re.fullmatch(rf"{PART_NUMBER.pattern}\s+(?:used|needed|meant|there)", m.group(1)):
        return None  # "what is p209 for at prv1", "what is p17 used for in cm1": the part, not an attribute
    nouns = set(grammar.tables()["process_nouns"]["words"])
    words = m.group(1).split()
    return None if any(w in nouns for w in words) else m.group(1)


def _asks_other_noun(low: str) -> Optional[str]:
    m = re.match(r"^(?:(?:in|at|on|for|during)\s+)?(?:what|which)\s+([a-z'-]+)(?![\w])", low)  # not "which prv1"
    if not m:
        return None
    word = m.group(1)
    ok = set(grammar.tables()["step_question_words"]["words"])
    # "what you start with", "what we do last": a pronoun is the subject of the ask, no other noun
    return None if word in ok or word in ("you", "we", "i", "they", "one", "he", "she") else word


def _extreme(parsed: Parsed, low: str) -> bool:
    if not (grammar.has("slots", "longest", low) or grammar.has("slots", "shortest", low)):
        return False
    ref = parsed.step
    # "the shortest step" reads as a step named "shortest": that is the question, not a step.
    return ref is None or (ref.kind == "name" and (grammar.has("slots", "longest", ref.text) or grammar.has("slots", "shortest", ref.text)))


def _counted(low: str) -> Optional[str]:
    """What "how many ..." counts, when it counts tools or part numbers of a whole product."""
    m = re.search(r"\b(?:how\s+many|number\s+of|count\s+of)\s+(?:different\s+|distinct\s+|unique\s+|kinds\s+of\s+|types\s+of\s+)?"
                  r"(?:(?:pieces|items|kinds|types|sorts)\s+of\s+)?"
                  r"(tools?|tooling|equipment|instruments?|part\s+numbers?|parts|components|part\s+types|items"
                  r"|part(?=\s*$|\s+(?:does|do|is|are|in|on|for|of|has|have|go|goes|used)\b))\b", low)
    if not m:
        return None
    return "tools" if m.group(1).startswith(("tool", "equip", "instr")) else "parts"


def _clash(low: str) -> Optional[str]:
    """Two questions in one ("how many steps and how long"): answering one would not answer what was asked."""
    if re.search(r"\bhow\s+many\b", low) and re.search(r"\bhow\s+long\b|\bhow\s+much\s+time\b|\bduration\b", low):
        return "the question asks both how many and how long"
    if re.search(r"\bfirst\b.*\b(?:and|or)\b.*\blast\b|\blast\b.*\b(?:and|or)\b.*\bfirst\b", low):
        return "the question asks both for the first and the last step"
    if re.search(r"\b(?:first|last|final)\s+(?:one|step|operation|task|stage)?\s*(?:that|which|where|with|using)\b", low):
        return "the question asks for the first or last step that meets a condition"
    if re.search(rf"\b(?:{_CARD}|\d+)\s+(?:steps?|operations?|tasks?|ops?)\s+(?:after|before|later|earlier|on|back|ahead)\b", low):
        return "the question counts steps away from another step"  # "two steps after op 10"
    if _YESNO.match(low) and not re.match(r"(?:is|are)\s+there\b", low) and re.search(r"\b(?:before|after|prior\s+to|earlier\s+than|later\s+than|ahead\s+of)\b", low):
        return "the question asks whether one step comes before another"  # "is the impeller pressed before the gasket"
    if re.search(r"\b(?:before\s+and\s+after|after\s+and\s+before)\b", low):
        return "the question asks both for the steps before and after"
    # Two steps by number ("step 1 operation 05" is one step, by its number and its code).
    steps = {int(n) for n in re.findall(r"\b(?:step|task|stage)\s*(?:no\.?\s*|number\s+|#\s*)?(\d+)\b(?!\s*(?:s\b|sec|seconds|mm|%))", low)}
    codes = {int(n) for n in re.findall(r"\b(?:operation|op)\s*(?:no\.?\s*|number\s+|#\s*)?(\d+)\b(?!\s*(?:s\b|sec|seconds|mm|%))", low)}
    if len(steps) > 1 or len(codes) > 1:
        return "the question names two steps"  # "can step 4 be done before step 2", "what comes between op 20 and op 50"
    return None


# ---------------------------------------------------------------------------- products


_BESIDES = re.compile(r"\s*,?\s*\b(?:other\s+than|besides|apart\s+from|aside\s+from|except(?:\s+for)?|in\s+addition\s+to|beyond|"
                      r"(?:if\s+(?:you|we|i)\s+)?(?:not\s+counting|leaving\s+out|leave\s+out|excluding|ignoring|ignore|disregarding|without\s+counting|"
                      r"but\s+not|skipping|skip|omitting|omit|minus)|"
                      r"(?:if\s+(?:you|we|i)\s+)?(?:leave|take)(?=\s+\S+(?:\s+\S+){0,5}\s+out\b))\s+")
_BESIDES_END = re.compile(r"\s*(?:[,?;:]|\s-\s|\b(?:that|which|what|how|where|who|do|does|is|are|use|uses|using|need|needs|require|requires|also)\b|$)")
_ELSEWHERE = re.compile(r"\b(?:(?:on|in|for|by)\s+)?(?:anything|anywhere|something|any\s+(?:other\s+)?(?:products?|units?|builds?|assembl(?:y|ies))|"
                        r"other\s+products?|elsewhere)(?:\s+else)?\b|\bwhere\s+else\b")


def left_out_items(phrase: str) -> list[str]:
    """"the press and the inspection plate": each thing a left-out phrase names."""
    return [w for w in re.split(r"\s*(?:,|\band\b|\bor\b|\bnor\b|&)\s*(?:the\s+|a\s+|an\s+)?", phrase) if w]


def _besides(low: str, catalog: Catalog) -> tuple[str, Optional[str], Optional[str]]:
    """(the question without its "besides X" phrase, the product X, the tool or part X) for a question that
    leaves something out: "is the rubber mallet used on anything other than the frame feeder", "where else is the
    staple gun used besides the smoker bellows", "which tools besides the torque driver does HGV4 need";
    (low, None, None) when it leaves nothing out."""
    m = _BESIDES.search(low)
    if not m or _WITHOUT_TOOLING.search(low) or re.search(r"\b(?:tooling|fixtures|jigs)\b", low[m.end():]):
        return low, None, None  # "not counting the check tooling" is read by without_tooling
    end = _BESIDES_END.search(low, m.end())
    phrase = low[m.end():end.start() if end else len(low)].strip()
    if not phrase or len(phrase.split()) > 8:
        return low, None, None
    rest = re.sub(r"\s+", " ", low[:m.start()] + " " + low[end.start() if end else len(low):]).strip(" ,")
    probe, other = Parsed("", "unknown"), Parsed("", "unknown")
    _find_product(phrase, catalog, probe)
    _find_product(rest, catalog, other)
    if probe.product and not other.product:
        # what is left asks across products: "used on anything" is "used on any product"
        rest = _ELSEWHERE.sub(lambda w: "where" if w.group(0).startswith("where") else "on any product", rest, count=1)
        return rest, probe.product, None
    item = re.sub(r"^(?:the|a|an|our|any)\s+|\s+(?:ones?|too|as\s+well|out)$", "", phrase)
    if probe.product or not item or re.search(r"[()]", item) or re.fullmatch(r"(?:it|that|this|them|those|these|one|hands?|our\s+hands)", item):
        return low, None, None  # "apart from that", "besides our hands"
    if re.fullmatch(r"(?:repeats|duplicates|doubles|repeated\s+ones|the\s+same\s+one\s+twice)", item):
        return rest, None, None  # "how many different tools, not counting repeats": each tool once, as a count of tools is
    # A tool, part or step left out: the families that can leave it out do (engine._leave_out), the others refuse
    return re.sub(r"\bwhat\s+else\b", "what", rest), None, item  # "what else do I need besides the mallet"


def _find_product(low: str, catalog: Catalog, parsed: Parsed) -> None:
    tokens = re.findall(r"[a-z0-9][a-z0-9._/-]*", low)
    for tok in tokens:
        tok = tok.rstrip(".,;:")
        pid = catalog.find(tok)
        if pid:
            parsed.product = pid
            return
    kinds = sorted(catalog.kinds | {"connector", "valve", "check valve", "pump", "product", "motor", "gearbox", "assembly", "unit"},
                   key=len, reverse=True)
    kind_re = "|".join(re.escape(k) for k in kinds)
    m = re.search(rf"\b({kind_re})\s+(?:no\.?\s*|number\s+|id\s+)?([a-z][a-z0-9._-]*\d[a-z0-9._-]*|\d[a-z0-9._-]*)\b", low)
    if m and re.fullmatch(r"\d+", m.group(2)):
        # "connector 19": the one product of that kind whose ID ends in the number (cm19)
        owners = [pid for pid, k in catalog.products.items()
                  if k and (k.lower() == m.group(1) or k.lower().endswith(" " + m.group(1)))
                  and re.fullmatch(rf"[a-z]+-?0*{int(m.group(2))}", pid.lower())]
        if len(owners) == 1:
            parsed.product = owners[0]
            parsed.notes.append(f"\"{m.group(0)}\" is read as {owners[0]}")
            return
    if m and not re.fullmatch(r"p\d+", m.group(2)) and not catalog.in_names(m.group(2), low):
        parsed.unknown_product = f"{m.group(1)} {m.group(2)}"
        return
    for tok in tokens:
        if catalog.looks_like_product(tok.rstrip(".,;:")) and not re.fullmatch(r"p\d+", tok) and not catalog.in_names(tok.rstrip(".,;:"), low):
            parsed.unknown_product = tok.rstrip(".,;:")
            return
    # "of prv1", "does xy12 ...": an identifier where a product belongs (not a part number,
    # an operation code or a screw size).
    m = re.search(r"\b(?:of|for|in|does|do|on|about)\s+(?:the\s+)?(?:product\s+)?([a-z]{1,8}-?\d+[a-z0-9-]*)\b", low)
    if m and not re.fullmatch(r"(?:p|op|m|step|no|hole|line)-?\d+[a-z0-9-]*", m.group(1)) and not catalog.in_names(m.group(1), low):
        parsed.unknown_product = m.group(1)
        return
    # "the garden hose reel ghr3": an identifier shaped like a product ID that the catalog does not know
    # (not a part number, an operation code, a screw size or a rating) names a product it does not have.
    for tok in tokens:
        tok = tok.rstrip(".,;:")
        if (re.fullmatch(r"[a-z]{2,5}\d{1,4}[a-z]?", tok) and not re.match(r"(?:p|op|no|nr|id|step|rev|iso|din|ip|m|pn|st)\d", tok)
                and not catalog.in_names(tok, low)):
            parsed.unknown_product = tok
            return
    # "the water pump", "the door latch": a kind that names one product of the catalog names
    # that product (two linear actuators: the question names none of them).
    # "The hinge" names the cabinet hinge the same way. A kind word followed by a word that is not
    # grammar ("the hinge cup") names a part, not the product.
    kinds = longest_first(catalog.kinds - _GENERIC_KINDS)
    # "the rotor hub" for the centrifuge rotor hub, "the window frame" for the display window frame: a run of two
    # or more of the kind's words, before its single words (whose neighbour may make them a part's name)
    # (and the head with words before it: "the hem foot" for the rolled hem presser foot)
    runs = longest_first({r for k in kinds for r in _kind_runs(k)} - set(kinds))
    families = longest_first({w for k in kinds for w in k.split() if len(w) >= 4} - _GENERIC_KINDS - set(kinds))
    for kind, whole in [(k, True) for k in kinds] + [(r, False) for r in runs] + [(f, False) for f in families]:
        if re.search(rf"\b(?:which|what)\s+{re.escape(kind)}\s+(?:steps?|ops?|operations?|tasks?|stages?|tools?|parts?|components?)\b", low):
            owners = _kind_owners(catalog, kind, whole)
            if len(owners) == 1:
                parsed.product, parsed.product_words = owners[0], kind
                parsed.notes.append(f"the product is read from its kind (\"{kind}\": only {owners[0]} is one)")
                return
        # ("dual shaft hinge" names the dual-shaft hinge)
        mentions = re.finditer(rf"(?<![\w-])(?<!\bwhich )(?<!\bwhat )(?<!\bany )(?<!\bevery )(?<!\beach )(?<!\ball )(?<!\bno )"
                               rf"{re.escape(kind).replace(chr(92) + '-', '[- ]')}(?![\w-])", low)
        if any(not catalog.names_part(kind, low[m.end():]) and not catalog.names_part_before(kind, low[:m.start()]) for m in mentions):
            owners = _kind_owners(catalog, kind, whole)
            if len(owners) == 1:
                parsed.product = owners[0]
                parsed.product_words = kind
                parsed.notes.append(f"the product is read from its kind (\"{kind}\": only {owners[0]} is one)")
            return


def head_phrases(words: list[str]) -> set[str]:
    """A kind's head with any of the words before it, in their order ("foot", "hem foot", "rolled hem foot" of a rolled
    hem presser foot)."""
    from itertools import combinations

    return {" ".join([*pick, words[-1]]) for n in range(len(words)) for pick in combinations(words[:-1], n)} if words else set()


def _kind_runs(kind: str) -> set[str]:
    """The phrases of two or more of a kind's words that name it: a run of its words ("rotor hub" of a centrifuge
    rotor hub), or its head with one or two words before it ("hem foot" of a rolled hem presser foot)."""
    words = kind.split()
    runs = {" ".join(words[i:j]) for i in range(len(words)) for j in range(i + 2, len(words) + 1)}
    return runs | {p for p in head_phrases(words) if 2 <= len(p.split()) <= 3}


def _kind_owners(catalog: Catalog, words: str, whole: bool) -> list[str]:
    """The products whose kind is these words (whole) or holds them as a run of its words (or its head with words
    before it)."""
    return [pid for pid, k in catalog.products.items()
            if k and (k.lower() == words if whole else f" {words} " in f" {k.lower()} "
                      or (len(words.split()) > 1 and words in _kind_runs(k.lower())))]


_GENERIC_KINDS = {"product", "assembly", "unit", "part", "module", "system", "item", "component"}


# ---------------------------------------------------------------------------- steps


_REL_NEXT = grammar.cue("next")
_REL_PREV = grammar.cue("previous")
# "which steps depend on step 2" asks for its successors; "what does step 5 depend on", its predecessors.
_DEPENDS = grammar.cue("depends")


def _without_product(low: str, parsed: "Parsed", catalog: "Catalog") -> str:
    """The question without its product mention ("before labelling ts3" names the step "labelling")."""
    if not parsed.product:
        return low
    # A kind word that named the product stays: it may name the step too ("after the wheel is mounted").
    before, after = _kind_around(catalog.products.get(parsed.product, ""))
    return re.sub(rf"(?:\b(?:the\s+)?(?:{before}|product)\s+)?(?<![\w-]){re.escape(parsed.product.lower())}(?![\w-])(?:'s)?{after}", " ", low)


def _kind_around(kind: str) -> tuple[str, str]:
    """Patterns of the kind beside a product ID: the kind or its last words, before it ("the lock cylinder DLC4")
    or after it ("the DLC4 cylinder", "the FRH4 rod holder")."""
    words = kind.split()
    if not words:
        return "product", ""
    # its last words, or any of its three words before its head ("the HLD2 high-lift drum" of a high-lift cable drum)
    heads = head_phrases(words[-4:])
    tails = "|".join(re.escape(t) for t in sorted(heads | {" ".join(words[i:]) for i in range(len(words))}, key=len, reverse=True))
    return tails, rf"(?:\s+(?:{tails})s?\b)?"


_BOTH_REACH = re.compile(
    r"\bdirect(?:ly)?\s*,?\s*(?:and|or|&|\+|as\s+well\s+as)\s+(?:indirect(?:ly)?|not(?:\s+direct(?:ly)?)?|further|through|via|transitive(?:ly)?|otherwise|later|earlier|all\s+the\s+way|down\s+the\s+line|further\s+down)\b"
    r"|\bnot\s+(?:just|only)\s+(?:the\s+)?(?:direct|next|immediate)\b"
    r"|\bdirect\s+(?:ones|predecessors|successors|steps|operations)\s+(?:and|as\s+well\s+as|plus)\s+(?:everything|all|the\s+rest|anything)\b"
    r"|\bnot\s+(?:just|only)\s+(?:the\s+)?(?:last\s+)?(?:step|one|operation|op)s?\s+(?:just|right|directly|immediately|straight)?\s*(?:before|after)\b"
    r"|\bnot\s+(?:just|only)\s+the\s+(?:last|previous|next|nearest|closest)\s+(?:one|step|operation|op)\b"
    r"|\bevery\s+(?:earlier|prior|preceding|later|following|downstream|upstream)\s+(?:operation|step|op|job)s?\b"
    r"|\b(?:also|and|plus|as\s+well\s+as|including)\s+(?:all\s+)?(?:the\s+)?(?:later|earlier|further|indirect|following|preceding|downstream|upstream)\s+(?:ones|steps|operations|ops)\b")


def transitive(rel: Optional[str], low: str) -> Optional[str]:
    """"What must be finished before step 12": everything before it, not only the direct predecessors."""
    both = _BOTH_REACH.search(low)  # "directly or indirectly", "direct and indirect", "not just the direct ones"
    direct = grammar.has("slots", "direct", _BOTH_REACH.sub(" ", low))
    # "which steps come after step 2": plural steps with no "next"/"directly" ask for all of them
    plural = re.search(r"\b(?:which|what|list|all|name)\s+(?:the\s+)?(?:steps|operations|ops|tasks|jobs)\s+(?:all\s+)?(?:come|are|happen|precede|must|have|can(?!\s+(?:start|begin|go|follow|be\s+started))|get)\b", low) \
        and not re.search(r"\b(?:next|previous|following|preceding|follow|follows|depend|depends|wait|waits|feed|feeds|straight|right)\b", low)
    plural = plural or re.search(r"\b(?:which|what)\s+(?:steps|operations|ops|tasks|jobs)\s+all\b", low)  # "which steps all depend on X"
    if rel in ("next", "previous") and (both or plural or grammar.has("slots", "transitive", low)) and not direct:
        return "after_all" if rel == "next" else "before_all"
    return rel


def _step_ref(low: str) -> Optional[StepRef]:
    # "previous step assembly" is a part, not a step reference.
    text = re.sub(r"\bprevious step assembl(?:y|ies)\b", "prior work piece", low)
    ref = _base_ref(text)
    if ref is None:
        return None
    if ref.relation:
        return StepRef(ref.kind, ref.value, ref.text, transitive(ref.relation, text))
    # A relation word outside the base mention turns "step 3" into "the step after step 3".
    before, after = text[: ref.span[0]], text[ref.span[1]:]
    rel = None
    nxt = [m.start() for m in _REL_NEXT.finditer(before)]
    prv = [m.start() for m in _REL_PREV.finditer(before)]
    if re.search(r"\b(?:once|when|as\s+soon\s+as)\s*$", before) and re.search(
        r"^\s*(?:(?:of|in|on|for)\s+(?:the\s+)?)?(?:is|are|has\s+been|have\s+been)\s+(?:done|finished|complete|completed|over)\b", after
    ):
        rel = "next"  # "what can start once step 1 is done"
    elif _DEPENDS.search(before):
        rel = "next"
    elif _DEPENDS.search(after):
        rel = "previous"
    elif nxt or prv:
        rel = "next" if (max(nxt) if nxt else -1) > (max(prv) if prv else -1) else "previous"
    elif re.search(r"^\s*(?:is|are)?\s*(?:next|after|followed)\b|^\s*(?:comes|come)\s+next\b", after):
        rel = "next"
    elif re.search(r"^\s*(?:is|are)?\s*(?:preceded|before)\b", after):
        rel = "previous"
    return StepRef(ref.kind, ref.value, ref.text, transitive(rel, text))


# "the cable ends", "the shaft end" (on): the end of a thing, not of the process
_NOUN_END = re.compile(r"\b(?:the|its|their|both|two|each|all|either|these|those|a|an|one|this|that|our|your)\s+(?:[a-z0-9-]+\s+)?(?!(?:process|procedure|assembly|build|routing|job|sequence|line|work|product|unit|sheet|"
                       r"instructions?|document|list|card|plan|operation|recipe)\b)"
                       r"[a-z-]+\s+ends?(?:\s+on)?\s*$"
                       r"|\b(?:into|onto|over|from|through|across)\s+(?:the|both|its|their|each|either)\s+ends?(?:\s+on)?\s*$")  # "pushed into the ends"


_ONCE = re.compile(
    r"^(?:what|which)\b(?:\s+(?:steps?|operations?|tasks?|work|one|ones))?\s+(?:can|could|may|might|will|is\s+allowed\s+to|comes?|is)\s+"
    r"(?:start|begin|be\s+started|be\s+done|follow|happen|proceed|go\s+ahead|next)\b.*?"
    r"\b(?:once|as\s+soon\s+as|when)\s+(?:the\s+|a\s+|an\s+)?(.+?)\s+(?:is|are|has\s+been|have\s+been|gets?|got)\s+([a-z-]+)\b"
)


@dataclass
class _Base:
    kind: str
    value: Any
    text: str
    span: tuple[int, int]
    relation: Optional[str] = None  # set when the mention itself says "after the X"


def _base_ref(text: str) -> Optional[_Base]:
    patterns: list[tuple[str, str]] = [
        # "operation 60" is left to the code rule below: documents that number operations
        # (op 10, 20, ...) mean the code; the engine falls back to the position otherwise.
        (r"\b(?:step|process\s+step|stage|task)\s*(?:no\.?|number|#)?\s*(\d+)\b(?!\s*(?:s\b|sec|seconds|mm|%))", "index"),
        (rf"\b(\d+)\s*(?:st|nd|rd|th)\s+{_STEPWORD}\b", "index"),
        (rf"\b{_STEPWORD}\s+({_CARD})\b", "card"),
        (rf"\b(?:second|2nd)[- ]to[- ]last\s+{_STEPWORD}\b|\bpenultimate\s+{_STEPWORD}\b|\bnext[- ]to[- ]last\s+{_STEPWORD}\b"
         rf"|\b(?:{_STEPWORD}|one)\s+(?:right\s+|just\s+)?before\s+(?:the\s+)?(?:last|final)(?:\s+{_STEPWORD}|\s+one)?\b|\b(?:second|2nd)[- ]to[- ]last\b|\bpenultimate\b"
         rf"|\b(?:second|2nd)[- ]?last\b|\blast\s+but\s+one\b", "penultimate"),
        (rf"\b(last|final|concluding|closing)\s+{_STEPWORD}\b|\b{_STEPWORD}\s+(last|at\s+the\s+end)\b", "last"),
        (rf"\b({_ORD})\s+{_STEPWORD}\b|\b{_STEPWORD}\s+({_ORD})\b", "ordinal"),
        # "what comes second", "which task is third": an ordinal word as the predicate.
        (rf"^(?:what|which)(?:\s+{_STEPWORD}|\s+one)?\s+(?:comes?|is|happens?|goes|is\s+done|gets\s+done|is\s+performed)\s+(?:in\s+)?({_ORD}|\d+(?:st|nd|rd|th))\b(?!\s+(?:{_STEPWORD}|of\s+all))", "ordinal"),
        (r"\b(?:start|begin)(?:s|ning)?\b.*\b(?:with|by)\b|\bfirst\s+thing\b|\bbegins?\s+with\b", "first"),
        (r"\b(?:ends?|finish(?:es)?)\s+(?:with|by)\b|\blast\s+thing\b", "last_word"),
    ]
    for pattern, kind in patterns:
        m = re.search(pattern, text)
        if not m:
            continue
        if kind == "index":
            return _Base("index", int(m.group(1)), m.group(0).strip(), m.span())
        if kind == "card":
            return _Base("index", CARDINALS[m.group(1)], m.group(0).strip(), m.span())
        if kind == "ordinal":
            word = next(g for g in m.groups() if g)
            value = ORDINALS[word] if word in ORDINALS else int(re.match(r"\d+", word).group(0))
            return _Base("index", value, m.group(0).strip(), m.span())
        if kind == "first":
            return _Base("index", 1, m.group(0).strip(), m.span())
        if kind in ("last", "last_word"):
            return _Base("last", None, m.group(0).strip(), m.span())
        if kind == "penultimate":
            return _Base("penultimate", None, m.group(0).strip(), m.span())
    m = re.search(r"\bop(?:eration)?\.?\s*(?:code\s*|no\.?\s*|number\s*|#\s*)?(\d+)\b(?!\s*(?:s\b|sec|seconds|mm|%))", text)
    if m:
        return _Base("code", f"op {int(m.group(1))}", m.group(0).strip(), m.span())
    # The first or last operation in other words ("what do you do first", "how does it end",
    # "which operation finishes the valve"), unless the question is about steps around another one.
    if not re.search(r"\b(?:before|after|prior\s+to|following|preceding|once|as\s+soon\s+as|until|depends?|depending|waits?|relies|rely)\b", text):
        last = _slot_word(grammar.pattern("slots", "last"), text)
        if (last and _NOUN_END.search(text[:last.end()]) and re.match(r"ends?\b", last.group(0).strip())
                and not re.search(r"\bhow\s+(?:does|do|did|will|should)\s+(?:the\s+)?(?:[\w-]+\s+){0,3}ends?\b", text)):  # "how does the pressure gauge end"
            last = None  # "squeeze the clamps onto the cable ends", "over the shaft end on rcd3": a thing's end
        first = _slot_word(grammar.pattern("slots", "first"), text)
        if last and not first:
            return _Base("last", None, last.group(0).strip(), last.span())
        if first and not last:
            return _Base("index", 1, first.group(0).strip(), first.span())
    # "What can start once the motor is mounted": the steps after the one named in the clause.
    m = _ONCE.search(text)
    if m:
        phrase = f"{m.group(1)} {m.group(2)}".strip()
        return _Base("name", phrase, phrase, m.span(), "next")
    # An operation named in words ("the laser marking", "after press-fit"): resolved
    # against the product's outline by the engine.
    # (not "all the way", the rewrites' word for a whole chain: "which operations follow all the way on tsw73 after X")
    m = next((m for m in re.finditer(
        r"\b(after|before|following|preceding|prior\s+to|follows?|precedes?|succeeds?|downstream\s+(?:of|from)|upstream\s+(?:of|from)"
        r"|(?:depends?|depending|rel(?:y|ies|ying))\s+(?:(?:directly|immediately|right|straight)\s+)?(?:on|upon|for)|(?:waits?|waiting)\s+(?:(?:directly|immediately|right|straight)\s+)?(?:on|upon|for|until|till)"
        r"|held\s+up\s+(?:(?:directly|immediately|right|straight)\s+)?(?:until|till|by))\s+(?:the\s+|a\s+|an\s+)?(.+?)"
        r"(?:\s+(?:step|operation|process))?(?:\s*,?\s*(?:(?:either\s+)?directly\s+or\s+(?:indirectly|all\s+the\s+way|not|further)|all\s+the\s+way|for\s+all\s+steps|not\s+(?:just|only)\b.*))?"
        r"(?:\s+(?:of|for|in|on)\s+.*)?$",
        text,
    ) if not m.group(2).startswith("all the way")), None)
    d = re.search(r"^(?:(?:on|for|in)\s+[a-z]+-?\d+[a-z0-9-]*\s*,?\s+)?(?:what|which(?:\s+steps?|\s+operations?)?)\s+(?:does|do|did|will)\s+(?:the\s+)?(.+?)\s+(?:depend|rely|wait)\s+(?:on|upon|for)\b", text)
    if d and not re.fullmatch(r"(?:it|that|this|them|step|operation)", d.group(1).strip()):
        return _Base("name", d.group(1).strip(), d.group(1).strip(), d.span(1), "previous")  # "what does the gasket install depend on"
    if m and m.group(2).strip() and not re.fullmatch(r"(?:it|that|this|them|assembly|which|in|on|of|for|at|to)", m.group(2).strip()):
        phrase = re.sub(r"^(?:(?:right|directly|immediately|just|straight)\s+)?(?:after|before)\s+(?:the\s+)?", "", m.group(2).strip())
        rel = "next" if m.group(1) in ("after", "following", "follows", "follow", "succeed", "succeeds") or m.group(1).startswith(("downstream", "depend", "wait", "rel", "held")) else "previous"
        return _Base("name", phrase, phrase, (m.start(), m.end(2)), rel)
    m = re.search(r"\b(?:the|in|during|for|of)\s+((?:[a-z][a-z-]*\s+){0,5}?[a-z][a-z-]*)\s+(?:step|operation)\b", text)
    if m:
        # Only the words right before "step": "the reference part of the snap-fit step" -> "snap-fit".
        words = m.group(1).split()
        cut = max((i for i, w in enumerate(words) if w in ("the", "of", "in", "for", "during", "a", "an", "is", "which", "what")), default=-1)
        phrase = " ".join(words[cut + 1:])
        if phrase and phrase not in ("next", "previous", "following", "preceding", "same", "this", "that", "each", "any", "every", "all"):
            start = m.start(1) + m.group(1).rfind(phrase)
            return _Base("name", phrase, phrase, (start, m.end()))
    return None


# ---------------------------------------------------------------------------- roles and intents


_ROLE_PATTERNS = grammar.roles()
# "what uses the spring hook" (no product named): the products and steps that use it.
_WHAT_USES = re.compile(r"^(?:what|which)\s+(?:" + grammar.words("verbs", "use") + r")\b")
_CATALOG = re.compile(
    r"^(?:how\s+many|which|what)\s+(?:different\s+)?products\s+(?:are\s+there|do\s+(?:you|we)\s+(?:know|have)|are\s+(?:in|known|stored|described)|exist|does\s+the\s+knowledge\s+base)"
    r"|^(?:list|name|show)\s+(?:me\s+)?(?:all\s+)?(?:the\s+)?products\s*(?:in\s+the\s+knowledge\s+base|you\s+know)?$"
)

_PRODUCTS_LIST = re.compile(
    r"\b(?:which|what|list|name|show|find|any)\b(?:\s+(?:all|the|of\s+the))*\s+products\b"
    r"|\b(?:which|what|list|name|show|find|any)\b(?:\s+(?:all|the|of\s+the))*\s+product\s+(?:" + grammar.words("verbs", "use") + r"|is|are|gets?)\b"
    r"|\bproducts?\s+(?:that|which|requiring|needing|using|with|involving)\b"
    r"|\bhow\s+many\s+products\b|\b(?:on|in|by|for)\s+any\s+(?:of\s+the\s+)?products?\b|^(?:do|does|is|are)\s+any\s+(?:of\s+the\s+)?products?\b"
    r"|^(?:what|which)\s+(?:gets|get|is|are)\s+(?:assembled|built|made|put\s+together|produced|mounted|fitted)\s+(?:with|using|on|by)\b"
)
# "What is the role of the inspection plate in step 5?", "What role does p60 play in step 5?"
_PART_ROLE = re.compile(
    r"\brole\s+(?:of|does|do)\s+(?:the\s+)?([a-z0-9][a-z0-9 -]*?)\s+(?:play\s+|have\s+)?(?:in|at|during|for|of)\s+(?:the\s+)?(?:step|operation|\d|first|last|[a-z]+th\b)"
)
# "Which step uses the electric screwdriver in cm13?", "When is laser marking done in cm5?"
_WHICH_STEP = grammar.cue("which_step")
# "How many positioning springs are installed in step 2?"
_COMPONENTS = re.compile(r"\bcomponents?\b|\b(?:are|is|get|gets|being)\s+assembled\b|\bbuilt\s+(?:up\s+)?(?:from|of)\b|\bmade\s+(?:up\s+)?of\b"
                         r"|\b(?:go|goes|going)\s+into\b|\b(?:built|fitted|assembled|put|fed|feed)\s+into\b|\bmake\s+up\b|\bparts\s+list\b"
                         r"|\bbills?\s+of\s+(?:materials?|parts)\b|\bbom\b")  # tooling goes into no product
_WITHOUT_TOOLING = re.compile(
    r"[,(;-]?\s*\(?\b(?:not|no|without|excluding|except(?:\s+for)?|leave\s+out|leaving\s+out|minus|not\s+counting|but\s+not|i\s+don'?t\s+mean|i\s+do\s+not\s+mean)\s+"
    r"(?:any\s+|the\s+)?(?:inspection\s+|check\s+|test\s+|claw\s+check\s+|foolproof\s+|positioning\s+)?(?:tooling|fixtures?|jigs?|plates?)(?:\s+parts?)?(?:\s*,\s*no\s+(?:press|tools?))?"
    r"(?:\s+(?:or|and|nor)\s+(?:any\s+|the\s+)?(?:inspection\s+|check\s+|test\s+|claw\s+check\s+|foolproof\s+|positioning\s+)?(?:tooling|fixtures?|jigs?|plates?))?\)?"
    r"|[,(;-]?\s*\b(?:leave|leaving|setting|putting)\s+(?:the\s+|any\s+)?(?:inspection\s+|check\s+|test\s+)?(?:tooling|fixtures?|jigs?|plates?)\s+(?:out|aside)\b"
    # "fixtures and check tooling aside"
    r"|[,(;.-]?\s*\b(?:the\s+|any\s+)?(?:inspection\s+|check\s+|test\s+)?(?:tooling|fixtures?|jigs?)(?:\s+(?:and|or|&)\s+(?:the\s+)?(?:inspection\s+|check\s+|test\s+)?(?:tooling|fixtures?|jigs?))?\s+(?:aside|excluded|left\s+out|not\s+included)\b")
_QUANTITY = re.compile(r"\bhow\s+many\s+(?:of\s+(?:the\s+)?)?(?!(?:work\s+steps|process\s+steps|assembly\s+steps|steps|operations|stages|tasks|jobs|products|parts|tools|seconds|minutes|hours|times|different|distinct|kinds|types|it|this|that|they|them|these|those|time|(?:labou?r|work|assembly|build|total|cycle|process|production)\s+time|does|do|did|is|are|will|would|should|can|of\s+(?:them|those|these|it))\b)"
                       r"([a-z](?:[a-z0-9 -]|\.(?=\d))*?)\s+(?:(?:i|we|you|they)\s+)?(?:are|is|get|gets|do|does|did|will|go|goes|fit|fits|put|puts|use|uses|need|needs|come|comes|hold|holds|secure|secures|per|in\s+total|total|needed|used|required|on|in|into|for)\b|"
                       r"\bhow\s+many\s+(?!(?:work\s+steps|process\s+steps|assembly\s+steps|steps|operations|stages|tasks|jobs|products|parts|tools|seconds|minutes|hours|times|different|distinct|kinds|types|it|this|that|they|them|these|those|time|(?:labou?r|work|assembly|build|total|cycle|process|production)\s+time|does|do|did|is|are|will|would|should|can|of\s+(?:them|those|these|it))\b)"
                       r"([a-z](?:[a-z0-9-]|\.(?=\d))*(?:\s+[a-z0-9-]+){0,2})$")  # "gearbox cover - how many m3 screws", "st3.5 screws"
def _slot_word(pattern: "re.Pattern[str]", text: str) -> Optional["re.Match[str]"]:
    """The first match of an order word that is one: "how long does closing the cover take", "starting a cm19 run,
    what do i do first": a verb with its object is no order word."""
    return next((m for m in pattern.finditer(text) if not _GERUND_OBJECT.match(m.group(0).strip() + text[m.end():])
                 # "which steps feed into X and have to be finished first": beforehand, not the first step
                 and not (m.group(0).strip() == "first" and re.search(r"\bbe\s+(?:finished|done|completed|ready|complete)\s+$", text[:m.start()]))
                 # "which tool closes the rivets": what a tool does, not the last step
                 and not re.search(r"\b(?:which|what)\s+tools?\s+$", text[:m.start()])
                 # "the step where the bolts are just started a couple of turns": a thing started, not the first step
                 and not (re.match(r"(?:started|begun)\b", m.group(0).strip())
                          and re.search(r"\b(?:is|are|was|were)\s+(?:just|only|loosely|partly)\s+$", text[:m.start()]))), None)


_GERUND_OBJECT = re.compile(r"(?:closing|opening|ending|finishing|starting)(?:\s+(?:up|off|out|down))?\s+(?:the|a|an|its|their|this|that)\s+"
                            r"(?!(?:step|operation|op|task|job|stage|one|build|assembly|process|routing|sequence)\b)[a-z]")  # "closing up the end cap"
# "Where is part p617 used in hc2?", "Where does the packing tool go?"
_WHERE = grammar.cue("where")
_YESNO = grammar.cue("yes_no")
_VERBS = "(?:" + grammar.words("verbs", "use") + ")"
_COUNT = grammar.cue("count_steps")
_ROLES_INCLUDED = re.compile(r"\b(?:including\s+)?(?:the\s+)?base\s+parts?(?:\s+and\s+(?:the\s+)?[a-z ]+?)?\s+(?:included|too|as\s+well)\b"
                             r"|\bincluding\s+(?:the\s+)?base\s+parts?\b|,\s*(?:the\s+)?base\s+parts?(?:\s+and\s+[a-z ]+)?$")
# the times of two named steps added up ("step 2 plus step 5", "both times summed", "combined time of X and Y")
_SUMMED = re.compile(r"\bplus\b|\s\+\s|\bsummed\b|\bsum\s+of\b|\badd(?:ed)?\s+(?:up|together)\b|\bcombined\b|^(?=.*\b(?:and|plus)\b).*\btogether\b"
                     r"|\bboth\s+(?:times|steps|operations|ops)\b")
# "the two O-ring fitting jobs": the steps the words between name (times.summed_time)
THE_TWO = re.compile(r"\b(?:the\s+)?(?:two|both)\s+([a-z -]+?)\s+(?:jobs|steps|operations|ops|tasks)\b")
_TOGETHER = re.compile(r"\b(?:together|combined|summed|in\s+total)\b")
_TOTAL = grammar.cue("total_time")
_DURATION = grammar.pattern("intents", "duration")
_PARTS = grammar.cue("parts")
# "What tools are required for ...": "required for" says parts only when no tool is asked for.
_TOOL_WORD = re.compile(r"\b(?:" + grammar.words("slots", "tools") + r")\b")
_PART_WORD = re.compile(r"\b(?:" + grammar.words("slots", "parts") + r")\b")
_TOOLS = grammar.cue("tools")
_PROCESS = grammar.cue("process")
_DESCRIBE = grammar.cue("describe_product")


def _role(low: str) -> Optional[str]:
    text = re.sub(r"\bprevious step assembl(?:y|ies)\b", " ", low)
    for pattern, role in _ROLE_PATTERNS:
        if pattern.search(text):
            return role
    return None


def _kind_list(low: str, catalog: Catalog, parsed: Parsed) -> bool:
    """'Which valves need an O-ring tool?': a list over one product family ('valve' covers 'check valve')."""
    families = set(catalog.kinds) | {k.split()[-1] for k in catalog.kinds if k}
    for kind in longest_first(families):
        plural = kind + ("es" if kind.endswith(("s", "x", "ch", "sh")) else "s")
        if re.search(rf"\b(?:which|what|list|name|all|any)\s+(?:the\s+|of\s+the\s+)?{re.escape(plural)}\b", low) and re.search(rf"\b(?:{_VERBS}|are|get|is)\b", low):
            # "which valves or switches have X": either family, so no one filter
            parsed.kind_filter = None if re.search(rf"\b{re.escape(plural)}\s+(?:or|and|&)\s+[a-z]+s\b", low) else kind
            return True
        if not parsed.product and re.search(rf"^(?:which|what)\s+{re.escape(kind)}\s+(?:{_VERBS}|is|gets)\b", low):
            parsed.kind_filter = kind  # "which actuator uses a torque wrench"
            return True
    return False


def _strip_kind(text: str, words: str) -> str:
    return re.sub(rf"(?:\b(?:of|for|in|by|on)\s+)?(?:\b(?:the|a|an|this|our)\s+)?(?<![\w-]){re.escape(words)}(?![\w-])(?:'s)?", " ", text)


def _strip_mentions(text: str, parsed: Parsed, catalog: Catalog) -> str:
    if parsed.product_words:
        text = _strip_kind(text, parsed.product_words)
    if parsed.product:
        pid = re.escape(parsed.product.lower())
        before, after = _kind_around(catalog.products.get(parsed.product, ""))
        text = re.sub(rf"(?:\b(?:of|for|in|by|on)\s+)?(?:the\s+)?(?:assembly\s+(?:process\s+)?of\s+)?(?:the\s+)?(?:(?:{before})\s+|product\s+)?{pid}(?![\w-])(?:'s)?{after}(?:\s+assembly)?", " ", text)
    if parsed.unknown_product:
        text = text.replace(parsed.unknown_product, " ")
    if parsed.step and parsed.step.kind != "name":
        text = re.sub(rf"(?:\b(?:in|at|for|of|during|does)\s+)?(?:the\s+)?{re.escape(parsed.step.text)}", " ", text)
    return text


def _clean_feature(text: str) -> Optional[str]:
    # "part p17", "part number p17": the part is its number ("is part p1403 part of dm2").
    text = re.sub(r"^((?:part\s+)?[a-z]{0,3}-?\d+[a-z0-9-]*)\s+(?:a\s+)?parts?$", r"\1", text.strip())
    text = re.sub(r"\b(?:the\s+)?(?:part|parts|component|item|article)\s+(?:number\s+|no\.?\s*|#\s*|id\s+)?(?=[a-z]{0,3}-?\d)", " ", text)
    text = re.sub(r"\b(?:the\s+)?(?:assembly|assembling|production|manufacturing)(?:\s+process)?\s+(?:of|for)\b", " ", text)
    text = re.sub(r"\b(?:during|in|for|as\s+part\s+of)\s+(?:its|the)\s+(?:assembly|process|production)\b", " ", text)
    text = re.sub(r"\b(?:any|some|a|an|the|its|their|at\s+all|ever|anywhere|somewhere|at\s+any\s+point)\b", " ", text)
    text = re.sub(r"\b(?:step|steps|operation|operations|process|stage|station)\b", " ", text)
    text = re.sub(r"\b(?:to\s+be\s+)?(?:performed|done|carried\s+out|used|required|needed|fitted|installed|mounted|inserted|assembled|added|put\s+in|"
                  r"pressed(?:\s+in)?|built\s+in)\b\s*$", " ", text)
    text = re.sub(r"\s+(?:in|on|for|inside|into|of)\s+(?:it|them|this|that|there)\s*$", " ", text)
    text = re.sub(r"\s+(?:in|for|of|to|on|by|during|with)\s*$", " ", text)
    text = re.sub(r"\s+(?:altogether|all\s+together|in\s+all|overall|in\s+total|total)\s*$", " ", text)  # "how many springs altogether"
    text = re.sub(r"\s+(?:am|are|do|does|will|shall|should|must)\s+(?:i|we|you|they)\b.*$", " ", text)  # "o-rings am i fitting in total"
    text = re.sub(r"\s+(?:fitted|installed|mounted|used|needed|required|assembled)\s*$", " ", text.rstrip())  # "m8 hex bolts fitted (to)"
    text = re.sub(r"\s+", " ", text).strip(" ,;:-")
    if not text or len(text) > 80:
        return None
    # Only plain words reach the store (bound as literals); anything else is not a feature.
    if not re.fullmatch(r"[a-z0-9][a-z0-9 ./+\-]*", text):
        return None
    return text


def _feature_after_verb(low: str, parsed: Parsed, catalog: Catalog) -> Optional[str]:
    text = _strip_mentions(low, parsed, catalog)
    text = re.sub(r"\s*\b(?:on|in|by|for|of)\s+any\s+(?:of\s+the\s+)?(?:products?|ones?)\b", " ", text).strip()
    text = re.sub(r"^((?:do|does|is|are|will|can|has|have|did)\s+)(?:any|all|some)\s+(?:of\s+the\s+)?(?:products?|ones?)\s+", r"\1", text)
    m = re.match(rf"^(?:is|are|was|were)\s+(?:there\s+)?(.+?)\s+{_VERBS}\s*$", text)
    if m:
        return _clean_feature(m.group(1))  # "is the torque screwdriver used on any product"
    # The passive: "which product is the hydraulic press needed for", "what products is the test rig used on".
    m = re.search(rf"\b(?:products?|ones?)\s+(?:is|are|was|were|do|does|will)\s+(.+?)\s+{_VERBS}(?:\s+(?:for|on|in|with|by|at|during|to))?\s*$", text)
    if m:
        return _clean_feature(m.group(1))
    for m in re.finditer(rf"(?<!\w)(?P<pre>[a-z]+-)?(?P<v>{_VERBS})\b\s+", text):
        if m.group("pre") and not m.group("v").endswith("ed"):
            continue  # not the "fit" of "the snap-fit press" (but "press-fitted with ..." is the verb)
        rest = text[m.end():]
        if re.match(rf"{_VERBS}\b", rest):
            continue  # "what gets assembled with the pin press": the feature follows the last verb
        return _clean_feature(rest)
    m = re.search(r"\bproducts?\s+(?:with|having)\s+(.*)$", text)
    if m:
        return _clean_feature(m.group(1))
    m = re.search(r"\b(?:are|get|gets|is)\s+(.*)$", text)  # "which connectors are snap-fitted"
    return _clean_feature(m.group(1)) if m else None


def _which_step_feature(low: str, parsed: Parsed, catalog: Catalog) -> Optional[str]:
    text = _strip_mentions(low, parsed, catalog)
    text = re.sub(r"^(?:(?:in|at|during|on)\s+)?(?:which|what)\s+(?:steps?|operations?|stages?)\s*(?:of\s*)?|^when\s+|^where\s+in\s+", " ", text.strip())
    text = re.sub(r"^(?:is\s+)?(?:the\s+)?(?:one|bit|part|point|it)?\s*(?:where|in\s+which|during\s+which|when)\s+(?:(?:you|we|they|i)\s+)?", " ", text.strip())
    text = re.sub(r"\b(?:uses?|used|using|is|are|does|do|done|performed|carried\s+out|happens?|needed|required|needs?|involves?|included?|includes|takes?\s+place|applied|installed|mounted|fitted|inserted|placed|added|go|goes|gets?|put|there|contains?|appears?|occurs?|shows?\s+up|comes?\s+in|enters?|features?|mentioned|listed|consumed)\b", " ", text)
    text = re.sub(rf"\b{_VERBS}\b", " ", text)  # "which operation consumes item p2168"
    return _clean_feature(text)


def _role_subject(low: str, parsed: Parsed, catalog: Catalog) -> Optional[str]:
    """The part a yes/no role question is about ("is p2540 the base part ...", "is the latch housing the reference")."""
    text = _strip_mentions(low, parsed, catalog)
    m = re.match(r"^(?:is|are|was)\s+(?:the\s+)?(.+?)\s+(?:the|a|an)\s+(?:base|reference|datum|carrier|host|assembly|tooling|product)\b", text)
    return _clean_feature(m.group(1)) if m else None


def _yesno_subject(low: str, parsed: Parsed, catalog: Catalog) -> Optional[str]:
    """The operation a yes/no question is about when it names one before its verb ("does the gasket installation use ...")."""
    from assemplanner.knowledge.qa.names import content_words

    text = _strip_mentions(low, parsed, catalog)
    m = re.match(rf"^(?:does|do|did|will|would|must|should|can)\s+(.+?)\s+{_VERBS}\b", text)
    if not m:
        return None
    kind = catalog.products.get(parsed.product or "", "")
    subject = m.group(1).strip()
    if re.fullmatch(r"(?:any|some|one|either)\s+(?:of\s+)?(?:the\s+|its\s+)?(?:steps?|operations?|ops?|tasks?|stations?)", subject):
        return None  # "does any operation on osp5 require the seal press": the whole product
    return subject if content_words(subject, set(kind.lower().split())) else None


def _yesno_feature(low: str, parsed: Parsed, catalog: Catalog) -> Optional[str]:
    text = _strip_mentions(low, parsed, catalog)
    m = re.match(r"^(?:is|are|was|will)\s+(?:there\s+)?(.*?)\s+(?:required|needed|necessary|used|involved|included|performed|done|part\s+of|carried\s+out|applied|fitted|installed|mounted|assembled|inserted|placed|put\s+in)\b", text)
    if m and m.group(1).strip():
        return _clean_feature(m.group(1))
    m = re.match(r"^(?:is|are)\s+there\s+(.*)$", text)
    if m:
        return _clean_feature(m.group(1))
    m = re.search(rf"\b{_VERBS}\b\s+(.*)$", text)
    if m:
        return _clean_feature(m.group(1))
    # "Is connector cm4 laser marked?": what is left after the product is the feature.
    m = re.match(r"^(?:is|are|was|were|does|do)\s+(?:it\s+)?(.+)$", text)
    if m:
        return _clean_feature(m.group(1))
    return None
