"""Questions in a process engineer's own words (issue 12 §3, issue 14 item 8), on documents written here.

Two plants' documents in layouts the paper never uses (a CSV routing sheet with its own
precedence, a Markdown work instruction with minutes), asked in plain words: first/last, every
tool or part of a product, before/after directly and transitively, times by step number or by
the operation's words, counts, which products use a tool or part, "part p17". And the other
side of precision: questions about what no document states, two questions in one, and
ambiguous operation words are refused, never answered for something else.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine, answer
from assemplanner.knowledge.store import LocalKnowledgeBase

ROUTING = """Family,Product,Op,Operation,Description,Resource,Material,Std time (s),Predecessor
winch,wd3,10,Press drum bearing,Press the bearing into the drum.,arbor press,1 drum bearing p1101 (assembly); 1 drum p1100 (base),40,
winch,wd3,20,Fit brake band,Wrap the brake band around the drum flange.,general tool,1 brake band p1102,35,
winch,wd3,30,Mount gearbox,Bolt the gearbox to the frame.,torque wrench,1 gearbox p1103 (assembly); 1 frame p1104 (base); 6 bolts p1105,95,
winch,wd3,40,Insert drum,Slide the drum onto the gearbox shaft.,hoist,,60,"10, 30"
winch,wd3,50,Adjust brake,Set the brake band gap to 0.5 mm.,feeler gauge,,45,"20, 40"
winch,wd3,60,Load test,Lift the test load for 5 minutes.,test rig,,300,50
"""

INSTRUCTION = """# Assembly process for hand pump hp8

