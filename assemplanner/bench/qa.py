"""`bench qa`: the paper's Table 1 (paper §4.2) on its 559 connector questions, scored by structure.

The paper scores with an LLM judge; its reference answers use another part-numbering scheme
and contain errors (benchmarks/data/assemplanner-paper/UPSTREAM-README.md). We score against
the structured gold derived from the document itself (gold/connector_qa_gold.jsonl, rules in
gold/README.md), matched by question text, case-insensitive, part IDs read with `\\bp\\d+\\b`:

1, 2  the answer's part-ID set equals `ids` (1 also needs the operation name);
3     "previous" for the previous step assembly, else every gold ID, or for ID-less parts the
      gold name or one ID of `ids_elsewhere`;
4     every operation name appears, in order;
5     as 1 for the next step, or, with no next step, "no next step" and no part ID;
6     the answer starts with yes/required or no/not required, as `value` says.
Rows with "answerable": false are not scored. SHA = mean of types 4 and 6; MHA = mean of
types 1, 2, 3 and 5; PTWA = 0.5 SHA + 0.5 MHA.
"""

from __future__ import annotations

import json
import re
import statistics
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Optional

PART_ID = re.compile(r"\bp\d+\b", re.IGNORECASE)

QTYPES = {
    1: "single step query",
    2: "parts & tools query",
    3: "role identification",
    4: "complete process",
    5: "next step prediction",
    6: "binary classification",
}
SINGLE_HOP = (4, 6)
MULTI_HOP = (1, 2, 3, 5)


def default_data_dir() -> Path:
    """The vendored paper data: benchmarks/data/assemplanner-paper (package data when installed)."""
    from assemplanner.bench.data import data_dir

    return data_dir() / "assemplanner-paper"


def load_gold(path: Path) -> list[dict[str, Any]]:
    from assemplanner.errors import InputError

    rows = []
    try:
        with open(path, encoding="utf-8") as fh:
            for n, line in enumerate(fh, start=1):
                if line.strip():
                    try:
                        rows.append(json.loads(line))
                    except ValueError as exc:
                        raise InputError(f"not a JSON line: {exc}", f"{path}:{n}") from None
    except OSError as exc:
        raise InputError(f"cannot read the gold file: {exc.strerror}", str(path)) from None
    return rows


def _ids(text: str) -> set[str]:
    return {m.lower() for m in PART_ID.findall(text)}


def score(row: dict[str, Any], answer: str) -> Optional[bool]:
    """True/False by the gold rules; None for a row that is not scored (unanswerable)."""
    if row.get("answerable") is False:
        return None
    a = answer.lower()
    t = row["qtype"]
    if t in (1, 2):
        ok = _ids(answer) == {i.lower() for i in row["ids"]}
        return ok and (t == 2 or row["operation"].lower() in a)
    if t == 3:
        gold = row["gold"]
        if gold["name"].lower() == "previous step assembly":
            return "previous" in a
        ids = [i.lower() for i in gold.get("ids", [])]
        if ids:
            return all(i in _ids(answer) for i in ids)
        elsewhere = [i.lower() for i in gold.get("ids_elsewhere", [])]
        return gold["name"].lower() in a or any(i in _ids(answer) for i in elsewhere)
    if t == 4:
        pos = 0
        for op in row["operations"]:
            found = a.find(op.lower(), pos)
            if found < 0:
                return False
            pos = found + len(op)
        return True
    if t == 5:
        if row.get("next_step") is None:
            return bool(re.search(r"\bno (?:next|following|further|subsequent) step\b", a)) and not _ids(answer)
        return _ids(answer) == {i.lower() for i in row["ids"]} and row["operation"].lower() in a
    if t == 6:
        head = a.lstrip(" \"'*")
        yes = head.startswith(("yes", "required"))
        no = head.startswith(("no", "not required"))
        return yes if row["value"] else (no and not yes)
    raise ValueError(f"unknown qtype {t}")


@dataclass
class TypeResult:
    qtype: int
    name: str
    count: int = 0
    scored: int = 0
    correct: int = 0

    @property
    def accuracy(self) -> Optional[float]:
        return self.correct / self.scored if self.scored else None

    def to_dict(self) -> dict[str, Any]:
        return {
            "qtype": self.qtype,
            "type": self.name,
            "questions": self.count,
            "scored": self.scored,
            "correct": self.correct,
            "accuracy": self.accuracy,
        }


