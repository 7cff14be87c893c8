"""Questions read by slots over the knowledge base's own vocabulary (issue 12 §3), not by one more phrasing rule.

- qa/locate.py: a step named in loose words ("which step puts the nozzle on") is found by scoring
  every step's operation, parts, tools and description; a word that fits nothing refuses.
- qa/order.py: the direction of an order question from its order words around the step.
- qa/focus.py: the question inside a message with context sentences and clauses; a pronoun
  resolved from the context.
- products by kind, unknown IDs and features, checked against the knowledge base's names.
Each test failed on the engine before these modules (documents written here).
"""

from __future__ import annotations

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.qa.focus import focus
from assemplanner.knowledge.store import LocalKnowledgeBase

VICE = """# Routing: bench vice BV7

| Op | Operation | Description | Tool | Parts | Time (s) | After |
|---|---|---|---|---|---|---|
| 10 | Load body | Set the vice body in the fixture | body fixture | 1 vice body p8801 (base) | 20 | |
| 20 | Press bushing | Press the spindle bushing into the body | arbor press | 1 bushing p8802 | 30 | 10 |
| 30 | Fit spindle | Turn the spindle into the bushing | | 1 spindle p8803 | 40 | 20 |
| 40 | Grease spindle | Apply grease along the spindle thread | grease gun | | 15 | 30 |
| 50 | Attach jaw plates | Screw the hardened jaw plates to both jaws | hex key | 2 jaw plates p8804; 4 screws p8805 | 60 | 10 |
| 60 | Install relief valve | Insert the relief plunger and spring | torque wrench | 1 relief plunger p8806 | 35 | 40, 50 |
| 70 | Final check | Check the spray pattern and the clamping force on the rig | test rig | | 90 | 60 |
"""
SPRAYER = """Work instruction: garden sprayer GS5
1. Mount tank: place the tank in the holding fixture. Tool: tank fixture. Part: 1 tank p8901. Time: 20 s.
2. Fit lance: screw the lance and the nozzle onto the hose. Tool: torque wrench. Part: 1 lance p8902, 1 nozzle p8903. Time: 50 s.
3. Close lid: close the tank lid. Part: 1 lid p8904. Time: 15 s.
4. Leak test: pressurise the tank and check for leaks. Tool: leak tester. Time: 60 s.
"""


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("slots")
    (folder / "docs").mkdir()
    (folder / "docs" / "bv7.md").write_text(VICE, encoding="utf-8")
    (folder / "docs" / "gs5.txt").write_text(SPRAYER, encoding="utf-8")
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        assert all(r.status == "added" for r in ingest_paths(kb, [folder / "docs"]))
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


@pytest.mark.parametrize("question, operation", [
    ("on the sprayer which step puts the nozzle on", "Fit lance"),
    ("bv7 which operation lubricates the spindle", "Grease spindle"),
    ("bv7: where does the bushing get pressed in", "Press bushing"),
    ("which step of the vice handles the pressure relief valve", "Install relief valve"),
    ("which step on bv7 takes care of checking the spray pattern", "Final check"),
    ("bv7 when does the relief plunger go in", "Install relief valve"),
])
def test_a_step_named_in_loose_words_is_found_by_its_vocabulary(engine, question, operation):
    a = engine.ask(question)
    assert a.answerable, a.text
    assert a.entities["step"]["operation"] == operation


@pytest.mark.parametrize("question", [
    "bv7: which step paints the jaw plates",         # "paints" fits no step: not the jaw plate step
    "which step of the vice paints the relief valve",
    "bv7 which step welds the frame",
])
def test_a_loose_word_that_fits_no_step_is_refused(engine, question):
    a = engine.ask(question)
    assert not a.answerable, a.text
    assert "p88" not in a.text


def test_two_steps_alike_are_refused_not_guessed(engine):
    a = engine.ask("bv7 which step is the spindle one")  # Fit spindle and Grease spindle
    assert not a.answerable and "could mean" in a.text


def test_a_joining_verb_is_not_said_of_other_work(engine):
    # "goes" places the spindle: Fit spindle, not Grease spindle (locate.VERB_MISMATCH)
    a = engine.ask("bv7 where does the spindle go")
    assert a.answerable and "Fit spindle" in a.text and "Grease spindle" not in a.text, a.text


