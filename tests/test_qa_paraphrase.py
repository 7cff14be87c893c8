"""The gold questions reworded: the engine must not depend on the paper's templates.

Every answerable gold row is asked again in other words (several templates per question type)
and scored by the same gold rules as `bench qa`.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from assemplanner.bench.qa import score
from assemplanner.knowledge.ingest import ingest_paths
from assemplanner.knowledge.qa import QAEngine
from assemplanner.knowledge.qa.parse import ORDINALS
from assemplanner.knowledge.store import LocalKnowledgeBase

ORD = {n: w for w, n in ORDINALS.items()}
ROLE = {"reference": ["reference part", "base part", "datum part"], "assembly": ["assembly part"], "tooling": ["tooling", "fixture"]}

TEMPLATES = {
    1: [
        "Describe step {k} of {pid}.",
        "What happens in the {ord} step of connector {pid}?",
        "In connector {pid}, what is done in step number {k}?",
        "Tell me about the {ord} operation of the {pid} assembly",
    ],
    2: [
        "Which parts and tools does step {k} of connector {pid} need?",
        "List the components required for the {ord} step of {pid}.",
        "What do I need for step {k} of {pid}?",
    ],
    3: [
        "What is the {role} in step {k} of connector {pid}?",
        "In connector {pid} step {k}, which part is the {role}?",
        "For the {ord} step of {pid}, name the {role}.",
    ],
    4: [
        "List all the steps of connector {pid} in order.",
        "How is connector {pid} assembled?",
        "Give me the whole assembly sequence for {pid}.",
    ],
    5: [
        "What comes after step {k} of connector {pid}?",
        "Which step follows step {k} in {pid}?",
        "After the {ord} step of {pid}, what is done next?",
    ],
    6: [
        "Is {feature} required for connector {pid}?",
        "Does {pid} need {feature}?",
        "Is there a {feature} step in connector {pid}?",
    ],
}
FEATURE = {"laser marking": "laser marking", "air blow": "high-pressure air blowing"}


@pytest.fixture(scope="module")
def engine(tmp_path_factory):
    paper = Path(__file__).resolve().parents[1] / "benchmarks" / "data" / "assemplanner-paper"
    folder = tmp_path_factory.mktemp("paraphrase")
    with LocalKnowledgeBase(folder, write=True) as kb:
        ingest_paths(kb, [paper / "QA" / "data_connector.txt"])
    kb = LocalKnowledgeBase(folder)
    yield QAEngine(kb)
    kb.close()


def _rows():
    paper = Path(__file__).resolve().parents[1] / "benchmarks" / "data" / "assemplanner-paper"
    with open(paper / "gold" / "connector_qa_gold.jsonl", encoding="utf-8") as fh:
        return [json.loads(line) for line in fh if line.strip()]


def _reworded(row: dict) -> list[str]:
    t = row["qtype"]
    k = row.get("step")
    fields = {"pid": row["product"], "k": k, "ord": ORD.get(k, f"{k}th") if k else ""}
    out = []
    for template in TEMPLATES[t]:
        if t == 3:
            for role in ROLE[row["role"]] if row["role"] in ROLE else []:
                out.append(template.format(role=role, **fields))
        elif t == 6:
            out.append(template.format(feature=FEATURE[row["feature"]], **fields))
        else:
            out.append(template.format(**fields))
    return out


@pytest.mark.parametrize("qtype", [1, 2, 3, 4, 5, 6])
def test_reworded_gold_questions(engine, qtype):
    wrong = []
    asked = 0
    for row in _rows():
        if row["qtype"] != qtype or row.get("answerable") is False:
            continue
        for question in _reworded(row):
            asked += 1
            answer = engine.ask(question).text
            if not score({**row, "question": question}, answer):
                wrong.append((question, answer))
    assert asked > 0
    assert wrong == [], f"{len(wrong)} of {asked} reworded questions wrong, e.g. {wrong[:3]}"
