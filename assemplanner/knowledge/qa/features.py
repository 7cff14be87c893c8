"""Questions about an operation, tool or part anywhere: does a product need it, which step uses it, which products use it.

Features match operation names, tools, part names and part numbers by all their words,
descriptions as a phrase; the operation type (operation_types.json) stands in only where the
words appear in no document ("engraving" finds laser-marking steps; "continuity test" does not
match every inspection)."""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any, Optional

from assemplanner.knowledge import vocab as v
from assemplanner.knowledge.qa import focus
from assemplanner.knowledge.qa.answer import Answer, Evidence
from assemplanner.knowledge.qa.facts import ProductRef, Unanswerable
from assemplanner.knowledge.qa.parse import Parsed
from assemplanner.knowledge.qa.queries import feature_query, node
from assemplanner.knowledge.qa.render import describe
from assemplanner.knowledge.qa.text import PART_NUMBER, cap, feature_words, join, longest_first, natural, phrase_pattern, singular, word_pattern

if TYPE_CHECKING:
    from assemplanner.knowledge.qa.engine import QAEngine


TOOLISH = {
    "tool", "tooling", "screwdriver", "press", "gauge", "fixture", "tester", "wrench", "hammer", "iron", "plate",
    "punch", "device", "equipment", "gun", "jig", "post", "base", "head", "driver", "machine", "wire", "meter",
}


PRONOUNS = {"it", "them", "they", "this", "that", "these", "those", "one", "ones", "its"}


def feature_type(feature: str) -> Optional[str]:
    """The operation type a feature names, unless it names a tool ('electric screwdriver' is not screwing)."""
    from assemplanner.knowledge.optypes import classify

    words = feature.lower().split()
    if not words or words[-1] in TOOLISH or len(words) > 2:
        return None  # a longer feature is a name ("pressure relief valve" is no press-fit)
    t = classify(feature)
    return None if t in ("other", "insertion") else t


def _same_name(feature: str, name: str) -> bool:
    """Whether a tool's name is the feature asked ("O-ring tool" of "o-ring tool")."""
    return " ".join(feature.lower().split()) == " ".join(name.lower().split())


