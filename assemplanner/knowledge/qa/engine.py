"""The embedded KnowledgeAgent (paper §3.3): a question, understood by the grammar, answered from the store.

`QAEngine` owns what every question family needs: the product catalog and outlines (one query
each, cached for the engine's life), the product and step a question names, a step's one-hop
subgraph, and the dispatch of a parsed intent to its family (steps.py, parts.py, times.py,
features.py). With a model, the LLM path (llm.py) answers from the retrieved context.
"""

from __future__ import annotations

import re
import time
from typing import Any, Optional

from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.qa import claims, compound, features, grammar, locate, order, partinfo, parts, refusals, sequence, stepclass, steps, times
from assemplanner.knowledge.qa.answer import Answer, Evidence, QueryRun
from assemplanner.knowledge.qa.facts import NoSuchNeighbour, OutlineStep, ProductRef, StepData, Unanswerable, Usage
from assemplanner.knowledge.qa.names import content_words, find_step, match_operation, names_all, one_operation, own_words
from assemplanner.knowledge.qa.parse import Catalog, head_phrases, left_out_items, message, parse, Parsed, StepRef, transitive
from assemplanner.knowledge.qa.queries import (
    AFTER_ALL_QUERY, BEFORE_ALL_QUERY, CATALOG_QUERY, node, PART_ID, OUTLINE_QUERY, PART_OWNERS_QUERY, NAMES_QUERY, PRED_QUERY, PROFILE_QUERY, DESCRIPTIONS_QUERY,
    PART_NUMBERS_QUERY, PRODUCT_STEPS_QUERY, STEP_QUERY, SUCC_QUERY, TIMES_QUERY,
)
from assemplanner.knowledge.qa.render import step_evidence
from assemplanner.knowledge.qa.text import PART_NUMBER, canon, cap, code_number, join, natural, num, stem, word_match
from assemplanner.knowledge.store import KnowledgeBase, Term

# Intents about one step: when the question gives no step number, the engine looks for the
# step in the operation's own words.
_STEP_INTENTS = {"parts", "tools", "duration", "step", "role"}

# "the step using the nut runner", "the one with p2563": a step named by what it uses.
_STEP_USING = re.compile(
    r"\b(?:step|operation|one|task|stage)\s+(?:that|which|where|with|using|in\s+which)\s+.+?(?=\s+(?:take|takes|last|lasts|of|on|in|for|at|need|needs|require|requires|use|uses)\b|$)"
)

# A question pointing back at a step of its message ("how much time is allowed for that", "how long does it take",
# "the time for that step", "which part number is used there")
_BACK_REFERENCE = re.compile(r"\b(?:for|of|in|at|during|with)\s+(?:that|this|it)(?:\s+(?:step|operation|station|one))?\s*$"
                             r"|\b(?:does|did|will)\s+it\s+take\b(?!\s+to\s+(?:build|make|assemble|put\s+together|produce))|\b(?:that|this)\s+(?:step|operation|station)\b|\bthere\s*$|\bis\s+(?:that|this|it)\s*$")
# a step phrase that refers back to the message ("before that", "he's allowed to do that", "what's been done")
_REFERS_BACK = re.compile(r"(?:that|it|this|he|she|they|we|i|you)\b(?!\s+(?:step|op|operation)\s*\d)")
_WHICH_STEP = re.compile(r"^(?:so\s+|and\s+)?(?:which|what(?:'s|s|\s+is)?(?:\s+the)?)\s+(?:step|op|operation)\b(?!s)", re.I)
_ONE_STEP = re.compile(r"\b(?:the|this|that|a|one)\s+(?:[\w-]+\s+){0,3}?(?:step|operation|task|stage)\b(?!s)")

def _part_numbers(text: str) -> set[str]:
    """Tokens of a (lower-case) question that may be part numbers: p17, ab-204; not op 10 or no 3."""
    return {t for t in re.findall(r"(?<![\w-])([a-z]{1,3}-?\d{2,}[a-z0-9-]*)(?![\w-])", text)
            if not re.fullmatch(r"(?:op|no|nr|id)-?\d+", t)}


_PENULTIMATE = re.compile(r"\b(?:before|next\s+to)\s+(?:the\s+)?(?:last|final)\b")
# Words about the order of steps: a question holding one is about predecessors or successors.
_ORDER_WORDS = re.compile(r"\b(?:predecessors?|preceding|precedes?|successors?|follows?|following|feeds?|feeding|(?<!\bthe\s)(?<!\ba\s)(?<!terminal\s)(?<!\s\s)blocks?(?!\s+(?:body|housing|plate))|blocked|held|(?:leads?|leading)(?=\s+(?:up\s+|directly\s+|straight\s+|right\s+)?(?:to|into))|"
                          r"depends?|depending|downstream|upstream|prerequisites?|before|after|next|previous|prior)\b")

def _continued(phrase: str, text: str) -> Optional[str]:
    """A step mention that ends in a verb ("putting", "the parts get dipped") with the words after it in the
    question, up to a comma or an appended reach ("for the direct ones"); None when it does not end in a verb."""
    at = text.find(phrase)
    if at < 0 or not re.search(r"(?:^|\s)(?:[a-z]+(?:ing|ed)|put|get|set)$", phrase):
        return None
    rest = re.split(r"[,;?]|\s+-\s+|\bfor\s+(?:the\s+direct\s+ones|all\s+steps)\b", text[at + len(phrase):])[0]
    return (phrase + rest).strip() if rest.strip() else None


def _names_one(found: list[OutlineStep], words: list[str]) -> bool:
    """Whether the steps find_step returned are one operation that the words name completely."""
    return one_operation(found) and names_all(words, found[0])


HANDLERS: dict[str, Any] = {**refusals.HANDLERS, **steps.HANDLERS, **parts.HANDLERS, **times.HANDLERS, **features.HANDLERS,
                            **partinfo.HANDLERS, **locate.HANDLERS, **sequence.HANDLERS}


# How a step is done ("which way up", "how far", "how should I hold it"): the step's instruction says
_HOW_DONE = re.compile(r"^(?:(?:and|so)\s+|(?:on|for|in|at|during|when)\s+[^,?]{1,70},\s*)?(?:which\s+way(?:\s+up|\s+round|\s+around)?|in\s+what\s+(?:way|direction|orientation|position)|"
                       r"what\s+(?:way|direction|orientation|position)|how\s+(?:should|must|do|does|is|are|far|deep|tight)\b(?!\s+(?:long|many|much|often)\b))"
                       r"|,\s*(?:which\s+way(?:\s+up)?|how\s+(?:far|deep|tight))\b")
# Families whose answer lists products ("which products use the force gauge, DCH4 or LRT2"): asked once, not per product
_MANY_PRODUCTS = frozenset({"products_requiring", "catalog", "rejected"})


# "what's its op number (on prv1)": the number of the step the first half found
_ITS_NUMBER = re.compile(r"(?:and\s+)?what(?:'s|\s+is)\s+its\s+(?:op(?:eration)?\s+|step\s+)?(?:number|no\.?|nr|code)(?:\s+(?:on|of|in)\s+[\w-]+)?\s*[?.!]*$", re.I)


# "what's the part number for the pressure gauge": the number of one thing, never every part
_PART_NUMBER_OF = re.compile(r"\bpart\s+(?:number|no\.?|nr|#)\s+(?:of|for)\s+(?:the|a|an|that|this)\s+[a-z]")


# What a half asks about its step rather than a thing ("what's that step called", "which step number")
_ASKED_ABOUT = frozenset({"called", "named", "name", "number", "numbers", "step", "steps", "operation", "operations", "op", "ops"})


def _about(answer: Answer) -> Optional[str]:
    """The product an answer is about."""
    product = answer.entities.get("product")
    return product.get("id") if isinstance(product, dict) else product


# "on the valve", "for the pump": the product named by its kind
_SCOPE = frozenset({"on", "for", "of", "at", "in", "to", "with", "about", "from"})


def _step_of(answer: Answer) -> str:
    """"step 5 of WBL3": the one step an answered question is about, or ""."""
    st, product = answer.entities.get("step"), answer.entities.get("product")
    pid = product.get("id") if isinstance(product, dict) else product if isinstance(product, str) else None
    if answer.answerable and isinstance(st, dict) and st.get("index") and pid:
        return f"step {st['index']} of {pid}"
    return ""


def _alone(kind: list[str], words: list[str], pid: str, named: set[str]) -> set[str]:
    """The kind's words the question uses away from the product's other words and that a step's names hold."""
    own = set(kind) | {pid}
    return {w for i, w in enumerate(words) if w in kind and w in named
            and not (i > 0 and words[i - 1] in own) and not (i + 1 < len(words) and words[i + 1] in own)
            and not (i > 0 and words[i - 1] in _SCOPE) and not (i > 1 and words[i - 1] in ("the", "a", "an", "our", "this") and words[i - 2] in _SCOPE)}


# Last words of names that say what a thing is for, not what it is ("claw check tooling"): no step's object
_ROLE_HEADS = frozenset({"tooling", "fixture", "fixtures", "jig", "plate", "tool", "tools", "equipment", "part", "parts"})


def _counted_to(text: str, n: int) -> Optional[int]:
    """Which of n steps of one operation the question counts to ("the last O-ring", "the second press-fit"), or None."""
    for word, i in (("first", 0), ("second", 1), ("third", 2), ("last", n - 1), ("final", n - 1)):
        if re.search(rf"\b{word}\b", text) and i < n:
            return i
    return None


def _names_work(words: list[str]) -> bool:
    """Whether a word names a kind of work ("test", "welding"), by the operation-type table."""
    from assemplanner.knowledge.optypes import classify

    # a gerund names work too ("setting the square stop - how long" is no total)
    return any(classify(w) not in ("other", "insertion") or (w.endswith("ing") and len(w) > 5) for w in words)