| Step | Operation | Tool(s) | Parts | Duration | Predecessors |
|------|-----------|---------|-------|----------|--------------|
| 1 | Insert piston cup | cup tool | 1 piston cup p1201 (assembly); 1 piston p1200 (base) | 0.5 min | |
| 2 | Fit cylinder | general tool | 1 cylinder p1202 | 1 min | 1 |
| 3 | Attach lever | torque wrench | 1 lever p1203; 2 pins p1204 | 45 | 2 |
| 4 | Fit check valve | torque wrench | 1 check valve p1205 | 30 | 2 |
| 5 | Function test | test bench | | 2 min | 3, 4 |
"""


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    folder = tmp_path_factory.mktemp("qa-grammar")
    docs = folder / "docs"
    docs.mkdir()
    (docs / "wd3_routing.csv").write_text(ROUTING, encoding="utf-8")
    (docs / "hp8.md").write_text(INSTRUCTION, encoding="utf-8")
    paper = Path(__file__).resolve().parents[1] / "benchmarks" / "data" / "assemplanner-paper" / "QA"
    kb_pkg = Path(__file__).resolve().parents[1] / "kb" / "prv1.md"
    with LocalKnowledgeBase(folder / "kb", write=True) as kb:
        results = ingest_paths(kb, [docs, paper / "data_connector.txt", paper / "data_valve.txt", kb_pkg])
    assert all(r.status == "added" for r in results), [r.error for r in results]
    kb = LocalKnowledgeBase(folder / "kb")
    yield QAEngine(kb)
    kb.close()


def ask(engine, q):
    a = engine.ask(q)
    return a, a.text


def ids(text):
    return set(re.findall(r"\bp\d+\b", text))


@pytest.mark.parametrize("question,operation", [
    ("What do you do first on the winch wd3?", "Press drum bearing"),
    ("How does hp8 start?", "Insert piston cup"),
    ("Which operation finishes wd3?", "Load test"),
    ("How does the hand pump hp8 end?", "Function test"),
    ("What is done at the very end for wd3?", "Load test"),
    ("What's the opening operation of hp8?", "Insert piston cup"),
    ("Which step comes last for prv1?", "Tighten lock nut"),
])
def test_first_and_last_in_other_words(engine, question, operation):
    a, text = ask(engine, question)
    assert a.answerable and operation in text, text


def test_every_tool_of_a_product(engine):
    for q in ("Which tools does wd3 need?", "What tools are required for hp8?", "List the equipment used to build wd3."):
        a, text = ask(engine, q)
        assert a.answerable and not ids(text), text
    _, text = ask(engine, "Which tools does wd3 need?")
    for tool in ("arbor press", "general tool", "torque wrench", "hoist", "feeler gauge", "test rig"):
        assert tool in text
    _, text = ask(engine, "what tools are required for connector cm1")
    assert "electric screwdriver" in text
    _, text = ask(engine, "How many different tools does hp8 use?")
    assert re.search(r"\b4 different tools\b", text), text


def test_every_part_of_a_product(engine):
    _, text = ask(engine, "Which parts go into wd3?")
    assert ids(text) == {f"p{i}" for i in range(1100, 1106)}
    _, text = ask(engine, "How many distinct part numbers does hp8 use?")
    assert re.search(r"\b6 different part numbers\b", text) and re.search(r"\b6 different parts\b", text), text


def test_before_directly_and_transitively(engine):
    _, text = ask(engine, "Which operations directly precede op 50 on wd3?")
    assert "Fit brake band" in text and "Insert drum" in text and "Mount gearbox" not in text
    _, text = ask(engine, "What must be finished before op 50 of wd3?")
    for op in ("Press drum bearing", "Fit brake band", "Mount gearbox", "Insert drum"):
        assert op in text, text
    assert "Load test" not in text
    _, text = ask(engine, "What has to be done before the drum is inserted on wd3?")
    assert "Press drum bearing" in text and "Mount gearbox" in text and "Fit brake band" not in text
    _, text = ask(engine, "What must be finished before step 12 of prv1?")
    assert all(f"step {i} " in text for i in (8, 9, 10, 11)) and "step 1 " not in text


def test_after_directly_and_transitively(engine):
    _, text = ask(engine, "Which steps depend on step 2 of hp8?")
    assert "Attach lever" in text and "Fit check valve" in text and "Function test" not in text
    _, text = ask(engine, "What remains to be done after the gearbox is mounted on wd3?")
    assert all(op in text for op in ("Insert drum", "Adjust brake", "Load test")) and "Fit brake band" not in text
    _, text = ask(engine, "What comes after step 3 of hp8?")
    assert "Function test" in text and "Fit check valve" not in text  # the graph's successor, not the next line
    a, text = ask(engine, "What comes after step 9 of cm1?")
    assert a.answerable and "no next step" in text.lower()
    _, text = ask(engine, "How many steps come before step 5 of cm1?")
    assert text.startswith("4 steps"), text


@pytest.mark.parametrize("question,seconds,total", [
    ("How long does the load test on wd3 take?", "300 s", "575"),
    ("How much time is needed for op 30 on wd3?", "95 s", "575"),
    ("How long does fitting the cylinder of hp8 take?", "60 s", "285"),
    ("How long is step 5 of hp8?", "120 s", "285"),
    ("How long does the valve seat press-fit take in prv1?", "82 s", "1135"),
    ("What's the total time to assemble wd3?", "575 s", None),
    ("How long does it take to build hp8 altogether?", "285 s", None),
])
def test_times_by_number_or_operation(engine, question, seconds, total):
    a, text = ask(engine, question)
    assert a.answerable and seconds in text, text
    if total:
        assert total not in text


def test_counts(engine):
    assert ask(engine, "How many operations does wd3 have?")[1] == "Winch wd3 has 6 steps."
    assert "5 steps" in ask(engine, "Number of steps for hp8?")[1]


def test_products_using_a_tool_or_part(engine):
    _, text = ask(engine, "Which products use a torque wrench?")
    assert "wd3" in text and "hp8" in text and "cm1" not in text
    _, text = ask(engine, "Which valves are assembled with the pressing tool?")
    assert "prv1" in text and "wd3" not in text
    _, text = ask(engine, "Which pumps are assembled with a cup tool?")
    assert "hp8" in text and "wd3" not in text
    _, text = ask(engine, "Which products use part p1105?")
    assert "wd3" in text and "hp8" not in text
    _, text = ask(engine, "Where is the feeler gauge used?")
    assert "wd3" in text


@pytest.mark.parametrize("question,step", [
    # issue 14 item 8: "part p17" was "not mentioned" while "p17" worked
    ("Which step of connector cm1 uses part p17?", "step 8"),
    ("Which step of cm1 uses p17?", "step 8"),
    ("Which step of prv1 uses part p201?", "step 1"),
    ("Which step of check valve cn1 uses part p175?", "step 1"),
    ("Where is part p1204 used in hp8?", "step 3"),
    ("In which operation of wd3 is part number p1105 installed?", "step 3"),
])
def test_part_named_as_part_p17(engine, question, step):
    a, text = ask(engine, question)
    assert a.answerable and step in text, text


@pytest.mark.parametrize("question", [
    "Is part p17 used in connector cm1?", "Is part p201 used in prv1?", "Does cn1 use part p175?", "Does wd3 need part p1102?",
])
def test_yes_no_about_part_p17(engine, question):
    a, text = ask(engine, question)
    assert a.answerable and text.startswith("Yes"), text


@pytest.mark.parametrize("question,want", [
    ("What parts go into the gearbox mounting on wd3?", {"p1103", "p1104", "p1105"}),
    ("What parts does the lever step of hp8 need?", {"p1203", "p1204"}),
    ("What are the parts of the press-in step of the valve seat in prv1?", {"p202", "p203"}),
])
def test_step_found_by_its_operation_words(engine, question, want):
    a, text = ask(engine, question)
    assert a.answerable and ids(text) == want, text


def test_tool_of_a_step_named_in_words(engine):
    assert "feeler gauge" in ask(engine, "Which tool is used to adjust the brake on wd3?")[1]
    assert "hoist" in ask(engine, "What equipment do I need when the drum is inserted on wd3?")[1]


@pytest.mark.parametrize("question", [
    "Who wrote the wd3 routing sheet?",
    "What torque do the bolts p1105 of wd3 need?",
    "What is the price of the lever p1203?",
    "What colour is the cylinder of hp8?",
    "Which operator performs step 3 of hp8?",
    "How many units of hp8 are produced per shift?",
    "What is the scrap rate of wd3?",
    "How many steps and how long does wd3 take?",
    "How long does the frobnication of wd3 take?",
    "How many steps does wd9 have?",
])
def test_refused_not_answered_for_something_else(engine, question):
    a, text = ask(engine, question)
    assert not a.answerable and not ids(text), text


def test_two_questions_in_one_get_both_answers(engine):
    # "the first and the last": both asked, both answered (compound.py), never only one of them
    a, text = ask(engine, "What are the first and last steps of hp8?")
    assert a.answerable and a.intent == "two_questions" and "Step 1 of hand pump hp8" in text and "Function test" in text, text


def test_ambiguous_operation_words_are_refused(engine):
    # "fit" names two steps of hp8 equally (Fit cylinder, Fit check valve): say which.
    a, text = ask(engine, "How long does the fitting of hp8 take?")
    assert not a.answerable and "say which" in text, text


def test_library_answer_function_and_stable_json(engine):
    a = answer(engine.kb, "Which tools does hp8 need?")
    d = a.to_dict()
    assert {"question", "answer", "answerable", "intent", "engine", "entities", "sparql", "evidence", "elapsed_ms"} <= set(d)
    assert d["intent"] == "tools" and d["answerable"] is True and d["entities"]["product"]["id"] == "hp8"


def test_answer_types_sit_below_the_engine():
    # The LLM path and the answer types import without the engine (the old qa <-> qa_llm circle).
    code = ("import sys; import assemplanner.knowledge.qa.answer, assemplanner.knowledge.qa.llm; "
            "print('assemplanner.knowledge.qa.engine' in sys.modules)")
    # Importing a submodule runs the package __init__, which exports the engine; check the modules' own imports.
    import ast
    for mod in ("answer", "llm", "facts", "text", "grammar"):
        src = (Path(__file__).resolve().parents[1] / "assemplanner" / "knowledge" / "qa" / f"{mod}.py").read_text()
        tree = ast.parse(src)
        imported = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module and not _type_checking(tree, n)}
        assert "assemplanner.knowledge.qa.engine" not in imported, mod
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).returncode == 0


def _type_checking(tree, node) -> bool:
    import ast
    for n in ast.walk(tree):
        if isinstance(n, ast.If) and isinstance(n.test, ast.Name) and n.test.id == "TYPE_CHECKING" and node in ast.walk(n):
            return True
    return False


def test_heldout_sets_score_and_make_no_wrong_answers():
    from assemplanner.bench.qa import default_heldout_dir, run_set

    for name in ("dev", "blind", "blind2", "blind3"):
        result = run_set(default_heldout_dir() / name).to_dict()
        assert result["questions"] >= 45
        assert result["accuracy"] >= 0.95 and result["wrong"] == 0, result["failures"]


def test_cli_exit_codes_answered_refused_empty(tmp_path):
    import json

    (tmp_path / "hp8.md").write_text(INSTRUCTION, encoding="utf-8")
    exe = Path(sys.executable).with_name("assemplanner")
    run = lambda *a: subprocess.run([str(exe), "qa", *a, "--kb", str(tmp_path)], capture_output=True, text=True, timeout=120)  # noqa: E731
    r = run("Which tools does hp8 need?", "--json")
    assert r.returncode == 0 and json.loads(r.stdout)["answerable"] is True, r.stderr
    r = run("Who wrote the hp8 instruction?", "--json")
    assert r.returncode == 1 and json.loads(r.stdout)["answerable"] is False and "does not answer" in r.stderr
    assert "Traceback" not in r.stderr
    r = run("   ")
    assert r.returncode == 2 and "empty" in r.stderr and "Traceback" not in r.stderr
    qs = tmp_path / "q.jsonl"
    qs.write_text(json.dumps({"question": "How many steps does hp8 have?"}) + "\n" + json.dumps({"question": "What is the price of p1203?"}) + "\n")
    r = run("--questions", str(qs))
    assert r.returncode == 1 and len(r.stdout.splitlines()) == 2 and "1 of 2" in r.stderr
    qs.write_text(json.dumps({"question": ""}) + "\n")
    r = run("--questions", str(qs))
    assert r.returncode == 2 and f"{qs}:1" in r.stderr


@pytest.mark.parametrize("question,want", [
    ("Which step takes longest in wd3?", "The longest step of winch wd3: step 6 (Load test), 300 s."),
    # 0.5 min and 30 s: a tie, both named
    ("What is the shortest step of hp8?", "2 steps tie as the shortest of hand pump hp8: step 1 (Insert piston cup) and step 4 (Fit check valve), 30 s each."),
    ("Which operation is the bottleneck of prv1?", "step 11 (Install stem assembly), 147 s"),
])
def test_longest_and_shortest_step(engine, question, want):
    a, text = ask(engine, question)
    assert a.answerable and want in text, text


def test_longest_step_without_times_is_not_answered(engine):
    a, text = ask(engine, "Which is the quickest operation of cm1?")
    assert not a.answerable and "does not state step times" in text