def requires(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    product = eng.product(parsed, answer)
    feature = parsed.feature or ""
    if feature in PRONOUNS:
        raise Unanswerable(f"The question does not say what {product.label} should require.")
    answer.entities["feature"] = feature
    scope = None
    if parsed.step is not None:
        scope = eng.resolve_step(parsed, product, answer)
    hits = feature_matches(eng, answer, feature, product)
    if not hits and not feature_known(eng, answer, feature) and (tool := _tool_named(feature)) != feature:
        # "feeler gauge rail", "bearing press actually", "soldering iron on rotary": the tool is the words up to the
        # first tool word, the rest is the question's own ("for the OTR4 rail", "is it actually needed")
        feature = tool
        answer.entities["feature"] = feature
        hits = feature_matches(eng, answer, feature, product)
    if scope is not None:
        hits = [h for h in hits if h["s"] == scope.iri]
    where = f"step {scope.index} of {product.label}" if scope else product.label
    if hits and scope is not None:
        answer.text = f"Yes, {where} ({scope.operation}) requires {feature}."
        answer.answerable = True
        return
    if hits and scope is None and re.search(r"\bthe\s+only\s+(?:tool|one|piece\s+of\s+equipment)\b|\bonly\s+tool\b", parsed.message or parsed.text):
        # "is the O-ring tool the only tool used on prv1": yes only when it is every tool the product uses
        from assemplanner.knowledge.qa.parts import tools_of

        tools, _ = tools_of(eng, product, answer)
        others = [t for t in tools if not _same_name(feature, t)]
        answer.text = (f"No, {where} uses {len(tools)} tools: {join(list(tools))}." if others
                       else f"Yes, {feature} is the only tool {where} uses.")
        answer.answerable = True
        return
    if hits:
        steps = sorted({(h["index"], h["op"]) for h in hits})
        listed = join([f"step {i} ({op})" for i, op in steps])
        answer.text = f"Yes, {where} requires {feature}: {listed}."
        answer.answerable = True
        return
    if not feature_known(eng, answer, feature):
        if (scope is None and feature.split()[-1] in TOOLISH and not feature_type(feature) and len(feature.split()) <= 3
                and re.fullmatch(r"[a-z][a-z0-9-]*(?:\s+[a-z0-9-]+)*", feature)
                and feature not in ("tool", "tools", "tooling", "equipment", "device", "devices")
                and not set(feature.split()) & {"is", "are", "there", "any", "which", "what", "that", "it", "one", "ones", "other", "same"}):
            # "do we need a soldering iron anywhere on prv1": a tool no document names is not among the product's tools
            from assemplanner.knowledge.qa.parts import tools_of

            tools, _ = tools_of(eng, product, answer)
            if tools:
                answer.text = f"No, {where} does not require {feature}: its tools are {join(list(tools))}."
                answer.answerable = True
                return
        raise Unanswerable(
            f"The knowledge base does not mention \"{feature}\" in any process, so it cannot say whether {where} requires it."
        )
    answer.text = f"No, {where} does not require {feature}: " + (
        "the step does not mention it." if scope is not None else "none of its steps mentions it."
    )
    answer.answerable = True


def _tool_named(feature: str) -> str:
    """The words of a feature up to its first tool word ("feeler gauge rail": "feeler gauge"), or the feature."""
    lead = re.match(r"(?:to\s+)?(?:bring|take|have|get|use|grab|fetch|book\s+out)\s+(?:the\s+|a\s+|an\s+|my\s+|our\s+)?", feature)
    words = feature[lead.end():].split() if lead else feature.split()  # "to bring arbor press": the arbor press
    at = next((i for i, w in enumerate(words) if w in TOOLISH and i > 0), None)
    return " ".join(words[:at + 1]) if at is not None else " ".join(words) if lead else feature


def products_requiring(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    feature = parsed.feature or ""
    # "the p84 screws", "the steel ball S-dia-2-GQ0200001": the part number says which (one the knowledge base
    # has, whatever its shape)
    numbers = set(PART_NUMBER.findall(feature)) | {t for t in re.findall(r"[a-z0-9][a-z0-9-]*[a-z0-9]", feature.lower())
                                                   if any(c.isdigit() for c in t) and t in eng.part_numbers()}
    if not numbers and len(asked := set(PART_NUMBER.findall(parsed.text))) == 1:
        numbers = asked  # "which products the O-ring p172 is fitted to": the part number, not the verb after it
    if len(numbers) == 1:
        feature = numbers.pop()
    hits = feature_matches(eng, answer, feature, None) if feature and feature not in PRONOUNS else []
    product_kinds = {p.kind.lower() for p in eng.catalog().values() if p.kind}
    names = eng.names() - product_kinds  # "which connectors ...": the kind is what is asked for, not what they use
    if not hits and (len(named := focus.named_things(parsed.text, names)) == 1
                     or (not named and len(named := focus.named_things(parsed.message, names)) == 1)):
        # The feature as read holds other words ("arbor press at some point in their build", "it"): the one
        # part number or knowledge-base name the question holds is what the products should use.
        feature = named[0]
        hits = feature_matches(eng, answer, feature, None)
    if not feature or feature in PRONOUNS:
        # "which products need it": what "it" is was said elsewhere, if at all
        raise Unanswerable("The question does not say which operation or tool the products should require.")
    answer.entities["feature"] = feature
    by_product: dict[str, list[int]] = {}
    kinds: dict[str, str] = {}
    for h in hits:
        kind = h["kind"].lower()
        if parsed.kind_filter and not (kind == parsed.kind_filter or kind.endswith(" " + parsed.kind_filter)):
            continue
        by_product.setdefault(h["pid"], [])
        if h["index"] not in by_product[h["pid"]]:
            by_product[h["pid"]].append(h["index"])
        kinds[h["pid"]] = h["kind"]
    family = (parsed.kind_filter + "s") if parsed.kind_filter else "products"
    besides = ""
    if parsed.excluded and parsed.excluded in eng.catalog():
        # "anything other than the frame feeder": that product is left out, and the answer says so
        by_product.pop(parsed.excluded, None)
        besides = f" besides {eng.catalog()[parsed.excluded].label}"
        answer.notes.append(f"{parsed.excluded} is left out, as the question asks")
    if not by_product:
        if not feature_known(eng, answer, feature, tool_named=True):
            raise Unanswerable(f"The knowledge base does not mention \"{feature}\" in any process.")
        answer.text = ("No, n" if asks_yes_no(parsed) else "N") + f"o {family}{besides} in the knowledge base require {feature}."
        answer.answerable = True
        return
    items = []
    for pid in sorted(by_product, key=natural):
        idx = sorted(by_product[pid])
        label = f"{kinds[pid]} {pid}" if kinds[pid] and kinds[pid] != "product" else pid
        items.append(f"{label} (step{'s' if len(idx) > 1 else ''} {', '.join(str(i) for i in idx)})")
    n = len(items)
    # "found a bin of p10329 - what is it and what product is it for": the part by its names too
    said = _with_names(eng, answer, feature, [eng.catalog()[pid] for pid in by_product])
    answer.text = ("Yes: " if asks_yes_no(parsed) else "") + (
        f"{n} {family if n != 1 else family.rstrip('s')}{besides} require{'s' if n == 1 else ''} {said}: {join(items)}.")
    answer.entities["products"] = sorted(by_product, key=natural)
    answer.answerable = True


def _with_names(eng: "QAEngine", answer: Answer, feature: str, products: list[ProductRef]) -> str:
    """A part number with the names the products' steps give it ("p203 (valve body)"); any other feature as it is."""
    if not PART_NUMBER.fullmatch(feature):
        return feature
    named = sorted({u.name for product in products for st in eng.step_profiles(product, answer) for u in st.usages
                    if u.number and u.number.lower() == feature.lower() and u.name and u.name.lower() != feature.lower()})
    return f"{feature} ({join(named)})" if named else feature


def asks_yes_no(parsed: Parsed) -> bool:
    """"Do any products use a nut runner": the answer says yes or no before it lists them."""
    return re.match(r"^(?:do|does|is|are|will|can|has|have|did)\b", parsed.text) is not None


def feature_hits(eng: "QAEngine", answer: Answer, feature: str, product: Optional[ProductRef]) -> list[dict[str, Any]]:
    stems = feature_words(feature)
    op_type = feature_type(feature)
    bindings: dict[str, Any] = {f"w{i}": w for i, w in enumerate(stems, start=1)}
    if op_type:
        bindings["wtype"] = op_type
    if product is not None:
        bindings["prod"] = node(product.iri)
    rows = eng.select(answer, feature_query(len(stems), bool(op_type)), **bindings)
    phrase = phrase_pattern(stems)
    catalog = eng.catalog()
    hits = []
    seen = set()
    for row in rows:
        pid = row["pid"].value
        known = catalog.get(pid)
        if known is None or row["g"].value != known.graph:
            continue
        how = row["how"].value
        if how == "description":  # long text: the words as a phrase
            if not (phrase and phrase.search(row["text"].value)):
                continue
        elif how != "operation type":  # a name: every word, in any order ("continuity ... test")
            if not all(re.search(word_pattern(w), row["text"].value, re.IGNORECASE) for w in stems):
                continue
        key = (pid, row["s"].value, how)  # one hit per field: a tool's "cable tie gun" must not hide the part "cable ties"
        if key in seen:
            continue
        seen.add(key)
        hits.append(
            {"pid": pid, "kind": known.kind, "s": row["s"].value, "index": int(row["index"].value),
             "op": row["op"].value, "how": how, "text": row["text"].value if row.get("text") else ""}
        )
        answer.evidence.append(
            Evidence(row["s"].value, "ap:operationName", row["op"].value, v.document_name_from_graph(row["g"].value))
        )
    return hits


def feature_matches(eng: "QAEngine", answer: Answer, feature: str, product: Optional[ProductRef]) -> list[dict[str, Any]]:
    """Steps that mention the feature; its operation type stands in only where its words appear nowhere.

    "continuity test" must not match every inspection step, but "engraving" may find the
    laser-marking steps when no document uses the word.
    """
    hits = feature_hits(eng, answer, feature, product)
    sizes = [w for w in feature.lower().split() if re.search(r"\d", w)]
    if not hits and sizes and (rest := " ".join(w for w in feature.lower().split() if w not in sizes)).strip():
        # "the M2x16 pan head screws": the name without the size, where the step states the size too
        # (its description: "pan head screws p84 (M2x16)")
        hits = [h for h in feature_hits(eng, answer, rest, product) if h["how"] != "operation type"
                and all(s in _step_text(eng, answer, h) for s in sizes)]
    lexical = [h for h in hits if h["how"] != "operation type"]
    # Where the words stand as the phrase asked ("spring hook", a tool), the same words in another
    # order ("Hook spring", an operation) are another thing.
    phrase = phrase_pattern(feature_words(feature))
    exact = [h for h in lexical if phrase and phrase.search(h["text"])]
    if exact and len(feature_words(feature)) > 1:
        # "thread tool" is the thread tool, not the thread tightening tool, where a document names it so
        named = [h for h in exact if singular(h["text"]) == singular(feature)]  # "M3 screw" is the "M3 screws" too
        return named or exact
    if lexical:
        return lexical
    typed = [h for h in hits if h["how"] == "operation type"]
    if not typed or product is None:
        return typed
    anywhere = [h for h in feature_hits(eng, answer, feature, None) if h["how"] != "operation type"]
    return [] if anywhere else typed


def _step_text(eng: "QAEngine", answer: Answer, hit: dict[str, Any]) -> str:
    """A hit's step in words (operation, description, parts, tools), lower case."""
    st = next((s for s in eng.step_profiles(eng.catalog()[hit["pid"]], answer) if s.iri == hit["s"]), None)
    if st is None:
        return ""
    return " ".join([st.operation, st.description or "", *st.tools, *(u.name for u in st.usages if u.name)]).lower()


def feature_known(eng: "QAEngine", answer: Answer, feature: str, tool_named: bool = False) -> bool:
    """Whether the documents name the feature, or it is a kind of work (an operation type) they may lack; with
    `tool_named`, a tool no document names ("which products use the ultrasonic welder") is not known, whatever
    work its name says ("is an adhesive dispenser among the tools of prv1" is still a fair no)."""
    head = (feature.lower().split() or [""])[-1]
    if feature_type(feature) and not (tool_named and (head in TOOLISH or re.search(r"(?:er|or)s?$", head))):
        return True
    return bool(feature_hits(eng, answer, feature, None))

# -- retrieval for explain and for questions the engine cannot interpret


def which_step(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    if (not parsed.product and not parsed.unknown_product and len(eng.catalog()) > 1 and parsed.feature
            and re.search(r"\b(?:which|what)\s+(?:steps|operations|ops|jobs|tasks)\b", parsed.text)):
        try:
            eng.product(parsed, answer)
        except Unanswerable:
            # "what jobs need the spring hook", no product named: the products that do, with their steps
            return products_requiring(eng, parsed, answer)
    product = eng.product(parsed, answer)
    feature = parsed.feature or ""
    hits = feature_matches(eng, answer, feature, product) if feature else []
    if not hits and len(numbers := set(PART_NUMBER.findall(feature))) == 1:
        feature = numbers.pop()  # "p2963 at" (of "p2963 at nbz3 is used on which steps"): the part number
        hits = feature_matches(eng, answer, feature, product)
    st = None
    if not hits:
        try:
            st = eng.located(eng.loose_words(feature or parsed.text, product), product, answer, parsed.text)
        except Unanswerable:
            pass  # several steps fit the loose words alike: say what is not mentioned, below
    if st is not None:
        answer.entities["step"] = {"index": st.index, "iri": st.iri, "operation": st.operation}
        answer.text = describe(st, product)
        answer.answerable = True
        return
    if not feature:
        raise Unanswerable(f"The question does not say which operation, part or tool of {product.label} to look for.")
    answer.entities["feature"] = feature
    if not hits:
        if not feature_known(eng, answer, feature):
            raise Unanswerable(f"The knowledge base does not mention \"{feature}\" in any process.")
        raise Unanswerable(f"No step of {product.label} mentions {feature}.")
    steps = sorted({(h["index"], h["op"]) for h in hits})
    if len(steps) == 1 and PART_NUMBER.fullmatch(feature) and re.search(r"\b(?:and|with)\s+(?:what|which)\s+tool", parsed.text):
        # "p1365 - what op is it fitted in and with what tool": the step, described (its tools too)
        st = next(s for s in eng.step_profiles(product, answer) if s.index == steps[0][0])
        answer.entities["step"] = {"index": st.index, "iri": st.iri, "operation": st.operation}
        answer.text = describe(st, product)
        answer.answerable = True
        return
    codes = {s.index: s.code for s in eng.outline(product, answer) if s.code}  # "what's the op number": op 80 too
    listed = join([f"step {i} ({codes[i] + ', ' if i in codes else ''}{op})" for i, op in steps])
    answer.entities["steps"] = [i for i, _ in steps]
    if len(steps) == 1:  # the one step found: a second half's "it" is that step ("..., and how long is it")
        answer.entities["step"] = {"index": steps[0][0], "operation": steps[0][1]}
    said = _with_names(eng, answer, feature, [product])  # "in which prv1 operations is p203 used": p203 (valve body)
    answer.text = f"{cap(product.label)} mentions {said} in {listed}."
    answer.answerable = True


def catalog(eng: "QAEngine", parsed: Parsed, answer: Answer) -> None:
    """"How many products are there", "which products do you know": the catalog."""
    products = sorted(eng.catalog().values(), key=lambda p: natural(p.id))
    if not products:
        raise Unanswerable("The knowledge base is empty: ingest process documents first (assemplanner kb ingest).")
    kinds = {p.kind.lower() for p in products if p.kind}
    def families_in(said: str) -> list[str]:
        return [k for k in longest_first(kinds | {k.split()[-1] for k in kinds})
                if re.search(rf"\b{re.escape(k)}(?:s|es|\s+(?:variants|types|models|products))\b", said)]

    # as read ("how many check valves (not relief valves)": check valves), else as asked ("how many connector products")
    asked = families_in(parsed.text) or families_in((parsed.message or "").lower())
    if asked:  # "how many relief valves": the products of that kind ("valve" covers "check valve")
        products = [p for p in products if p.kind and (p.kind.lower() == asked[0] or p.kind.lower().endswith(" " + asked[0]))]
    n = len(products)
    answer.entities["products"] = [p.id for p in products]
    of = f" {asked[0]}{'es' if asked[0].endswith(('s', 'x', 'ch', 'sh')) else 's'}" if asked else ""
    answer.text = (f"The knowledge base holds {n}{of or ' product' + ('s' if n != 1 else '')}: "
                   f"{join([p.label for p in products])}.")
    answer.answerable = True


HANDLERS = {"catalog": catalog, "requires": requires, "products_requiring": products_requiring, "which_step": which_step}