class QAEngine:
    """Answers questions from one open knowledge base. Caches the catalog and product outlines.

    `model` (a litellm model string) or `client` (an assemplanner.llm.LLMClient) switches on
    the LLM path; `embedding_model` gives the retrieval layer dense vectors.
    """

    def __init__(
        self,
        kb: KnowledgeBase,
        *,
        model: Optional[str] = None,
        client: Any = None,
        embedding_model: Optional[str] = None,
        embedding_client: Any = None,
        index_dir: Any = None,
    ):
        self.kb = kb
        self.model = model
        self._client = client
        self.embedding_model = embedding_model
        self._embedding_client = embedding_client
        self._index_dir = index_dir
        self._catalog: Optional[dict[str, ProductRef]] = None
        self._outlines: dict[str, list[OutlineStep]] = {}
        self._profiles: dict[str, list[StepData]] = {}
        self._heads: dict[str, set[str]] = {}  # per product: the last words of its operation and part names
        self._names: Optional[frozenset[str]] = None
        self._words: Optional[frozenset[str]] = None
        self._part_numbers: Optional[frozenset[str]] = None
        self._parse_catalog: Optional[Catalog] = None
        self._retriever = None

    # -- public

    @property
    def has_model(self) -> bool:
        return bool(self.model or self._client)

    def ask(self, question: str, *, explain: bool = False, use_model: bool = True) -> Answer:
        started = time.perf_counter()
        answer = self._embedded(question)
        if explain or (answer.intent == "unknown" and not (self.model or self._client)):
            self._attach_retrieval(answer)
        if use_model and (self.model or self._client):
            from assemplanner.knowledge.qa.llm import answer_with_model

            answer = answer_with_model(self, question, answer)
        answer.elapsed_ms = (time.perf_counter() - started) * 1000
        return answer

    def refresh(self) -> None:
        """Forget the cached catalog, outlines and index (after documents were ingested or removed)."""
        self._catalog = None
        self._outlines.clear()
        self._profiles.clear()
        self._heads.clear()
        self._names = None
        self._words = None
        self._part_numbers = None
        self._parse_catalog = None
        self._retriever = None

    def catalog(self) -> dict[str, ProductRef]:
        if self._catalog is None:
            products: dict[str, ProductRef] = {}
            for row in self.kb.select(CATALOG_QUERY):
                pid = row["pid"].value
                if pid in products:
                    continue  # the same product in two documents: the first graph answers
                kind = row["kind"].value if row.get("kind") else "product"
                products[pid] = ProductRef(pid, kind, row["p"].value, row["g"].value)
            self._catalog = products
        return self._catalog

    def names(self) -> frozenset[str]:
        """Every operation, part and tool name of the knowledge base, canonical (cached)."""
        if self._names is None:
            self._names = frozenset(canon(r["name"].value) for r in self.kb.select(NAMES_QUERY))
        return self._names

    def part_numbers(self) -> frozenset[str]:
        """Every part number of the knowledge base, lower case (cached)."""
        if self._part_numbers is None:
            self._part_numbers = frozenset(r["pn"].value.lower() for r in self.kb.select(PART_NUMBERS_QUERY))
        return self._part_numbers

    def words(self) -> frozenset[str]:
        """Every word of the knowledge base's names and step descriptions (cached)."""
        if self._words is None:
            texts = [r["text"].value for r in self.kb.select(DESCRIPTIONS_QUERY)]
            self._words = frozenset(w for t in [*texts, *self.names()] for w in canon(t).split())
        return self._words

    def retriever(self):
        if self._retriever is None:
            from assemplanner.knowledge.retrieval import Retriever

            self._retriever = Retriever(
                self.kb,
                index_dir=self._index_dir,
                embedding_model=self.embedding_model,
                embedding_client=self._embedding_client,
            )
        return self._retriever

    def llm_client(self):
        if self._client is None and self.model:
            from assemplanner.llm import client_from_env

            self._client = client_from_env(self.model)
        return self._client

    # -- the embedded path

    def _embedded(self, question: str) -> Answer:
        """The answer; a question that asks two (compound.py) gets both answers when the engine has both, and one
        about several products (compound.per_product) an answer for each."""
        if claim := claims.checked(question, message(question, self._catalog_for_parse()), self._embedded_one):
            return claim  # "does HJK4 consist of five steps", "is the total time of HJT9 570 seconds"
        ids = self._products_named(question)
        if len(ids) < 2 and (by_id := self._kinds_as_ids(question)) and len(self._products_named(by_id)) > 1:
            # "the opening operation for the bypass tray and for the paper cassette": two products named by kind
            answer = self._embedded(by_id)
            answer.question = question
            answer.notes.insert(0, f"the products are read from their kinds: {by_id}")
            return answer
        if len(ids) == 2 and compound.CONTRASTED.search(question) and (contrast := self._contrasted(question, ids)):
            return contrast  # "which takes longer to build, UNF7 or UTP4, and by how much"
        whole = self._embedded_one(question)
        several = len(ids) > 1 and whole.intent not in _MANY_PRODUCTS and not compound.CONTRASTED.search(question)
        halves = compound.split(question, None)
        both = self._both_halves(question, whole, halves) if halves else None  # the question parsed again only then
        if several:
            if both and all(len(set(self._products_named(h))) == 1 for h in halves):
                return both  # "what goes first on SPC2, and what's the final step on LMP7": two questions, one product each
            if each := self._each_product(question, ids) or self._each_product_as_read(question, ids):
                return each
            if not both:
                whole.text = (f"The question names {len(ids)} products ({join(ids)}); the embedded engine could not answer it "
                              "for each of them alike: ask about one product at a time.")
                whole.answerable, whole.intent = False, "ambiguous"
        return both or whole

    def _both_halves(self, question: str, whole: Answer, halves: tuple[str, str]) -> Optional[Answer]:
        said_second = halves[1]
        if not self._products_named(halves[1]):  # "... and which tool does it use": the product carried over
            halves = compound.split(question, parse(question, self._catalog_for_parse()).product)
        if halves is None or whole.intent in ("part_profile", "summed_time", "order_check"):
            return None  # "what is p72 and where does it go", "op 20 and op 30 together": one family answers both
        one = self._embedded_one(halves[0])
        step = _step_of(one)  # "step 5 of WBL3": the one step the first half found, or ""
        if step and _ITS_NUMBER.match(said_second.strip()):
            return one  # "what is it called and what's its op number": the step's answer gives its number and code
        if ((_WHICH_STEP.search(halves[0]) or (step and one.intent == "locate")) and compound.refers_back(said_second)
                and not _WHICH_STEP.search(re.sub(r"^(?:which|what)\s+one\b", "which step", said_second.strip(), flags=re.I))):
            # "which step of WBL3 is the riveting one, and how long does it take": "it" is the step the first half
            # finds, not the product (not "which op opens HBL26 and which one finishes it": a second step asked)
            if not step and not one.answerable:
                return Answer(question=question, text=f"The question asks which step (\"{halves[0]}\") and then about it; the "
                              "embedded engine could not find that one step: name it by number or operation.",
                              answerable=False, intent="ambiguous", notes=list(one.notes))
            if step:  # (an answer with no one step, "which operation takes the longest": the question as before)
                halves = (halves[0], compound.refers_back(said_second, step))
        elif step and (m := compound.STEP_SAID.search(said_second)):
            # "which steps must be done before the mounting screws are driven and what follows that step"
            halves = (halves[0], said_second[:m.start()] + step + said_second[m.end():])
        elif step and compound.BARE_ASK.match(said_second):
            # "THP7, the step where the handle gets pressed onto the pin: which tool and which part?": that step's part
            halves = (halves[0], f"{said_second.rstrip(' ?.!')} in {step}")
        two = self._embedded_one(halves[1])
        if not (one.answerable and two.answerable):
            failed = halves[1] if one.answerable else halves[0]
            said = whole.text.lower()
            # a thing the unread half asks for that the answer does not hold ("what press": no press in it)
            missing = [w for w in content_words(failed) if w not in _ASKED_ABOUT and not re.search(rf"\b{re.escape(stem(w))}", said)]
            if whole.answerable and missing and any(h.answerable and h.text == whole.text for h in (one, two)):
                # "for cm8, what press and what inspection tooling": the whole read as its one readable half
                whole.answerable, whole.intent = False, "ambiguous"
                whole.text = (f"The question asks two things (\"{halves[0]}\" and \"{halves[1]}\"); the embedded engine "
                              "can answer only one of them: ask each on its own.")
            read = one if one.answerable else two
            if (whole.answerable and read.text != whole.text and read.text not in whole.text
                    and read.intent in ("tools", "parts", "duration", "quantity", "count")):
                # "LHJ5 hooking the springs into the plate - which tool and how many springs": the whole read as the
                # half the engine could not read alone, the other half by itself
                first, second = (read, whole) if one.answerable else (whole, read)
                return Answer(question=question, text=f"{first.text} {second.text}", answerable=True, intent="two_questions",
                              entities={"questions": [first.entities, second.entities]}, queries=first.queries + second.queries,
                              evidence=first.evidence + second.evidence,
                              notes=[f"two questions in one: \"{halves[0]}\" and \"{halves[1]}\", one read with the whole"]
                              + first.notes + second.notes)
            return None  # a half the engine cannot read alone: the question as a whole, as read before
        return Answer(question=question, text=f"{one.text} {two.text}", answerable=True, intent="two_questions",
                      entities={"questions": [one.entities, two.entities]}, queries=one.queries + two.queries,
                      evidence=one.evidence + two.evidence,
                      notes=[f"two questions in one, asked one by one: \"{halves[0]}\" and \"{halves[1]}\""] + one.notes + two.notes)

    def _kinds_as_ids(self, question: str) -> Optional[str]:
        """The question with each product it names by two or more words of its kind ("the paper cassette", "the
        bypass tray" of a bypass feed tray) written as its ID, when those words name no other product; else None."""
        owners: dict[str, set[str]] = {}
        for pid, ref in self.catalog().items():
            for phrase in head_phrases(canon(ref.kind or "").split()):  # the head and words before it, in order
                if " " in phrase:
                    owners.setdefault(phrase, set()).add(pid)
        low, spans = question.lower(), []
        kinds = {canon(ref.kind or "") for ref in self.catalog().values()}
        names = set(self._catalog_for_parse().names or ()) - kinds  # the parts' and tools' names, not the kinds
        for phrase in sorted(owners, key=len, reverse=True):
            if len(owners[phrase]) != 1 or phrase in names or phrase + "s" in names:
                continue  # (the fluid needle of a fluid needle cartridge is a part, not the carbide-tip fluid needle)
            for m in re.finditer(rf"(?<![\w-]){re.escape(phrase)}s?(?![\w-])", low):
                if not any(a < m.end() and m.start() < b for a, b, _ in spans):
                    spans.append((m.start(), m.end(), next(iter(owners[phrase]))))
        if not spans or len({pid for _, _, pid in spans} | set(self._products_named(question))) < 2:
            return None  # (one named by kind, another by ID: "the folding crank handle, and what on CRH8")
        for a, b, pid in sorted(spans, reverse=True):
            question = question[:a] + pid + question[b:]
        return question

    def _products_named(self, question: str) -> list[str]:
        """The products the question names by ID, in the order it names them."""
        catalog = self._catalog_for_parse()
        found = (catalog.find(t.rstrip(".,;:")) for t in re.findall(r"[a-z0-9][a-z0-9._/-]*", message(question, catalog)))
        return list(dict.fromkeys(pid for pid in found if pid))

    def _each_product(self, question: str, ids: list[str]) -> Optional[Answer]:
        """A question about several products ("how many steps does CPL3 have, and how many does CCB8", "the last
        operation on DCH4 and on LRT2"), asked of each in turn; answered only when every one is, as the same kind of
        question about that product (else refused: an answer about one of them answers another question)."""
        catalog = self.catalog()
        asked = compound.per_product(question, ids, {pid: catalog[pid].kind for pid in ids})
        each = [self._embedded_one(q) for q in asked]
        if not all(a.answerable and a.intent == each[0].intent and _about(a) == pid for a, pid in zip(each, ids)):
            return None
        if (minus := compound.excepted(question, ids)) is not None:
            return self._compared(question, ids, asked, each, minus)
        if (compound.COMMON.search(question) and each[0].intent != "requires"  # "do CPL3 and CCB8 both use X": each
                and not compound.SUMMED.search(question)):  # "one cell for both locks, what tools in total": all of them
            return self._compared(question, ids, asked, each)
        text = " ".join(a.text for a in each)
        figures = [a.entities.get("figure") for a in each]
        if compound.SUMMED.search(question) and all(f is not None for f in figures):
            unit = " s" if each[0].intent in ("total_time", "duration") else ""
            text += f" Together: {num(sum(figures))}{unit}."
        return Answer(question=question, text=text, answerable=True, intent=each[0].intent,
                      entities={"products": ids, "questions": [a.entities for a in each]},
                      queries=[q for a in each for q in a.queries], evidence=[e for a in each for e in a.evidence],
                      notes=[f"{len(ids)} products, asked one by one: " + "; ".join(f'"{q}"' for q in asked)]
                      + [n for a in each for n in a.notes])

    def _each_product_as_read(self, question: str, ids: list[str]) -> Optional[Answer]:
        """_each_product of the question in the words the rewrites make of it ("are there any parts WPF6 and ZPF2 both
        use" is read "which parts do wpf6 and zpf2 both use"), for a question whose own words split into no like halves."""
        read = parse(question, self._catalog_for_parse()).text
        if (read == question.lower().rstrip(" ?.!") or not (compound.COMMON.search(read) or compound.EXCEPT.search(read))
                or not (each := self._each_product(read, ids))):
            return None  # (only a comparison the rewrites bring out: "are there any parts X and Y both use")
        each.question = question
        each.notes.insert(0, f"read as: {read}")
        return each

    def _contrasted(self, question: str, ids: list[str]) -> Optional[Answer]:
        """Two products compared by one figure ("which takes longer to build, UNF7 or UTP4, and by how much", "does MES9
        have more steps than CES4"): each one's figure asked on its own, then compared; None when the figure compared
        is not one of total time, steps, part numbers or tools, or either product's figure is not known."""
        low = question.lower()
        said = compound.compared_figure(low)
        if said is None:
            return None
        measure, most = said
        asked = {"time": "what is the total assembly time of {}", "steps": "how many steps does {} have",
                 "parts": "how many part numbers does {} use", "tools": "how many tools does {} use"}[measure]
        first, second = sorted(ids, key=lambda pid: low.find(pid.lower()))
        each = [self._embedded_one(asked.format(pid)) for pid in (first, second)]
        key = "numbers" if measure == "parts" else "figure"
        figures = [a.entities.get(key) if a.answerable else None for a in each]
        if any(f is None for f in figures):
            return None
        catalog = self.catalog()
        unit = " s" if measure == "time" else f" {measure.replace('parts', 'part numbers')}"
        stated = f"{cap(catalog[first].label)}: {num(figures[0])}{unit}; {catalog[second].label}: {num(figures[1])}{unit}."
        if figures[0] == figures[1]:
            verdict = "Neither: both are the same."
            yes = False
        else:
            winner = first if (figures[0] > figures[1]) == most else second
            word = {"time": "longer" if most else "less time", "steps": "more steps" if most else "fewer steps",
                    "parts": "more part numbers" if most else "fewer part numbers", "tools": "more tools" if most else "fewer tools"}[measure]
            diff = abs(figures[0] - figures[1])
            verdict = (f"{cap(catalog[winner].label)} {'takes' if measure == 'time' else 'has'} {word}, by "
                       f"{num(diff)}{unit if measure == 'time' or diff != 1 else unit[:-1]}.")
            yes = winner == first
        text = f"{stated} {verdict}"
        if re.match(r"\s*(?:does|do|is|are|has|have|will)\b", low):  # "does MES9 have more steps than CES4": yes or no first
            text = ("Yes. " if yes else "No. ") + text
        return Answer(question=question, text=text, answerable=True, intent="contrasted",
                      entities={"products": [first, second], "figures": figures, "measure": measure},
                      queries=[q for a in each for q in a.queries], evidence=[e for a in each for e in a.evidence],
                      notes=[f"2 products compared by {measure}, each asked on its own: " + "; ".join(
                          f'"{asked.format(pid)}"' for pid in (first, second))])

    def _compared(self, question: str, ids: list[str], asked: list[str], each: list[Answer], minus: Optional[str] = None) -> Optional[Answer]:
        """The tools or part numbers every one of the products has ("which tools are common to both LMP7 and SPC2"),
        or, with `minus`, those the others have and that product lacks ("which tools does KPD7 need that LCY4
        doesn't use")."""
        key = {"tools": "tools", "parts": "parts"}.get(each[0].intent)
        if key is None or not all(isinstance(a.entities.get(key), (list, dict)) for a in each):
            return None  # "which steps do they share": no list to compare
        lists = dict(zip(ids, (a.entities[key] for a in each)))  # tool names, or part numbers with their names
        catalog = self.catalog()
        noun = "tool" if key == "tools" else "numbered part"
        if minus is None:
            first, *others = lists.values()
            found = [x for x in first if all(x in other for other in others)]
            said = f"common to {join([catalog[pid].label for pid in ids])}"
        else:
            kept = [pid for pid in ids if pid != minus]
            found = list(dict.fromkeys(x for pid in kept for x in lists[pid] if x not in lists[minus]))
            said = f"of {join([catalog[pid].label for pid in kept])} that {catalog[minus].label} does not use"
        if key == "tools":
            names = found
        else:  # a number with its name in the product(s) the answer lists it for
            named = {pn: name for pid in (ids[:1] if minus is None else kept) for pn, name in lists[pid].items()}
            names = [f"{pn} {named.get(pn, '')}".strip() for pn in found]
        text = (f"No {noun} {said}." if not found
                else f"{len(found)} {noun}{'s' if len(found) != 1 else ''} {said}: {join(names)}.")
        return Answer(question=question, text=text, answerable=True, intent=f"{'common' if minus is None else 'only'}_{key}",
                      entities={"products": ids, key: found, **({"minus": minus} if minus else {})},
                      queries=[q for a in each for q in a.queries], evidence=[e for a in each for e in a.evidence],
                      notes=[f"{len(ids)} products, asked one by one and compared: " + "; ".join(f'"{q}"' for q in asked)])

    def _catalog_for_parse(self) -> Catalog:
        if self._parse_catalog is None:
            catalog = self.catalog()
            self._parse_catalog = Catalog({pid: p.kind for pid, p in catalog.items()}, self.names(), self.words())
        return self._parse_catalog

    def _embedded_one(self, question: str) -> Answer:
        parsed = parse(question, self._catalog_for_parse())
        answer = Answer(question=question, text="", answerable=False, intent=parsed.intent, entities=parsed.to_dict())
        answer.notes.extend(parsed.notes)
        try:
            self._part_question(parsed, answer)
            self._boundary_question(parsed)
            self._end_verb_names_step(parsed, answer)
            self._order_question(parsed, answer)
            self._step_asked(parsed)
            if stepclass.answer_class(self, parsed, answer) or parts.part_family(self, parsed, answer):
                return answer  # "the press-fit operations", "how many O-ring installs", "which O-rings does prv1 use"
            self._whole_product(parsed, answer)
            self._timed_step(parsed, answer)
            if parsed.product and (parts.SEVERAL_STEPS.search(parsed.message) or parts.PARTS_IN_SEVERAL.search(parsed.message)):
                parsed.intent, parsed.step = "tools_in_several", None  # "two different" names no step
            if parsed.product and parts.STEPS_WITHOUT.search(parsed.message) and parsed.intent in ("count", "step", "parts", "tools", "unknown", "which_step"):
                parsed.intent, parsed.step = "steps_without", None  # "how many steps don't list any parts"
            self._named_step(parsed, answer)
            if (parsed.intent == "several_steps" and times.ASKS_TIME.search(parsed.message)
                    and (wanted := parts.step_set(self, parsed, answer, items=False))):
                answer.intent = "summed_time"  # "the first three steps of TFU2 on one station, how much time in total"
                times.summed_steps(self, wanted, self.product(parsed, answer), answer)
                return answer
            if parsed.intent in ("tools", "parts", "several_steps", "unknown", "step", "ambiguous", "process") and (wanted := parts.step_set(self, parsed, answer)):
                answer.intent = "step_set"  # "which tools are needed across ops 80 to 110", "just ops 10, 20 and 30"
                parts.step_set_items(self, parsed, answer, wanted)
                return answer
            answer.intent = parsed.intent
            if self._leave_out(parsed, answer):
                return answer
            HANDLERS[parsed.intent](self, parsed, answer)
        except Unanswerable as exc:
            # A refusal names no part: echoing a part number back would read as an answer about it.
            answer.text = exc.text if exc.answerable else PART_ID.sub("that part", exc.text)
            answer.answerable = exc.answerable
        if not answer.answerable and parsed.intent in ("unknown", "locate") and _HOW_DONE.search(parsed.text):
            return self._how_done(parsed, answer)
        return answer

    def _how_done(self, parsed: Parsed, answer: Answer) -> Answer:
        """"When the diaphragm goes on, which way up does it have to sit?", "how should I hold the connector when
        blowing it off": how a step is done is what its instruction says; the one step the words name, its
        instruction quoted (refused as before when no step, or no instruction beyond its name)."""
        text = re.sub(r"\b(?:which\s+way(?:\s+up|\s+round|\s+around)?|in\s+what\s+(?:way|direction|orientation|position)|what\s+(?:way|direction|"
                      r"orientation|position)|how\s+(?:should|must|do|does|is|are|far|deep|tight)|far|deep|tight|hold|held|point|pointing|"
                      r"sit|sits|up|down|face|facing|orientation|direction|supposed|final|last|first)\b", " ", parsed.text)
        found = Answer(question=answer.question, text="", answerable=False, intent="how_done", entities=dict(answer.entities))
        try:
            product = self.product(parsed, found)
            words = self.loose_words(text, product)
            st = self.located(words, product, found, text) if words else None
        except Unanswerable:
            return answer
        if st is None or len((st.description or "").split()) <= len(st.operation.split()) + 2:
            return answer
        from assemplanner.knowledge.qa.render import describe, step_evidence

        found.entities["step"] = {"index": st.index, "iri": st.iri, "operation": st.operation}
        found.evidence.extend(step_evidence(st))
        found.text = describe(st, product, lead=f"How it is done is what the instruction of step {st.index} of {product.label} says:")
        found.answerable = True
        found.notes = answer.notes + found.notes
        return found

    def _leave_out(self, parsed: Parsed, answer: Answer) -> bool:
        """A step the question leaves out ("not counting the pressure test, what's the last operation", "the total
        work content if you leave out the continuity test", "how many steps, leaving out the leak check"): left
        out of a step count, a total time, the first or last step, or a product's tool or part list; any other
        question that leaves something out is refused, never answered as if it left nothing out. True when answered here."""
        if not parsed.left_out or parsed.intent in ("unsupported", "rejected", "ambiguous", "unknown"):
            return False
        product = self.product(parsed, answer)
        lists = parsed.intent in ("tools", "parts", "needs") and parsed.step is None
        if lists and parts.names_item(self, product, parsed.left_out, answer):
            return False  # a tool or part left out of the list (parts.py)
        steps = self._steps_named(parsed.left_out, product)
        if not steps:
            raise Unanswerable(f"\"{parsed.left_out}\" names no tool, part or step of {product.label}, so it cannot be left out.")
        outline = self.outline(product, answer)
        kept = [s for s in outline if s.index not in steps]
        said = join([f"step {s.index} ({s.operation})" for s in outline if s.index in steps])
        answer.notes.append(f"left out, as the question asks: {said}")
        ref = parsed.step
        if lists:
            parsed.skip_steps = set(steps)
            return False
        if parsed.intent == "count" and parsed.counted in (None, "steps") and ref is None:
            answer.text = f"{cap(product.label)} has {len(outline)} steps; leaving out {said}, {len(kept)}."
            answer.answerable = True
            return True
        if parsed.intent == "total_time" and ref is None:
            rows = self.select(answer, TIMES_QUERY, prod=node(product.iri))
            timed = {int(r["index"].value): float(r["dur"].value) for r in rows}
            if any(s.index not in timed for s in kept):
                raise Unanswerable(f"The document does not state a time for every step of {product.label}.")
            total = sum(timed[s.index] for s in kept)
            answer.text = (f"Leaving out {said}, the steps of {product.label} add up to {num(total)} s "
                           f"(all {len(outline)} steps: {num(sum(timed.values()))} s).")
            answer.answerable = True
            return True
        first = ref is not None and ref.kind == "index" and ref.value == 1 and re.search(r"\b(?:first|start|begin|open)", ref.text or "")
        if parsed.intent == "step" and ref is not None and not ref.relation and (ref.kind == "last" or first) and kept:
            parsed.step = StepRef("index", (kept[0] if first else kept[-1]).index, ref.text)  # the first or last of the others
            return False
        raise Unanswerable(f"The question leaves out {said}; the embedded engine leaves a step out only of a step count, "
                           "a total time, the first or last step and a product's tool or part list.")

    def _steps_named(self, phrase: str, product: ProductRef) -> list[int]:
        """The steps of the product a phrase names ("the pressure test", "op 70", "step 3"), as the grammar finds them."""
        named: list[int] = []
        for one in left_out_items(phrase):  # "the glue step and the test"
            found = self._embedded_one(f"which step of {product.id} is {one}").entities
            steps = [found["step"]["index"]] if "index" in found.get("step", {}) else list(found.get("steps") or [])
            if not steps:
                return []
            named += [i for i in steps if i not in named]
        return named

    def _part_question(self, parsed: Parsed, answer: Answer) -> None:
        """A question about one part number and nothing else is about that part (partinfo.py)."""
        if claim := partinfo.NAME_CLAIM.match(parsed.text):
            # "is p203 the valve body", "is it correct that p9002 is the lever handle": the part's name, yes or no
            parsed.intent, parsed.step = "part_profile", None
            answer.entities["part_number"], answer.entities["claimed_name"] = claim.group(1), claim.group(2).strip()
            return
        takes = parsed.intent in partinfo.TAKES_OVER or (
            parsed.intent in ("which_step", "step") and partinfo.ALSO_ABOUT_PART.search(parsed.text))
        if not takes or (parsed.step is not None and parsed.step.kind != "name"):
            return
        ids = _part_numbers(parsed.text)
        catalog = self.catalog()
        product_words = set().union(*(own_words(p) for p in catalog.values()))
        ids -= {pid.lower() for pid in catalog}
        name_words: set[str] = set()
        if len(ids) == 1:
            rows = self.select(answer, PROFILE_QUERY, pn=next(iter(ids)))
            name_words = {w for r in rows if r.get("name") for w in canon(r["name"].value).split()}
        pn = partinfo.part_question(parsed.text, ids, product_words, name_words)
        if pn is not None:
            parsed.intent = "part_profile"
            parsed.step = None
            answer.entities["part_number"] = pn

    def _boundary_question(self, parsed: Parsed) -> None:
        """"Which operations have no predecessor", "what can start straight away": the steps that wait for nothing."""
        if parsed.intent in ("unsupported", "rejected", "ambiguous", "part_profile", "catalog", "order_check", "end_check"):
            return
        if parsed.intent == "count" and parsed.counted != "steps":
            return  # "how many ops on prv1 have no predecessor" is answered by those steps, counted
        for intent in ("start_steps", "end_steps"):
            if grammar.cue(intent).search(parsed.text):
                parsed.intent, parsed.step = intent, None
                return

    def _end_verb_names_step(self, parsed: Parsed, answer: Answer) -> None:
        """"When they close up the gear cover", "closing the gear cover": a verb the grammar reads as the
        end of the process names the step whose operation it starts ("Close gear cover") when the rest names it too."""
        ref = parsed.step
        if ref is None or ref.kind not in ("last", "index") or not re.fullmatch(r"[a-z]+(?:\s+(?:up|out|off))?", ref.text):
            return
        if re.search(r"\b(?:last|final|first|finally|lastly|initially)\b", ref.text):
            return
        if (product := self.product_or_none(parsed, answer)) is None:
            return
        exclude = own_words(product)
        found, words = find_step(parsed.text, self.outline(product, answer), exclude)
        verb = ref.text.split()[0]
        if (_names_one(found, words)
                and len(words) >= 2 and word_match(verb, canon(found[0].operation).split()[0])):
            index = found[0].index
        elif (len(loose := self.loose_words(parsed.text, product)) >= 3
              and (st := self.located(loose, product, answer, parsed.text))):
            index, words = st.index, loose  # "closing the cable exit": Seal cable exit, whose words are all there
        else:
            return
        step = next(s for s in self.outline(product, answer) if s.index == index)
        parsed.step = StepRef("index", index, " ".join(words), ref.relation)
        answer.notes.append(f"\"{ref.text}\" names step {index} ({step.operation}), not the end of the process")

    def product_or_none(self, parsed: Parsed, answer: Answer) -> Optional[ProductRef]:
        """The question's product, or None where it names none (a stage that only refines the parse leaves the
        refusal to the question's handler)."""
        try:
            return self.product(parsed, answer)
        except Unanswerable:
            return None

    def _step_asked(self, parsed: Parsed) -> None:
        """A question the grammar did not read that asks which step ("which step puts the nozzle on",
        "where do the bearings get pressed in") is a step to find by its loose words (locate.py)."""
        if parsed.intent == "unknown" and parsed.step is None and grammar.cue("asks_step").search(parsed.text):
            parsed.intent = "locate"

    def _whole_product(self, parsed: Parsed, answer: Answer) -> None:
        """"What tools does CRS7 need, from the first step to the last", "all the tools an operator would handle
        during the build", "every part number on the dbk2 caliper": the parts or tools of the whole product. A
        quantifier alone ("all", "every") yields to words that name a step ("all parts for the pressing", "step 3")."""
        if parsed.intent not in ("parts", "tools") or (parsed.step is not None and re.search(r"\d", parsed.step.text)):
            return
        if grammar.cue("whole_product").search(parsed.text):
            parsed.step = None
            answer.notes.append("read as the whole product (every step)")
            parsed.whole = True
            return
        if parsed.step is not None or not grammar.cue("every_item").search(parsed.text) or _ONE_STEP.search(parsed.text):
            return
        if (product := self.product_or_none(parsed, answer)) is None:
            return
        exclude = own_words(product)
        scope = set(grammar.tables()["product_scope"])
        specific = [w for w in content_words(parsed.text, exclude) if w not in scope and stem(w) not in scope]
        found, words = find_step(parsed.text, self.outline(product, answer), exclude)
        named = _names_one(found, words)
        # a word naming work ("all parts for the pressing") asks about a step, unless no step's words hold it
        # ("a new hire is stocking the bench ... the complete list of tools", "purchasing rang: every part number")
        fields = {f for st in self.step_profiles(product, answer) for f in locate._field_words(st)}
        work = [w for w in specific if re.search(r"(?:ing|ion|ions|ment|ments)$", w) and any(word_match(w, f) for f in fields)]
        if not named and not work:
            answer.notes.append("read as the whole product: no words of the question name one of its steps")
            parsed.whole = True

    def _timed_step(self, parsed: Parsed, answer: Answer) -> None:
        """"Cycle time for bolting the cyl cover": a total-time question whose words name one step asks for that step's time."""
        if parsed.intent != "total_time" or parsed.step is not None:
            return
        if (product := self.product_or_none(parsed, answer)) is None:
            return
        outline = self.outline(product, answer)
        found, words = find_step(parsed.text, outline, own_words(product))
        if not _names_one(found, words):
            loose = self.loose_words(parsed.text, product)
            st = self.located(loose, product, answer, parsed.text) if len(loose) >= 2 else None
            if st is None:
                return
            found, words = [s for s in outline if s.index == st.index], loose
        parsed.intent, parsed.step = "duration", StepRef("index", found[0].index, " ".join(words))
        answer.notes.append(f"the time of step {found[0].index} ({found[0].operation}), which the question names")

    def located(self, words: list[str], product: ProductRef, answer: Answer, text: str = "") -> Optional[StepData]:
        """The one step of the product the loose words name (locate.py), None; two alike are refused."""
        steps = self.step_profiles(product, answer)
        tie = None
        try:
            found = locate.locate(words, steps, text)
        except locate.Tie as exc:
            found, tie = None, exc
        # a kind word kept because a step's names hold it ("the ball" of the tripod ball head) may name the product
        # after all ("controller - when does the battery go in"): the words without it
        kind = set(canon(product.kind).split())
        fewer = [w for w in words if w not in kind]
        if found is None and fewer and len(fewer) < len(words):
            try:
                found = locate.locate(fewer, steps, text)
            except locate.Tie:
                found = None
        if found is None and tie is not None and (st := locate.by_figure(tie.steps, text)) is not None:
            found = locate.Located(st, words, 0.0)  # "where 12-14 N-m goes onto the bonnet": the step whose instruction says so
        if found is None and tie is not None:
            listed = join([f"step {s.index} ({s.operation})" for s in tie.steps])
            raise Unanswerable(f"\"{' '.join(words)}\" could mean {listed} of {product.label}; say which step.") from None
        if found is not None:
            answer.notes.append(f"the step is the one of {product.id} whose words fit \"{' '.join(words)}\" best "
                                f"(named by {' '.join(found.words)})")
            answer.entities["step_words"] = words
        return found.step if found else None

    def loose_words(self, text: str, product: ProductRef) -> list[str]:
        """The question's words that may name a step: not grammar, not the product's, not scope words."""
        ignore = set(grammar.tables()["product_scope"]) | set(grammar.tables()["locate_ignore"]["words"])
        if product.id not in self._heads:
            profiles = self.step_profiles(product, Answer(question=text, text="", answerable=False, intent="locate"))
            names = [canon(n).split() for st in profiles for n in [st.operation] + [u.name for u in st.usages if u.name] if canon(n)]
            self._heads[product.id] = ({n[-1] for n in names} - _ROLE_HEADS, {w for n in names for w in n})
        heads, named = self._heads[product.id]
        # a kind's word standing alone where a step's operation or part holds it names that thing ("put the ball
        # into the socket" on the tripod ball head: "Insert ball stud"), not the product
        exclude = own_words(product, text) - _alone(canon(product.kind).split(), canon(text).split(), product.id.lower(), named)
        # a scope word that is what one of the product's steps works on ("the handle" of "Fit lid handle") stays
        return [w for w in content_words(text, exclude) if w in heads or (w not in ignore and stem(w) not in ignore)]

    def step_profiles(self, product: ProductRef, answer: Answer) -> list[StepData]:
        """Every step of the product with its parts, tools and description (one query, cached)."""
        if product.id not in self._profiles:
            steps = self.subgraphs(answer, PRODUCT_STEPS_QUERY, prod=node(product.iri), graph=product.graph)
            self._profiles[product.id] = steps
        return self._profiles[product.id]

    def _order_question(self, parsed: Parsed, answer: Answer) -> None:
        """A question about the order of steps the grammar did not read as one ("which ops feed directly into
        bolt blade", "immediate predecessors of route wiring", "op 80 - its direct predecessors"): its
        direction from the order words (order.py), its step by number, code or loose words (locate.py).
        Either unclear: refused, since answering with the step itself would answer another question."""
        self._timing_clause(parsed, answer)
        text = _PENULTIMATE.sub(" ", parsed.text)  # "the step before last" names a step
        if parsed.product in self.catalog():
            # an order word of the product's kind says no direction ("snatch blocks snb4: what comes last"); blanked, positions kept
            kind = set(canon(self.catalog()[parsed.product].kind).split())
            # ("feed into" stays an order word even of the feed dog carrier)
            text = re.sub(r"[a-z0-9-]+(?!\s+(?:directly\s+|straight\s+|right\s+)?(?:into|to)\b)",
                          lambda m: " " * len(m.group(0)) if (m.group(0) in kind or m.group(0).rstrip("s") in kind)
                          and (order.words_pattern().fullmatch(m.group(0)) or _ORDER_WORDS.fullmatch(m.group(0))) else m.group(0), text)
        if parsed.step is not None and parsed.step.relation:
            # The grammar read a direction; order words that say only the other one make it unsure.
            at = order.mention_at(text, parsed.step.text)
            if at >= 0:  # the step's own words say no direction ("before the corner block gets bolted on")
                end = text.find(parsed.step.text) + len(parsed.step.text)
                text = text[:at] + " " * max(0, end - at) + text[max(at, end):]
            said = order.votes(text, at)
            want = "previous" if parsed.step.relation in ("previous", "before_all") else "next"
            if said and len(said) > 1:
                raise Unanswerable("The question's words point both before and after the step; ask, e.g., "
                                   "\"what comes before step 8\" or \"which steps follow step 8\".")
            if said and want not in said:
                # "which later operations end up waiting on it": every order word says after, whatever cue the grammar took
                direction = said.pop()
                parsed.step.relation = transitive(direction, text)
                answer.notes.append(f"read as the steps {'before' if direction == 'previous' else 'after'} {parsed.step.text}")
            self._step_said_before(parsed, answer)
            return
        if parsed.intent not in ("step", "which_step", "unknown") or not _ORDER_WORDS.search(text):
            return
        unread = Unanswerable("The question asks about the order of the steps in words the engine does not read "
                              "reliably; ask, e.g., \"what comes before step 8\" or \"which steps follow the "
                              "pressing, up to the end\".")
        anchor = parsed.step
        if anchor is not None and anchor.kind != "name":
            at = text.find(anchor.text)
        else:
            product = self.product(parsed, answer)
            unordered = order.words_pattern().sub(" ", text)
            words = self.loose_words(unordered, product)
            # the question's own words, grammar words too: "into Install spring assembly" is not "Install spring seat"
            found, named = find_step(unordered, self.outline(product, answer), own_words(product))
            context = parsed.message.replace(parsed.text, " ") if parsed.message and len(parsed.message) > len(parsed.text) + 10 else ""
            if one_operation(found):
                index = found[0].index
            elif words and (st := self.located(words, product, answer, text)):
                index, named = st.index, words
            elif context and (st := self._context_step(context, product, answer)):
                # "RDK2 tech just greased the washers. What's the very next operation he does?": the step the
                # message's other sentence names
                index, named = st.index, []
                answer.notes.append(f"the step is the one the message names: step {st.index} ({st.operation})")
            else:
                raise unread
            at = min((m.start() for w in named if (m := re.search(rf"\b{re.escape(w)}", text))), default=-1)
            anchor = StepRef("index", index, " ".join(named))
            # the step's own words say no direction ("wiring the terminal block": block is no order word here)
            op_words = canon(next(s.operation for s in self.outline(product, answer) if s.index == index)).split()
            text = re.sub(r"[a-z0-9-]+", lambda m: " " * len(m.group(0)) if any(word_match(m.group(0), o) for o in op_words)
                          else m.group(0), text)
        direction = order.direction(text, at if at >= 0 else None)
        if direction is None:
            raise unread
        parsed.step = StepRef(anchor.kind, anchor.value, anchor.text, transitive(direction, text))
        parsed.intent = "step"
        answer.notes.append(f"read as the steps {'before' if direction == 'previous' else 'after'} {anchor.text}")

    def _timing_clause(self, parsed: Parsed, answer: Answer) -> None:
        """"How long is snugging the bonnet down before it's torqued", "what tool for the cover before it gets
        screwed": a clause that says when the step happens, about the thing it works on, is no order question; the
        step is the one the other words name."""
        ref = parsed.step
        if ref is None or ref.kind != "name" or ref.relation not in ("previous", "next"):
            return
        clause = re.search(rf"\s*,?\s*\b(?:before|after|until|till|once)\s+(?:the\s+|a\s+|an\s+|its\s+)?{re.escape(ref.text.strip(' ,;'))}\b[^,]*", parsed.text)
        if clause is None:
            return
        head = parsed.text[:clause.start()]
        pronoun = re.match(r"(?:it|they|this|that)\b", ref.text) and parsed.intent in ("duration", "tools", "parts", "quantity", "role")
        # "the step where the bonnet gets snugged down before torquing": the step the words before the clause describe
        described = (re.search(r"\b(?:where|in\s+which|has\s+me|have\s+us|have\s+me)\s+(?:\w+\s+){0,3}\w+(?:ing|ed|s)\b", head)
                     and (product := self.product_or_none(parsed, answer)) is not None and len(self.loose_words(head, product)) >= 2)
        if not (pronoun or described):
            return
        parsed.text = (parsed.text[:clause.start()] + parsed.text[clause.end():]).strip()
        parsed.step = None
        answer.notes.append(f"\"{clause.group(0).strip(' ,')}\" says when the step is done; the step is the one the other words name")

    def _step_said_before(self, parsed: Parsed, answer: Answer) -> None:
        """"He wants to grease the drag stack and asked what has to be finished before he's allowed to do that", "the
        filler cap goes on at op 60. What has to be finished before that": an order question whose step is a word
        that refers back is about the step the rest of the message names (none found: left to be refused)."""
        ref = parsed.step
        if (ref is None or ref.kind != "name" or not ref.relation or not _REFERS_BACK.match(ref.text) or not parsed.message
                or parsed.intent not in ("step", "which_step", "unknown")):
            return  # ("what tool snugs up the sleeve before it gets torqued": "it" is the sleeve, the question a tool's)
        product = self.product_or_none(parsed, answer)
        if product is None:
            return
        st = self._context_step(parsed.message.replace(ref.text, " "), product, answer)
        if st is None:
            return
        # the rest of the message may say how far ("He wants every earlier operation, not just the last one")
        parsed.step = StepRef("index", st.index, ref.text, transitive(ref.relation, parsed.message))
        answer.notes.append(f"\"{ref.text}\" is the step the message names: step {st.index} ({st.operation})")

    def _context_step(self, context: str, product: ProductRef, answer: Answer) -> Optional[OutlineStep]:
        """The one step a message's other words name: by number or code, by its operation's words, or by its loose
        words (order words left out), None when no one step."""
        context = order.words_pattern().sub(" ", context)
        outline = self.outline(product, answer)
        if m := re.search(r"\b(op|operation|step)\s*(\d+)\b", context):
            try:
                return sequence.step_named(self, m.group(0), product, answer, context)
            except Unanswerable:
                return None
        found, _ = find_step(context, outline, own_words(product))
        if not one_operation(found) and (loose := self.loose_words(context, product)):
            st = self.located(loose, product, answer, context)
            found = [s for s in outline if s.index == st.index] if st else []
        return found[0] if found and one_operation(found) else None

    def _named_step(self, parsed: Parsed, answer: Answer) -> None:
        """A step the question names only by its operation's words ("the piston mounting"), found in the product's own steps.

        Only for questions about one step; a question that could mean two different
        operations is refused rather than answered for one of them.
        """
        if parsed.intent == "attribute":
            return self._attribute(parsed, answer)
        if parsed.step is not None or parsed.intent not in _STEP_INTENTS or parsed.whole:
            return
        try:
            product = self.product(parsed, answer)
        except Unanswerable:
            return  # the handler says what is missing
        exclude = own_words(product, parsed.text)
        outline = self.outline(product, answer)
        found, words = find_step(parsed.text, outline, exclude)
        scope = set(grammar.tables()["product_scope"])
        asked = canon(parsed.text).split()
        if found and one_operation(found) and words and all(w in locate.BARE_JOINING for w in words) and not PART_NUMBER.search(parsed.text) and not any(
                w in asked for st in found for w in canon(st.operation).split() if w not in words):
            # "which components get fitted on bsv3" names no step, not "Fit bypass fitting" ("how long to mount the
            # pulley" does name "Mount pulley", though the pulley is the product's word too)
            found, words = [], []
        if found and one_operation(found) and words and all(locate._word_type(w) != "other" for w in words):
            # named by its operation's verb alone ("what do you use to screw the wax element into the inlet" is not
            # "Screw on bonnet" when the wax element and the inlet are another step's words): the step the other words
            # name, or none
            profile = {st.index: st for st in self.step_profiles(product, answer)}[found[0].index]
            fields = [f for _, fw in locate._fields(profile) for f in fw]
            others = [w for w in content_words(parsed.text, exclude) if w not in words and w not in scope
                      and stem(w) not in scope and w not in locate.BARE_JOINING]
            missing = [w for w in others if not any(word_match(w, f) for f in fields)]
            if len(missing) >= 2:
                st = self.located(self.loose_words(parsed.text, product), product, answer, parsed.text)
                if st is not None and st.index != found[0].index:
                    found, words = [s for s in outline if s.index == st.index], others
                elif st is None and sum(any(word_match(w, f) for p in self.step_profiles(product, answer) if p.index != found[0].index
                                            for f in locate._field_words(p)) for w in missing) >= 2:
                    # two of the other words are other steps' ("the ball is set down on the seat" is not "Mark setting"):
                    # neither step is named for sure
                    found, words = [], []
        if not found and (m := _STEP_USING.search(parsed.text)):
            found, words = self._step_using(m.group(0), product, answer), [m.group(0)]
        # "MGH2, setting the square stop - how long": a time asked of the step the message names
        bare = parsed.intent == "duration" and not content_words(parsed.text, exclude | scope)
        if not found and (_BACK_REFERENCE.search(parsed.text) or bare) and parsed.message and len(parsed.message) > len(parsed.text) + 10:
            # "the worm shaft goes in early on. How much time is allowed for that?": the step the context names by its
            # operation's words ("that" may also be the product: "I'm setting up the cm13 cell. Which tools have to be there?")
            context = parsed.message.replace(parsed.text, " ")
            named, context_words = find_step(context, outline, exclude)
            if (not one_operation(named) and _BACK_REFERENCE.search(parsed.text)
                    and (loose := self.loose_words(context, product)) and len(loose) >= 2):
                # "she's at the step where the little ball and its spring drop into the lever bore": the step the
                # context's words describe
                st = self.located(loose, product, answer, context)
                named, context_words = ([s for s in outline if s.index == st.index], loose) if st else (named, context_words)
            if one_operation(named):
                found, words = named, context_words
                said = _BACK_REFERENCE.search(parsed.text)
                answer.notes.append(f"\"{said.group(0) if said else parsed.text}\" is about the step the message names: {named[0].operation}")
        left = content_words(parsed.text, exclude)
        specific = [w for w in left if w not in scope and stem(w) not in scope and w not in locate.BARE_JOINING]
        if not found and 0 < len(specific) <= 3:
            # Words of one step's description, tool or parts ("the riveting" of "Attach lid hinge: rivet the ...").
            hits = features.feature_matches(self, answer, " ".join(specific), product)
            by_index = {s.index: s for s in outline}
            # "when we put the ball into the socket": not "Grease ball socket", whose work joins nothing
            hits = [h for h in hits if not ((st := by_index.get(h["index"])) and locate.other_verb(st.operation, st.op_type, parsed.text))]
            if len({h["index"] for h in hits}) == 1 and hits[0]["how"] != "operation type":
                found, words = [s for s in outline if s.index == hits[0]["index"]], specific
                answer.notes.append(f"the step is the one of {product.id} whose {hits[0]['how']} names {' '.join(specific)}")
        if not found and specific and (st := self.located(self.loose_words(parsed.text, product), product, answer, parsed.text)):
            found, words = [s for s in outline if s.index == st.index], specific
        if (not found and specific and not (parsed.intent == "duration" and _names_work(specific))
                and not _PART_NUMBER_OF.search(parsed.text)  # "the part number for the pressure gauge": that thing's
                and self._filler(specific, parsed.text, product, answer)):
            # (a duration of work no step does is no total: "how long does the leak test take" on a product without one)
            # "which tooling is specified in the work instruction for spd7": words no step of the product
            # uses, none of them naming work ("painting", "the X step"), say nothing about a step.
            answer.notes.append(f"not read as a step: {' '.join(specific)} (no step of {product.id} uses these words)")
            left = [w for w in left if w not in specific]
            specific = []
        if not found:
            if parsed.intent in ("parts", "tools") and specific:
                # "what parts does the painting of la2 need": not the parts of the whole product
                raise Unanswerable(f"No step of {product.label} is called or described as \"{' '.join(left)}\".")
            # (the product's own kind is no step word: "the leaf stage clip LFC31")
            if _ONE_STEP.search(parsed.text.replace((product.kind or "\0").lower(), " ")) and parsed.intent in ("parts", "tools", "role"):
                # "the tools of the step with p2574" is not the tools of the whole product
                raise Unanswerable(f"The question names a step of {product.label} that none of its steps matches; say which step (by number or operation).")
            if parsed.intent == "duration":
                if left:
                    raise Unanswerable(f"No step of {product.label} is called or described as \"{' '.join(left)}\".")
                parsed.intent = "total_time"
            elif parsed.intent == "step":
                raise Unanswerable(
                    f"No step of {product.label} is called or described as \"{' '.join(left)}\"." if left
                    else f"The question does not say which step of {product.label} it means."
                )
            return
        if len({canon(s.operation) for s in found}) > 1:
            # "where the motor wires get crimped": "motor" is in two operation names, but all the words fit one step
            st = self.located(self.loose_words(parsed.text, product), product, answer, parsed.text) if specific else None
            if st is None:
                listed = join([f"step {s.index} ({s.operation})" for s in found])
                raise Unanswerable(f"\"{' '.join(words)}\" could mean {listed} of {product.label}; say which step.")
            found, words = [s for s in outline if s.index == st.index], specific
        kind = canon(product.kind).split()
        if len(found) == 1 and (loose := self.loose_words(parsed.text, product)) and (
                specific or (set(loose) - set(words)) & set(kind[:-1])):
            # (the kind's words used for a step's things count: "the ball is set down on the seat" of the ball-seat
            # valve; its head is the product: "lift to test the valve")
            # Named by an operation word, the step must not be asked doing other work ("which tool laser-marks the serial
            # number on the housing" is not "Load housing") nor with another step's object ("when the diaphragm is laid
            # onto the stem assembly" is not "Install stem assembly"): the step all the words fit is meant, or none
            profiles = self.step_profiles(product, answer)
            profile = next((s for s in profiles if s.index == found[0].index), None)
            # (the kind's head is the product itself: "lift to test the valve" of a relief valve)
            if profile is not None and (locate.other_work(loose, profile)
                                        or locate.other_steps_word([w for w in loose if w not in kind[-1:]], profile, profiles)):
                st = self.located(loose, product, answer, parsed.text)
                if st is None:
                    raise Unanswerable(f"No step of {product.label} is called or described as \"{' '.join(loose)}\".")
                found, words = [s for s in outline if s.index == st.index], loose
        if len(found) > 1:
            found = [self._one_of(found, parsed.text, parsed, product, answer)]
        parsed.step = StepRef("index", found[0].index, " ".join(words))
        answer.entities["step_words"] = words

    def _one_of(self, steps: list[OutlineStep], phrase: str, parsed: Parsed, product: ProductRef, answer: Answer) -> OutlineStep:
        """Of several steps of one operation ("Press-fit" in steps 3, 5, 7), the one the phrase counts to ("the last
        O-ring") or the rest of the question describes clearly better ("the large O-ring"); none is guessed."""
        pick = _counted_to(phrase, len(steps))
        if pick is None:
            profiles = {st.index: st for st in self.step_profiles(product, answer)}
            st = locate.told_apart(self.loose_words(parsed.text, product),
                                   [profiles[s.index] for s in steps if s.index in profiles], parsed.text)
            pick = next((i for i, s in enumerate(steps) if st is not None and s.index == st.index), None)
        listed = ", ".join(str(s.index) for s in steps)
        if pick is None:
            raise Unanswerable(f"{cap(product.label)} does \"{steps[0].operation}\" in steps {listed}; say which step.")
        answer.notes.append(f"steps {listed} are all \"{steps[0].operation}\"; step {steps[pick].index} is the one the "
                            "question counts to or describes")
        return steps[pick]

    def _filler(self, words: list[str], text: str, product: ProductRef, answer: Answer) -> bool:
        """Whether the words are context, not a step: none is in the product's vocabulary, none names work
        (a gerund or action noun: "the painting", "calibration"), and the question names no step ("the X step")."""
        if _ONE_STEP.search(text) or re.search(r"\b(?:during|while|when)\b", text):
            return False
        vocab = {w for st in self.step_profiles(product, answer)
                 for field in [st.operation, st.description or "", *st.tools, *(u.name for u in st.usages)]
                 for w in canon(field).split()}
        for w in words:
            if re.search(r"(?:ing|ion|ions|ment|ments|age)$", w) or any(word_match(w, v) for v in vocab):
                return False
        return True

    def _attribute(self, parsed: Parsed, answer: Answer) -> None:
        """"What is the X of P": X names one of P's steps (then it is that step), or something no document states."""
        parsed.intent = "unsupported"
        if (product := self.product_or_none(parsed, answer)) is None:
            return
        exclude = own_words(product)
        found, words = find_step(parsed.feature or "", self.outline(product, answer), exclude)
        head = (canon(parsed.feature or "").split() or [""])[-1]
        # the step itself only when the phrase ends with its name ("the pull test load" is the load, not the step)
        if one_operation(found) and any(word_match(head, w) for w in words):
            parsed.intent = "step"
            parsed.step = StepRef("index", found[0].index, " ".join(words))

    def select(self, answer: Answer, sparql: str, **bindings: Any) -> list[dict[str, Term]]:
        rows = self.kb.select(sparql, **bindings)
        answer.queries.append(QueryRun(sparql, bindings, len(rows)))
        return rows

    def product(self, parsed: Parsed, answer: Answer) -> ProductRef:
        catalog = self.catalog()
        if parsed.product:
            product = catalog[parsed.product]
        elif parsed.unknown_product:
            raise Unanswerable(f"{parsed.unknown_product} is not in the knowledge base.")
        elif len(catalog) == 1:
            product = next(iter(catalog.values()))
        elif ((owner := self._part_owner(parsed, answer)) or (owner := self._operation_owner(parsed, answer))
              or (owner := self._operation_name_owner(parsed, answer)) or (owner := self._names_owner(parsed, answer))):
            product = catalog[owner]
        elif not catalog:
            raise Unanswerable("The knowledge base is empty: ingest process documents first (assemplanner kb ingest).")
        else:
            ids = sorted(catalog, key=natural)
            some = ", ".join(ids[:6]) + (", ..." if len(ids) > 6 else "")
            raise Unanswerable(
                f"The question names no product the knowledge base knows (it has {len(catalog)} products: {some})."
            )
        answer.entities["product"] = {"id": product.id, "kind": product.kind, "iri": product.iri}
        return product

    def _step_using(self, phrase: str, product: ProductRef, answer: Answer) -> list[OutlineStep]:
        """"The step that uses p2563", "the one with the torque wrench": the one step of the product that names it."""
        m = re.match(r"^(?:(?:the\s+)?(?:step|operation|one|task|stage)\s+)?(?:that|which|where|with|using|in\s+which)\s+"
                     r"(?:(?:uses?|needs?|requires?|has|have|involves?|is\s+used|are\s+used|gets?|installs?|fits?)\s+)?(?:the\s+|a\s+|an\s+)?(.+)$", phrase)
        if not m:
            return []
        hits = features.feature_matches(self, answer, m.group(1), product)
        steps = {h["index"] for h in hits}
        if len(steps) != 1:
            return []
        answer.notes.append(f"the step is the one of {product.id} that names {m.group(1)}")
        return [s for s in self.outline(product, answer) if s.index in steps]

    def _part_owner(self, parsed: Parsed, answer: Answer) -> Optional[str]:
        """The one product whose steps use every part number the question names ("which step is p2574 needed for"), or None."""
        tokens = _part_numbers(parsed.text)
        if not tokens:
            return None
        owners: Optional[set[str]] = None
        catalog = self.catalog()
        for tok in sorted(tokens):
            rows = self.select(answer, PART_OWNERS_QUERY, pn=tok)
            found = {r["pid"].value for r in rows if r["pid"].value in catalog and r["g"].value == catalog[r["pid"].value].graph}
            owners = found if owners is None else owners & found
        if owners and len(owners) == 1:
            owner = next(iter(owners))
            answer.notes.append(f"the question names no product; only {owner} uses {join(sorted(tokens))}")
            return owner
        if owners:
            raise Unanswerable(f"That part is used by {join(sorted(owners, key=natural))}; say which product you mean.")
        return None

    def _operation_name_owner(self, parsed: Parsed, answer: Answer) -> Optional[str]:
        """The one product with a step whose whole operation name (two words or more) the question writes, quoted
        or not ("does \"Roll in lens gasket\" have to wait until ..."), or None."""
        text = f" {canon(parsed.question)} "
        owners = {}
        for pid, ref in self.catalog().items():
            for st in self.outline(ref, answer):
                name = canon(re.sub(r"^op\s*\d+\s+", "", st.operation, flags=re.I))
                if len(name.split()) >= 2 and f" {name} " in text:
                    owners.setdefault(pid, st.operation)
        if len(owners) != 1:
            return None
        pid, op = next(iter(owners.items()))
        answer.notes.append(f"the question names no product; only {pid} has a step \"{op}\"")
        return pid

    def _names_owner(self, parsed: Parsed, answer: Answer) -> Optional[str]:
        """The one product that has every part and tool name the question writes, when it names no product
        ("spring needed before end caps?", "how many guide rollers"), or None. Not for a product's tools or parts:
        "which tools does the kettle body need" names a part where a product belongs, and is refused."""
        if parsed.intent in ("tools", "parts", "needs", "process", "total_time") and parsed.step is None:
            return None
        text = f" {canon(parsed.text)} "

        def said(name: str) -> bool:
            return any(f" {n} " in text for n in (name, name + "s", name[:-1] if name.endswith("s") else name))

        names = {}
        for pid, ref in self.catalog().items():
            names[pid] = {canon(n) for st in self.step_profiles(ref, answer)
                          for n in [*st.tools, *(u.name for u in st.usages if u.name)] if len(canon(n)) >= 4}
        found = [n for n in set().union(*names.values()) if said(n)] if names else []
        found = [n for n in found if not any(n != m and f" {n} " in f" {m} " for m in found)]  # the longest names
        if not found:
            return None
        kinds = [canon(ref.kind).split() for ref in self.catalog().values()]
        if any(n in " ".join(k) and any(f" {' '.join(k[i:])} " in text for i in range(len(k) - 1)) for n in found for k in kinds):
            return None  # "the upper spray arm hub": a product named by a kind the question gets wrong, not its "spray arm"
        owners = [pid for pid, own in names.items() if all(any(n == o or n.rstrip("s") == o.rstrip("s") for o in own) for n in found)]
        if len(owners) != 1:
            return None
        answer.notes.append(f"the question names no product; only {owners[0]} has {join(sorted(found))}")
        return owners[0]

    def _operation_owner(self, parsed: Parsed, answer: Answer) -> Optional[str]:
        """The one product with a step the question names completely by its operation's words
        ("what tools are needed for fitting the throttle plate"), or None. Several: the question must say which."""
        if parsed.intent not in _STEP_INTENTS and not (parsed.step is not None and parsed.step.kind == "name"):
            return None
        text = parsed.step.text if parsed.step is not None and parsed.step.kind == "name" else parsed.text
        owners: dict[str, str] = {}
        for pid, ref in self.catalog().items():
            # no product was named, so its kind words are the operation's ("the injector body's been loaded")
            found, words = find_step(text, self.outline(ref, answer), {pid.lower()})
            if _names_one(found, words):
                owners[pid] = found[0].operation
        if not owners and parsed.intent in ("duration", "step"):
            # "time for pressing the guide bushing into the valve body": every word fits one step of one product
            # (not for parts or tools: "which tools does the kettle body need" names a part, not a step)
            for pid, ref in self.catalog().items():
                words = self.loose_words(text, ref)
                try:
                    found_step = locate.locate(words, self.step_profiles(ref, answer), text) if words else None
                except locate.Tie:
                    found_step = None
                if found_step is not None:
                    owners[pid] = found_step.step.operation
        if len(owners) == 1:
            pid, op = next(iter(owners.items()))
            answer.notes.append(f"the question names no product; only {pid} has a step \"{op}\"")
            return pid
        if owners:
            listed = join([f"{pid} ({op})" for pid, op in sorted(owners.items(), key=lambda kv: natural(kv[0]))])
            raise Unanswerable(f"That operation is a step of {listed}; say which product you mean.")
        return None

    def outline(self, product: ProductRef, answer: Answer) -> list[OutlineStep]:
        if product.id not in self._outlines:
            steps: dict[str, OutlineStep] = {}
            rows = self.select(answer, OUTLINE_QUERY, p=node(product.iri))
            for row in rows:
                if row["g"].value != product.graph:
                    continue
                s = steps.setdefault(row["s"].value, OutlineStep(row["s"].value, 0))
                pred, obj = row["p2"].value[len(v.NS):], row["o"]
                if pred == "stepIndex":
                    s.index = int(obj.value)
                elif pred == "operationName":
                    s.operation = obj.value
                elif pred == "operationCode":
                    s.code = obj.value
                elif pred == "operationType":
                    s.op_type = obj.value
                elif pred == "sourceLine":
                    s.line = int(obj.value)
            self._outlines[product.id] = sorted(steps.values(), key=lambda s: s.index)
        return self._outlines[product.id]

    def resolve_step(self, parsed: Parsed, product: ProductRef, answer: Answer) -> OutlineStep:
        ref = parsed.step
        outline = self.outline(product, answer)
        n = len(outline)
        if ref is None:
            raise Unanswerable(f"The question does not say which step of {product.label} it means.")
        found: Optional[OutlineStep] = None
        if ref.kind == "index":
            if ref.value < 1:
                raise Unanswerable(f"Steps are numbered from 1; {product.label} has {n} steps.")
            found = next((s for s in outline if s.index == ref.value), None)
            if found is None:
                raise Unanswerable(f"{cap(product.label)} has only {n} step{'s' if n != 1 else ''}; there is no step {ref.value}.")
        elif ref.kind == "last":
            found = outline[-1]
        elif ref.kind == "penultimate":
            if n < 2:
                raise Unanswerable(f"{cap(product.label)} has only {n} step.")
            found = outline[-2]
        elif ref.kind == "code":
            want = code_number(ref.value)
            found = next((s for s in outline if s.code and code_number(s.code) == want), None)
            if found is None and not any(s.code for s in outline):
                # No operation codes in this document: "operation 3" can only mean the third.
                found = next((s for s in outline if s.index == want), None)
                if found is None:
                    raise Unanswerable(
                        f"{cap(product.label)} has only {n} step{'s' if n != 1 else ''} and its document gives no "
                        f"operation codes; there is no operation {want}."
                    )
                answer.notes.append(f"the document gives no operation codes; operation {want} is read as step {want}")
            elif (found is None and 1 <= want < 10 and want <= n
                  and all(s.code and code_number(s.code) == 10 * s.index for s in outline)):
                # "whats op 1" where the codes run 10, 20, ...: step 1 and op 10 are the same one either way
                found = next(s for s in outline if s.index == want)
                answer.notes.append(f"operation {want} is read as step {want} (op {10 * want})")
            elif found is None:
                raise Unanswerable(f"{cap(product.label)} has no operation {ref.value}.")
        elif ref.kind == "name":
            matches = match_operation(ref.value, outline) or self._step_using(ref.value, product, answer)
            if not matches and (st := self.located(self.loose_words(ref.value, product), product, answer, parsed.text)):
                matches = [s for s in outline if s.index == st.index]  # "after the thrust washer is seated"
            if not matches and (longer := _continued(ref.value, parsed.text)):
                # "before putting in the tpa insulator", "after the parts get dipped in electronic oil": the words
                # after the verb, which the grammar took for a place, name the step
                matches = match_operation(longer, outline)
                if not matches and (st := self.located(self.loose_words(longer, product), product, answer, parsed.text)):
                    matches = [s for s in outline if s.index == st.index]
            if not matches:
                raise Unanswerable(f"No step of {product.label} is called or described as \"{ref.value}\".")
            if len({canon(s.operation) for s in matches}) > 1:
                # The rest of the question may tell them apart ("the press-in step of the valve seat").
                exclude = own_words(product)
                best, _ = find_step(parsed.text, outline, exclude)
                narrowed = [s for s in matches if s in best]
                if one_operation(narrowed):
                    matches = narrowed
            if len({canon(s.operation) for s in matches}) > 1:
                listed = join([f"step {s.index} ({s.operation})" for s in matches])
                raise Unanswerable(f"\"{ref.value}\" could mean {listed} of {product.label}; say which step.")
            found = matches[0] if len(matches) == 1 else self._one_of(matches, ref.value, parsed, product, answer)
        assert found is not None
        answer.entities["step"] = {"index": found.index, "iri": found.iri, "operation": found.operation}
        return found

    def targets(self, parsed: Parsed, product: ProductRef, answer: Answer) -> list[StepData]:
        """The step(s) the question is about, after its relation (next / previous), with their subgraph."""
        base = self.resolve_step(parsed, product, answer)
        relation = parsed.step.relation if parsed.step else None
        outline = self.outline(product, answer)
        last = base.index == outline[-1].index
        first = base.index == outline[0].index
        if relation in ("next", "after_all"):
            steps = self.subgraphs(answer, SUCC_QUERY if relation == "next" else AFTER_ALL_QUERY, cur=node(base.iri))
            if not steps:
                raise NoSuchNeighbour(
                    f"There is no next step: step {base.index} ({base.operation}) is the last step of {product.label}."
                    if last else
                    f"No step of {product.label} comes after step {base.index} ({base.operation}): the document makes no step wait for it."
                )
        elif relation in ("previous", "before_all"):
            steps = self.subgraphs(answer, PRED_QUERY if relation == "previous" else BEFORE_ALL_QUERY, cur=node(base.iri))
            if not steps:
                raise NoSuchNeighbour(
                    f"No step comes before step {base.index} ({base.operation}) of {product.label}: "
                    + ("it is the first step." if first else "the document gives it no predecessor.")
                )
        else:
            steps = self.subgraphs(answer, STEP_QUERY, s=node(base.iri))
        if relation:
            answer.entities["target_steps"] = [{"index": s.index, "iri": s.iri, "operation": s.operation} for s in steps]
        for s in steps:
            answer.evidence.extend(step_evidence(s))
        return steps

    def subgraphs(self, answer: Answer, sparql: str, graph: Optional[str] = None, **bindings: Any) -> list[StepData]:
        rows = self.select(answer, sparql, **bindings)
        if graph is not None:
            rows = [r for r in rows if r["g"].value == graph]
        steps: dict[str, StepData] = {}
        usages: dict[str, dict[str, Usage]] = {}
        part_numbers: dict[str, dict[str, str]] = {}
        usage_part: dict[str, dict[str, str]] = {}
        graph: dict[str, str] = {}
        for row in rows:
            s_iri = row["s"].value
            if s_iri in graph and graph[s_iri] != row["g"].value:
                continue
            graph[s_iri] = row["g"].value
            st = steps.setdefault(s_iri, StepData(s_iri, document=v.document_name_from_graph(row["g"].value)))
            x, pred, obj = row["x"].value, row["p"].value, row["o"]
            local = pred[len(v.NS):] if pred.startswith(v.NS) else None
            if x == s_iri:
                if local == "stepIndex":
                    st.index = int(obj.value)
                elif local == "operationName":
                    st.operation = obj.value
                elif pred == v.DCTERMS + "description":
                    st.description = obj.value
                elif local == "operationCode":
                    st.code = obj.value
                elif local == "operationType":
                    st.op_type = obj.value
                elif local == "duration":
                    st.duration = float(obj.value)
                elif local == "sourceLine":
                    st.line = int(obj.value)
                elif local == "sourceText":
                    st.text = obj.value
                if local in ("stepIndex", "operationName", "operationCode", "duration", "sourceLine") or pred == v.DCTERMS + "description":
                    st.triples.append((x, pred, obj.value))
                continue
            if local == "partNumber":
                part_numbers.setdefault(s_iri, {})[x] = obj.value
                continue
            if pred == v.RDFS + "label":
                if obj.value not in st.tools:
                    st.tools.append(obj.value)
                    st.triples.append((s_iri, v.NS + "usesTool", obj.value))
                continue
            u = usages.setdefault(s_iri, {}).setdefault(x, Usage(0, ""))
            if local == "usageIndex":
                u.index = int(obj.value)
            elif local == "partName":
                u.name = obj.value
            elif local == "quantity":
                u.quantity = float(obj.value)
            elif local == "role":
                u.role = v.ROLE_FROM_IRI.get(obj.value)
            elif local == "previousAssembly":
                u.previous = obj.value in ("true", "1")
            elif local == "part":
                usage_part.setdefault(s_iri, {})[x] = obj.value
            if local in ("partName", "quantity", "role", "previousAssembly"):
                st.triples.append((x, pred, obj.value))
        for s_iri, st in steps.items():
            for u_iri, u in usages.get(s_iri, {}).items():
                part = usage_part.get(s_iri, {}).get(u_iri)
                if part:
                    u.number = part_numbers.get(s_iri, {}).get(part)
                    if u.number:
                        st.triples.append((part, v.NS + "partNumber", u.number))
            st.usages = sorted(usages.get(s_iri, {}).values(), key=lambda u: u.index)
        return sorted(steps.values(), key=lambda s: s.index)

    # -- intents

    def _attach_retrieval(self, answer: Answer) -> None:
        seeds = [e["iri"] for key in ("step", "product") if isinstance(e := answer.entities.get(key), dict) and e.get("iri")]
        seeds = [t["iri"] for t in answer.entities.get("target_steps", [])] + seeds
        try:
            retriever = self.retriever()
            result = retriever.retrieve(answer.question, seeds=seeds)
        except Exception as exc:  # retrieval is an aid here; the answer stands without it
            from assemplanner.errors import AssemPlannerError

            if not isinstance(exc, AssemPlannerError):
                raise
            answer.notes.append(f"retrieval failed: {exc}")
            return
        answer.retrieval = result.to_dict()
        if answer.intent == "unknown":
            answer.evidence.extend(Evidence(t.subject, t.predicate, t.object, t.document, t.line) for t in result.triples[:12])
            answer.queries.extend(QueryRun(q, b, n) for q, b, n in result.queries)


# ---------------------------------------------------------------------------- helpers