@pytest.mark.parametrize("question, want, not_want", [
    ("which ops feed directly into install relief valve on bv7", ["Grease spindle", "Attach jaw plates"], ["Fit spindle"]),
    ("immediate predecessors of install relief valve on bv7", ["Grease spindle", "Attach jaw plates"], ["Load body"]),
    ("bv7 op 60 - its direct predecessors?", ["Grease spindle", "Attach jaw plates"], ["Fit spindle"]),
    ("on the vice what does grease spindle depend on", ["Fit spindle"], ["Attach jaw plates"]),
    ("bv7: which steps follow press bushing, all the way to the end", ["Fit spindle", "Install relief valve", "Final check"], ["Attach jaw plates"]),
    ("if op 40 on bv7 gets held up, which later operations end up waiting on it, directly or indirectly",
     ["Install relief valve", "Final check"], ["Fit spindle"]),
    ("everything that has to be finished, directly or further upstream, before op 40 on bv7",
     ["Load body", "Press bushing", "Fit spindle"], ["Attach jaw plates"]),
])
def test_order_questions_are_read_by_direction_and_step(engine, question, want, not_want):
    a = engine.ask(question)
    assert a.answerable, a.text
    assert all(w in a.text for w in want), a.text
    assert not any(w in a.text for w in not_want), a.text


def test_order_words_for_both_directions_are_refused(engine):
    a = engine.ask("bv7 which steps precede and follow grease spindle")
    assert not a.answerable


def test_focus_keeps_the_asking_sentence_and_resolves_a_pronoun():
    names = ["hex key", "torque wrench", "vice body"]
    assert focus("could you list the tools of bv7? i need it for the kitting sheet.", names) == \
        "could you list the tools of bv7?"
    assert focus("we've only got the one torque wrench - which products actually need it?", names) == \
        "which products actually need torque wrench?"
    assert focus("i've got a box of p8802 left over - which product is it used in?", names) == \
        "which product is p8802 used in?"
    # a topic before the dash is part of the question, not context
    assert focus("electric screwdriver - which products", names) == "electric screwdriver - which products"
    assert focus("where's part no. p8802 used", names) == "where's part no. p8802 used"


@pytest.mark.parametrize("question, want", [
    ("We've only got the one torque wrench - which products actually need it?", ["BV7", "GS5"]),
    ("Sorry if this is a silly one, but which of our products is part p8806 actually built into?", ["BV7"]),
    ("arbor press, what products is it used on", ["BV7"]),
    ("Which of our products need the hex key at some point in their build?", ["BV7"]),
    ("what do we build with the leak tester", ["GS5"]),
    ("which assemblies does the torque wrench get used on", ["BV7", "GS5"]),
])
def test_products_using_a_thing_named_in_a_message(engine, question, want):
    a = engine.ask(question)
    assert a.answerable, a.text
    assert a.intent in ("products_requiring", "part_profile")  # a part number alone: its profile names its products
    assert all(w in a.text for w in want), a.text


def test_a_pronoun_with_nothing_to_stand_for_is_no_feature(engine):
    a = engine.ask("which products actually need it?")
    assert not a.answerable
    assert "BV7" not in a.text


@pytest.mark.parametrize("question, want", [
    ("which tools does the vice need", "6 tools"),          # kind word then a grammar word
    ("tools for bv7 pls", "6 tools"),                        # a filler word is no step
    ("which op on the vice fits the jaw plates, and with what tool", "hex key"),  # "vice fits" is no part name
    ("Could you give me a list of all the tooling for the sprayer? I need it for the station.", "3 tools"),
])
def test_products_named_by_kind_in_other_words(engine, question, want):
    a = engine.ask(question)
    assert a.answerable, a.text
    assert want in a.text, a.text


def test_an_unknown_product_id_is_not_read_as_a_kind_match(engine):
    a = engine.ask("first step of the garden hose reel ghr3?")
    assert not a.answerable and "GS5" not in a.text


def test_a_word_of_a_tool_name_is_not_an_unsupported_attribute(engine):
    assert engine.ask("which products use the torque wrench").answerable
    assert not engine.ask("what torque is applied in step 6 of bv7").answerable


