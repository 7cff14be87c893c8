"""`bench qa`: the gold scoring rules, the Table 1 arithmetic, and the full paper run."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from assemplanner.bench.qa import run, score

STEP = {"question": "q", "qtype": 1, "operation": "Install socket part", "ids": ["p44", "p76"]}


@pytest.mark.parametrize(
    "row, answer, expected",
    [
        (STEP, "Step 1 is Install socket part: p44 into p76.", True),
        (STEP, "Step 1 is install SOCKET part: P44 into p76 and p76.", True),
        (STEP, "Step 1 is Install socket part: p44 into p76, then p23.", False),  # an extra part
        (STEP, "Step 1 is Install socket: p44 into p76.", False),  # operation missing
        ({**STEP, "qtype": 2}, "parts p76, p44", True),
        ({**STEP, "qtype": 2, "ids": []}, "no parts are named", True),
        ({**STEP, "qtype": 2, "ids": []}, "uses p4", False),
        ({"qtype": 3, "gold": {"name": "previous step assembly", "ids": []}}, "the previous step assembly", True),
        ({"qtype": 3, "gold": {"name": "previous step assembly", "ids": []}}, "the insulator", False),
        ({"qtype": 3, "gold": {"name": "insulator core", "ids": ["p76"]}}, "the insulator core p76", True),
        ({"qtype": 3, "gold": {"name": "insulator core", "ids": ["p76"]}}, "the insulator core", False),
        ({"qtype": 3, "gold": {"name": "socket parts", "ids": [], "ids_elsewhere": ["p23"]}}, "the socket parts", True),
        ({"qtype": 3, "gold": {"name": "socket parts", "ids": [], "ids_elsewhere": ["p23"]}}, "part p23", True),
        ({"qtype": 3, "gold": None, "answerable": False}, "anything", None),
        ({"qtype": 4, "operations": ["A", "B", "A"]}, "1. A; 2. B; 3. A.", True),
        ({"qtype": 4, "operations": ["A", "B", "A"]}, "1. B; 2. A.", False),
        ({"qtype": 5, "next_step": None}, "There is no next step; step 9 is the last.", True),
        ({"qtype": 5, "next_step": None}, "There is no next step after p44.", False),
        ({"qtype": 5, "next_step": 2, "operation": "Press-fit", "ids": ["p1"]}, "step 2, Press-fit p1", True),
        ({"qtype": 6, "value": True}, "Yes, it does.", True),
        ({"qtype": 6, "value": True}, "No.", False),
        ({"qtype": 6, "value": False}, "Not required: no step mentions it.", True),
        ({"qtype": 6, "value": False}, "Yes.", False),
    ],
)
def test_gold_rules(row, answer, expected):
    assert score(row, answer) is expected


PUMP = """Assembly process for pump px4

Fit shaft seal: press shaft seal p301 onto pump shaft p300 using a hand press. The pump shaft is the base part, and the shaft seal is the assembly part.
Leak test: pressurise the pump to 6 bar on a leak tester.
"""


def test_table_arithmetic_on_our_own_gold(tmp_path):
    doc = tmp_path / "pump.txt"
    doc.write_text(PUMP, encoding="utf-8")
    rows = [
        {"question": "What is step 1 of pump px4?", "qtype": 1, "operation": "Fit shaft seal", "ids": ["p300", "p301"]},
        {"question": "What is step 2 of pump px4?", "qtype": 1, "operation": "Leak test", "ids": ["p999"]},  # wrong on purpose
        {"question": "What parts and tools are needed for step 2 of pump px4?", "qtype": 2, "ids": []},
        {"question": "In step 2 of pump px4, which is the assembly part?", "qtype": 3, "gold": None, "answerable": False},
        {"question": "What is the complete assembly process of pump px4?", "qtype": 4, "operations": ["Fit shaft seal", "Leak test"]},
        {"question": "What is the next step after step 2 of pump px4?", "qtype": 5, "next_step": None},
        {"question": "Does the assembly of pump px4 require laser marking?", "qtype": 6, "value": False},
    ]
    gold = tmp_path / "gold.jsonl"
    gold.write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
    result = run(gold_path=gold, documents=[doc])
    d = result.to_dict()
    by_type = {t["qtype"]: t for t in d["types"]}
    assert by_type[1]["accuracy"] == 0.5 and by_type[3]["scored"] == 0 and by_type[3]["accuracy"] is None
    assert d["SHA"] == 1.0  # types 4 and 6
    assert d["MHA"] == pytest.approx((0.5 + 1.0 + 1.0) / 3)  # types 1, 2, 5 (3 has nothing scored)
    assert d["PTWA"] == pytest.approx(0.5 * d["SHA"] + 0.5 * d["MHA"])
    assert [f["question"] for f in d["failures"]] == ["What is step 2 of pump px4?"]


def test_bench_qa_on_the_paper_questions():
    exe = Path(sys.executable).with_name("assemplanner")
    r = subprocess.run([str(exe), "bench", "qa", "--json"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["questions"] == 559 and d["scored"] == 548
    assert [t["questions"] for t in d["types"]] == [166, 74, 96, 19, 166, 38]
    assert d["failures"] == [] and d["PTWA"] == 1.0