@dataclass
class BenchResult:
    types: list[TypeResult]
    latencies_ms: list[float]
    total_s: float
    setup_s: float
    failures: list[dict[str, Any]] = field(default_factory=list)
    gold_path: str = ""
    documents: list[str] = field(default_factory=list)
    model: Optional[str] = None

    def _mean(self, qtypes: Iterable[int]) -> Optional[float]:
        vals = [t.accuracy for t in self.types if t.qtype in qtypes and t.accuracy is not None]
        return sum(vals) / len(vals) if vals else None

    @property
    def sha(self) -> Optional[float]:
        return self._mean(SINGLE_HOP)

    @property
    def mha(self) -> Optional[float]:
        return self._mean(MULTI_HOP)

    @property
    def ptwa(self) -> Optional[float]:
        if self.sha is None or self.mha is None:
            return None
        return 0.5 * self.sha + 0.5 * self.mha

    def to_dict(self) -> dict[str, Any]:
        lat = sorted(self.latencies_ms)
        return {
            "benchmark": "qa",
            "gold": self.gold_path,
            "documents": self.documents,
            "engine": f"llm ({self.model})" if self.model else "embedded",
            "types": [t.to_dict() for t in self.types],
            "questions": sum(t.count for t in self.types),
            "scored": sum(t.scored for t in self.types),
            "correct": sum(t.correct for t in self.types),
            "SHA": self.sha,
            "MHA": self.mha,
            "PTWA": self.ptwa,
            "latency_ms": {
                "median": statistics.median(lat) if lat else None,
                "p95": lat[int(0.95 * (len(lat) - 1))] if lat else None,
                "max": lat[-1] if lat else None,
            },
            "setup_s": round(self.setup_s, 3),
            "total_s": round(self.total_s, 3),
            "failures": self.failures,
        }


def run(
    gold_path: Optional[Path] = None,
    documents: Optional[list[Path]] = None,
    kb_dir: Optional[Path] = None,
    model: Optional[str] = None,
    started: Optional[float] = None,
) -> BenchResult:
    """Ingest the paper's connector document into a fresh store, ask every gold question, score.

    `started` is the process start (for 'whole run including start-up'); defaults to now.
    """
    from assemplanner.knowledge.ingest import ingest_paths
    from assemplanner.knowledge.qa import QAEngine
    from assemplanner.knowledge.store import LocalKnowledgeBase
    from assemplanner.errors import InputError

    t0 = started if started is not None else time.perf_counter()
    data = default_data_dir()
    gold_path = Path(gold_path) if gold_path else data / "gold" / "connector_qa_gold.jsonl"
    documents = [Path(p) for p in documents] if documents else [data / "QA" / "data_connector.txt"]
    gold = load_gold(gold_path)

    with tempfile.TemporaryDirectory(prefix="assemplanner-bench-qa-") as tmp:
        folder = Path(kb_dir) if kb_dir else Path(tmp) / "kb"
        with LocalKnowledgeBase(folder, write=True) as kb:
            results = ingest_paths(kb, documents)
        failed = [r for r in results if r.status == "failed"]
        if failed:
            raise InputError(f"a benchmark document does not load: {failed[0].error}", failed[0].path)
        kb = LocalKnowledgeBase(folder)
        try:
            engine = QAEngine(kb, model=model, index_dir=Path(tmp) / "index")
            engine.catalog()
            setup = time.perf_counter() - t0
            types = {t: TypeResult(t, QTYPES[t]) for t in QTYPES}
            latencies: list[float] = []
            failures: list[dict[str, Any]] = []
            for row in gold:
                t = types[row["qtype"]]
                t.count += 1
                q0 = time.perf_counter()
                answer = engine.ask(row["question"])
                latencies.append((time.perf_counter() - q0) * 1000)
                ok = score(row, answer.text)
                if ok is None:
                    continue
                t.scored += 1
                if ok:
                    t.correct += 1
                else:
                    failures.append({"question": row["question"], "qtype": row["qtype"], "answer": answer.text})
        finally:
            kb.close()
    return BenchResult(
        types=[types[t] for t in sorted(types)],
        latencies_ms=latencies,
        total_s=time.perf_counter() - t0,
        setup_s=setup,
        failures=failures,
        gold_path=str(gold_path),
        documents=[str(d) for d in documents],
        model=model,
    )


# ---------------------------------------------------------------------------- held-out sets