@pytest.mark.parametrize("question, want", [
    ("how many of p8805 the bv7 needs?", "4 pieces"),
    ("I'd like to know how many p8805 screws go into a single vice.", "4 pieces"),
    ("role of p8801 in bv7?", "base part"),
    ("p8802 at bv7 is used on which steps?", "Press bushing"),
])
def test_a_part_number_with_its_product_quantity_or_role(engine, question, want):
    a = engine.ask(question)
    assert a.answerable, a.text
    assert want in a.text, a.text
    assert "p8803" not in a.text  # not every part of the product


def test_a_closing_verb_that_names_an_operation_is_that_step(engine):
    a = engine.ask("How much time is allowed for closing the tank lid on the sprayer?")
    assert a.answerable and "15 s" in a.text and "60 s" not in a.text, a.text
    a = engine.ask("Which part numbers are used when they close up the tank lid on the sprayer?")
    assert a.answerable and "p8904" in a.text, a.text
    a = engine.ask("how does the sprayer finish")  # the end of the process is still the last step
    assert a.answerable and "Leak test" in a.text, a.text


@pytest.mark.parametrize("question, want, not_want", [
    ("what comes b4 step 3 on the sprayer?", "Fit lance", "Leak test"),
    ("install relief valve on bv7 - which ops have to be done before it, directly or indirectly?", "Load body", "Final check"),
    ("bv7: op 30 must be done before which operations? all of them, not only next", "Final check", "Load body"),
])
def test_shorthand_topics_and_inverted_order(engine, question, want, not_want):
    a = engine.ask(question)
    assert a.answerable, a.text
    assert want in a.text and not_want not in a.text, a.text


def test_typos_are_corrected_against_known_words_only():
    from assemplanner.knowledge.qa.spelling import correct

    assert correct("in wich step is the lnace fitted on gs5", {"lance", "fitted"}) == "in which step is the lance fitted on gs5"
    assert correct("what are the direct succesors of op 10", set()) == "what are the direct successors of op 10"
    # never an ID, a known word, a word whose stem is known, a number word, or a word made shorter
    assert correct("p8802 gs5 fitting three around", set()) == "p8802 gs5 fitting three around"
    assert correct("the pad retaining pin", {"retaining"}) == "the pad retaining pin"


@pytest.mark.parametrize("question, want, not_want", [
    ("on bv7, wich step comes rigth after fit spindle?", "Grease spindle", "Load body"),
    ("bv7: what all comes after the grease spindle?", "Final check", "Load body"),
    ("On bv7, which jobs are done ahead of step 3?", "Press bushing", "Grease spindle"),
    ("What has to be done before install relief valve on bv7? Only the steps right before it, please.", "Grease spindle", "Fit spindle"),
    ("What has to be done before op 40 on bv7? All of them, not only the previous one.", "Load body", "Final check"),
])
def test_typos_shorthand_and_clarifying_sentences(engine, question, want, not_want):
    a = engine.ask(question)
    assert a.answerable, a.text
    assert want in a.text and not_want not in a.text, a.text


def test_tooling_included_is_still_the_parts_list(engine):
    a = engine.ask("All the part numbers mentioned for bv7, fixtures included?")
    assert a.answerable and a.intent == "parts" and "p8806" in a.text, a.text


def test_an_end_word_as_an_adjective_is_no_step(engine):
    a = engine.ask("at which step is the relief plunger brought to its final torque on bv7?")
    assert "Final check" not in a.text, a.text  # not the last step


def test_a_yes_no_role_question_says_yes_or_no(engine):
    a = engine.ask("In the load body step on bv7, is p8801 the base part?")
    assert a.answerable and a.text.startswith("Yes"), a.text
    a = engine.ask("In the load body step on bv7, is p8802 the base part?")  # p8802 is not in that step
    assert not a.answerable or a.text.startswith("No"), a.text


def test_which_products_after_a_context_clause_take_the_thing_from_it(engine):
    a = engine.ask("Where on the line do we need the hex key - which products?")
    assert a.answerable and "BV7" in a.text and "GS5" not in a.text, a.text