HELDOUT_RULES = """A held-out set is a folder with docs/ (process documents in any layout the readers take)
and questions.jsonl, one {"category", "question", "expect"} object a line. `expect` holds any of:
all (strings that must appear, case-insensitive), none (strings that must not), ids (the exact
set of part IDs the answer names), pattern (a regular expression the answer must match), yes
(the answer starts with yes / no), refuse (the engine must say it cannot answer: answerable
false and no part ID). An answer is correct when it is answerable (unless refuse) and meets
every rule; wrong when it is answerable and misses one (an answer to another question), or
answers a question it should refuse; missed when the engine says it cannot answer a question
the documents answer."""


def default_heldout_dir() -> Path:
    return default_data_dir().parent / "qa-heldout"


def score_expect(expect: dict[str, Any], answer: str, answerable: bool) -> str:
    """'correct', 'wrong' or 'missed' by the held-out rules (HELDOUT_RULES)."""
    a = answer.lower()
    if expect.get("refuse"):
        return "correct" if not answerable and not _ids(answer) else "wrong"
    if not answerable:
        return "missed"
    ok = all(s.lower() in a for s in expect.get("all", []))
    ok = ok and not any(s.lower() in a for s in expect.get("none", []))
    if "ids" in expect:
        ok = ok and _ids(answer) == {i.lower() for i in expect["ids"]}
    if "pattern" in expect:
        ok = ok and re.search(expect["pattern"], answer, re.IGNORECASE) is not None
    if "yes" in expect:
        head = a.lstrip(" \"'*")
        ok = ok and head.startswith("yes" if expect["yes"] else "no")
    return "correct" if ok else "wrong"


@dataclass
class SetResult:
    name: str
    rows: list[dict[str, Any]]
    total_s: float

    def to_dict(self) -> dict[str, Any]:
        by_cat: dict[str, dict[str, int]] = {}
        for r in self.rows:
            c = by_cat.setdefault(r["category"], {"questions": 0, "correct": 0, "wrong": 0, "missed": 0})
            c["questions"] += 1
            c[r["verdict"]] += 1
        n = len(self.rows)
        correct = sum(1 for r in self.rows if r["verdict"] == "correct")
        wrong = sum(1 for r in self.rows if r["verdict"] == "wrong")
        return {
            "benchmark": "qa-heldout",
            "set": self.name,
            "questions": n,
            "correct": correct,
            "wrong": wrong,
            "missed": n - correct - wrong,
            "accuracy": correct / n if n else None,
            "categories": by_cat,
            "failures": [r for r in self.rows if r["verdict"] != "correct"],
            "total_s": round(self.total_s, 3),
        }


def run_set(set_dir: Path) -> SetResult:
    """Ingest a held-out set's documents into a fresh store and score its questions (HELDOUT_RULES)."""
    from assemplanner.errors import InputError
    from assemplanner.knowledge.ingest import ingest_paths
    from assemplanner.knowledge.qa import QAEngine
    from assemplanner.knowledge.store import LocalKnowledgeBase

    t0 = time.perf_counter()
    set_dir = Path(set_dir)
    qpath = set_dir / "questions.jsonl"
    if not (set_dir / "docs").is_dir() or not qpath.is_file():
        raise InputError("a held-out set is a folder with docs/ and questions.jsonl", str(set_dir))
    questions = load_gold(qpath)
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory(prefix="assemplanner-bench-qa-set-") as tmp:
        folder = Path(tmp) / "kb"
        with LocalKnowledgeBase(folder, write=True) as kb:
            results = ingest_paths(kb, [set_dir / "docs"])
        failed = [r for r in results if r.status == "failed"]
        if failed:
            raise InputError(f"a held-out document does not load: {failed[0].error}", failed[0].path)
        kb = LocalKnowledgeBase(folder)
        try:
            engine = QAEngine(kb, index_dir=Path(tmp) / "index")
            for n, q in enumerate(questions, start=1):
                if not isinstance(q, dict) or not isinstance(q.get("question"), str) or not isinstance(q.get("expect"), dict):
                    raise InputError('each line needs "question" and "expect"', f"{qpath}:{n}")
                answer = engine.ask(q["question"])
                verdict = score_expect(q["expect"], answer.text, answer.answerable)
                rows.append({"category": q.get("category", "other"), "question": q["question"], "verdict": verdict,
                             "answer": answer.text, "answerable": answer.answerable, "intent": answer.intent,
                             "expect": q["expect"]})
        finally:
            kb.close()
    return SetResult(set_dir.name, rows, time.perf_counter() - t0)
