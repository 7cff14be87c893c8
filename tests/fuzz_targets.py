"""The fuzz targets: every reader of user input, and the property each must keep.

A target parses one input (text). Whatever the input, it either parses or raises one of its
`allowed` errors (the project's InputError, with a location: `file:line` or an option) and
never another exception; a target with a store also leaves the store as it was. Inputs are
drawn by hypothesis: mutations of the target's valid seed documents (spans deleted, cut,
repeated; lines duplicated, dropped, swapped; numbers replaced by extreme values; separators
and control characters inserted), token soup from the seeds, and random text.

`tests/test_fuzz.py` runs every target for a few hundred cases; `benchmarks/bench_fuzz.py`
runs them for longer and counts cases and failures. To add a target (the plan reader of
`assemplanner check`, say), register it here:

    register(Target(
        name="plan.check",
        parse=lambda ctx, text: read_plan_text(text, "plan.json"),
        seeds=lambda: [Path(".../valve_plan.json").read_text()],
    ))

`parse(ctx, text)` gets the target's context (what `setup(workdir)` returned, else None);
`snapshot(ctx)` (optional) is compared before and after: equal, or the case fails.
"""

from __future__ import annotations

import contextlib
import copy
import io
import json
import random
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Optional

from assemplanner.errors import AssemPlannerError, CheckFailed, InputError

REPO = Path(__file__).resolve().parents[1]
PAPER = REPO / "benchmarks" / "data" / "assemplanner-paper"


@dataclass
class Target:
    name: str
    parse: Callable[[Any, str], Any]
    seeds: Callable[[], list[str]]
    allowed: tuple[type[BaseException], ...] = (InputError,)
    setup: Optional[Callable[[Path], Any]] = None
    teardown: Optional[Callable[[Any], None]] = None
    snapshot: Optional[Callable[[Any], Any]] = None
    snapshot_each: bool = False  # compare after every case (else once, after all cases)
    examples: int = 200  # cases per run of the test suite
    max_size: int = 20000  # characters of an input
    dump: Optional[Callable[[Any], str]] = None  # seeds are JSON: also mutate the parsed tree, written back by this
    found: list[str] = field(default_factory=list)  # inputs that once broke the property: always run first


TARGETS: dict[str, Target] = {}


def register(target: Target) -> Target:
    TARGETS[target.name] = target
    return target


class Violation(AssertionError):
    """A case broke the property (another exception, no location, or a changed store)."""


def check_case(target: Target, ctx: Any, text: str) -> None:
    """Run one case; raise Violation when the property does not hold."""
    try:
        target.parse(ctx, text)
    except target.allowed as exc:
        if isinstance(exc, AssemPlannerError):
            if not str(exc.message).strip():
                raise Violation(f"{target.name}: {type(exc).__name__} without a message") from exc
            if isinstance(exc, InputError) and not exc.where:
                raise Violation(f"{target.name}: InputError without a location: {exc}") from exc
            if "Traceback" in str(exc):
                raise Violation(f"{target.name}: a traceback inside the message: {exc}") from exc
    except Violation:
        raise
    except RecursionError as exc:
        raise Violation(f"{target.name}: RecursionError") from exc
    except Exception as exc:
        raise Violation(f"{target.name}: {type(exc).__name__}: {exc}") from exc


# ---------------------------------------------------------------------------- input strategies

EXTREMES = ["0", "-1", "-0", "1e308", "1e400", "-1e400", "nan", "NaN", "inf", "Infinity", "1e-320",
            "99999999999999999999999", "2147483648", "0.0001", "1,5", "0x10", "", "x", "١٢", "½", "1_000"]
SPECIALS = ["\x00", "\ufeff", "\r", "\r\n", "\n\n", "\t", "|", ",", ";", ":", "#", "-", "*", "<", ">", "{", "}",
            "[", "]", '"', "'", "\\", "`", "\u2028", "\x85", "\x0c", "\udcff", "é", "步骤", " ", "...", "%"]
NUMBER = re.compile(r"-?\d+(?:[.,]\d+)?(?:e[-+]?\d+)?", re.I)


class Draw:
    """Where the mutators take their choices from: hypothesis (the tests: choices it can
    shrink) or a seeded random.Random (the benchmark: about 20 times as many cases a second)."""

    def __init__(self, draw: Any = None, rng: Optional[random.Random] = None) -> None:
        self._draw, self._rng = draw, rng
        if draw is not None:
            from hypothesis import strategies as st

            self._st = st

    def integer(self, lo: int, hi: int) -> int:
        if self._draw is not None:
            return self._draw(self._st.integers(lo, hi))
        return self._rng.randint(lo, hi)

    def choice(self, seq: Any) -> Any:
        seq = list(seq)
        if self._draw is not None:
            return self._draw(self._st.sampled_from(seq))
        return seq[self._rng.randrange(len(seq))]

    def text(self, max_size: int) -> str:
        if self._draw is not None:
            return self._draw(self._st.text(max_size=max_size))
        n = self._rng.randint(0, max_size)
        out = []
        for _ in range(n):
            r = self._rng.random()
            if r < 0.6:
                out.append(chr(self._rng.randint(32, 126)))
            elif r < 0.7:
                out.append(self._rng.choice(SPECIALS))
            else:
                c = self._rng.randint(0, 0x10FFFF)
                out.append(chr(c) if not 0xD800 <= c <= 0xDFFF else "\ufffd")
        return "".join(out)

    def value(self) -> Any:
        k = self.integer(0, 3)
        if k == 0:
            return self.integer(-2**70, 2**70)
        if k == 1:
            return self.text(8)
        return copy.deepcopy(self.choice(VALUES))  # a copy: the listed [] and {} are shared


VALUES = [0, -1, 1, 10**400, -10**30, 1e308, -1e308, float("nan"), float("inf"), float("-inf"), 0.5, 1e-320,
          True, False, None, "", "x", "1", "-1", "1e400", [], {}, [[]], ["1", "1"], {"": ""}]


def mutate(d: Draw, seeds: list[str], max_size: int) -> str:
    """A seed with one to six mutations: spans deleted, characters inserted, numbers made
    extreme, a cut, lines duplicated, dropped, swapped, repeated or taken from another seed."""
    text = d.choice(seeds)
    for _ in range(d.integer(1, 6)):
        op = d.integer(0, 9)
        n = len(text)
        i = d.integer(0, n)
        if op == 0 and n:  # delete a span
            j = d.integer(i, min(n, i + 80))
            text = text[:i] + text[j:]
        elif op == 1:  # insert random characters
            text = text[:i] + d.text(12) + text[i:]
        elif op == 2:  # insert separators and control characters
            text = text[:i] + "".join(d.choice(SPECIALS) for _ in range(d.integer(1, 4))) + text[i:]
        elif op == 3:  # a number replaced by an extreme value
            nums = list(NUMBER.finditer(text))
            if nums:
                m = nums[d.integer(0, len(nums) - 1)]
                text = text[:m.start()] + d.choice(EXTREMES) + text[m.end():]
        elif op == 4:  # cut
            text = text[:i]
        else:  # line operations
            lines = text.split("\n")
            k = d.integer(0, max(0, len(lines) - 1))
            if op == 5:
                lines.insert(k, lines[k])
            elif op == 6 and len(lines) > 1:
                del lines[k]
            elif op == 7 and len(lines) > 1:
                k2 = d.integer(0, len(lines) - 1)
                lines[k], lines[k2] = lines[k2], lines[k]
            elif op == 8:
                lines[k:k + 1] = [lines[k]] * d.integer(2, 30)
            else:  # a line from another seed
                lines.insert(k, d.choice(d.choice(seeds).split("\n")))
            text = "\n".join(lines)
    return text[:max_size]


def soup(d: Draw, tokens: list[str], max_size: int) -> str:
    """Tokens of the seeds in a random order, with random separators."""
    seps = [" ", " ", " ", "\n", ", ", ". ", ": ", "|", "\t"]
    return "".join(d.choice(tokens) + d.choice(seps) for _ in range(d.integer(0, 60)))[:max_size]


def tree(d: Draw, json_seeds: list[str], dump: Callable[[Any], str], max_size: int) -> str:
    """A JSON seed parsed, a few of its values replaced, keys dropped or added, entries
    repeated, then written back (so the mutated file is still well-formed JSON or YAML)."""
    data = json.loads(d.choice(json_seeds))
    for _ in range(d.integer(1, 5)):
        node, path = data, []
        while isinstance(node, (dict, list)) and node and d.integer(0, 3) > 0:
            key = d.choice(sorted(node) if isinstance(node, dict) else range(len(node)))
            path.append((node, key))
            node = node[key]
        if not path:
            continue
        parent, key = path[-1]
        op = d.integer(0, 3)
        if op == 0 and isinstance(parent, dict):
            del parent[key]
        elif op == 1 and isinstance(parent, list):
            parent.insert(key, copy.deepcopy(parent[key]))
        elif op == 2 and isinstance(parent, dict):
            parent[d.text(6)] = d.value()
        else:
            parent[key] = d.value()
    return dump(data)[:max_size]


class Generator:
    """A target's inputs: mutated seeds (half of them), token soup, random text, the seeds
    themselves, and for JSON seeds mutated trees."""

    def __init__(self, target: Target) -> None:
        self.target = target
        self.seeds = target.seeds() or [""]
        self.tokens = sorted({t for s in self.seeds for t in re.findall(r"\w+|[^\w\s]", s)}) or ["x"]
        self.json_seeds = []
        for seed in self.seeds:
            try:
                if isinstance(json.loads(seed), (dict, list)):
                    self.json_seeds.append(seed)
            except ValueError:
                pass

    def __call__(self, d: Draw) -> str:
        size = self.target.max_size
        k = d.integer(0, 9 if self.target.dump and self.json_seeds else 6)
        if k <= 2:
            return mutate(d, self.seeds, size)
        if k == 3:
            return soup(d, self.tokens, size)
        if k == 4:
            return d.text(300)
        if k <= 6:
            return d.choice(self.seeds) if k == 5 else mutate(d, self.seeds, size)
        return tree(d, self.json_seeds, self.target.dump, size)


def inputs(target: Target):
    """The hypothesis strategy of a target's inputs."""
    from hypothesis import strategies as st

    gen = Generator(target)
    return st.composite(lambda draw: gen(Draw(draw=draw)))()


def _json_dump(data: Any) -> str:
    return json.dumps(data, indent=1, ensure_ascii=False)


def _yaml_dump(data: Any) -> str:
    import yaml

    try:
        return yaml.safe_dump(data, sort_keys=False, allow_unicode=True)
    except (yaml.YAMLError, OverflowError, ValueError):
        return _json_dump(data)  # JSON is YAML


# ---------------------------------------------------------------------------- running

@dataclass
class Report:
    target: str
    cases: int = 0
    failures: int = 0
    seconds: float = 0.0
    first: list[dict[str, str]] = field(default_factory=list)  # the first distinct failures

    def to_dict(self) -> dict[str, Any]:
        return {"target": self.target, "cases": self.cases, "failures": self.failures,
                "seconds": round(self.seconds, 2), "first_failures": self.first}


class _TimeUp(BaseException):
    """Raised through hypothesis to end a run at its time cap (not an Exception: not a failure)."""


def run(target: Target, workdir: Path, examples: int, collect: bool = False, time_cap: Optional[float] = None,
        derandomize: bool = True, engine: str = "hypothesis", seed: Optional[int] = None) -> Report:
    """Run a target for `examples` cases. `collect=False` (the tests): the first violation
    raises, shrunk by hypothesis to a small input. `collect=True` (the benchmark): violations
    are counted and the first few distinct ones kept, and the run goes on to the end or to
    `time_cap` seconds. `engine="random"` draws the same mutations from random.Random
    (`seed`) instead of hypothesis: no shrinking, far more cases a second."""
    from hypothesis import HealthCheck, Phase, given, settings

    report = Report(target.name)
    workdir.mkdir(parents=True, exist_ok=True)
    ctx = target.setup(workdir) if target.setup else None
    seen: set[str] = set()
    start = time.monotonic()
    try:
        before = target.snapshot(ctx) if target.snapshot else None

        def one(text: str) -> None:
            if time_cap is not None and time.monotonic() - start > time_cap:
                raise _TimeUp
            report.cases += 1
            try:
                check_case(target, ctx, text)
                if target.snapshot and target.snapshot_each and target.snapshot(ctx) != before:
                    raise Violation(f"{target.name}: the store changed")
            except Violation as exc:
                if not collect:
                    raise
                report.failures += 1
                cause = exc.__cause__
                key = f"{type(cause).__name__}: {str(cause)[:80]}" if cause else str(exc)[:120]
                key = re.sub(r"\d+", "N", key)
                if key not in seen and len(report.first) < 10:
                    seen.add(key)
                    report.first.append({"error": str(exc)[:300], "input": text[:300]})

        for text in target.found:
            one(text)
        if engine == "random":
            rng = random.Random(seed)
            gen = Generator(target)
            draw = Draw(rng=rng)
            try:
                for _ in range(examples):
                    one(gen(draw))
            except _TimeUp:
                pass
            if target.snapshot and not target.snapshot_each and target.snapshot(ctx) != before:
                raise Violation(f"{target.name}: the store changed during the run")
            return report
        prop = settings(
            max_examples=examples, deadline=None, database=None, derandomize=derandomize,
            phases=[Phase.explicit, Phase.generate] if collect else [Phase.explicit, Phase.generate, Phase.shrink],
            suppress_health_check=list(HealthCheck), report_multiple_bugs=False,
        )(given(inputs(target))(one))
        try:
            if collect:  # hypothesis prints a reproduction seed for the _TimeUp that ends a capped run
                with contextlib.redirect_stdout(io.StringIO()):
                    prop()
            else:
                prop()
        except _TimeUp:
            pass
        if target.snapshot and not target.snapshot_each and target.snapshot(ctx) != before:
            raise Violation(f"{target.name}: the store changed during the run")
    finally:
        if target.teardown:
            target.teardown(ctx)
        report.seconds = time.monotonic() - start
    return report


# ---------------------------------------------------------------------------- the targets

def _lines(path: Path, n: int) -> str:
    return "\n".join(path.read_text(encoding="utf-8").splitlines()[:n]) + "\n"


def _file_reader(fmt: str, suffix: str):
    """Read one document through the path ingest takes (decode, detect or the given reader,
    the document checks, the RDF statements), from a file the case writes."""

    def setup(workdir: Path) -> Path:
        workdir.mkdir(parents=True, exist_ok=True)
        return workdir

    def parse(workdir: Path, text: str) -> Any:
        from assemplanner.knowledge.ingest import read_document

        path = workdir / f"doc{suffix}"
        path.write_bytes(text.encode("utf-8", "surrogateescape"))
        return read_document(path, fmt)

    return setup, parse


def _document_model_json() -> str:
    from assemplanner.knowledge.readers import read_products

    products = read_products((REPO / "kb" / "prv1.md").read_text(encoding="utf-8"), "prv1.md", "markdown")
    return json.dumps({"products": [p.to_dict() for p in products]}, indent=1)


def _document_model_yaml() -> str:
    import yaml

    return yaml.safe_dump(json.loads(_document_model_json()), sort_keys=False)


def _turtle() -> str:
    from assemplanner.knowledge.ingest import read_document

    _doc, graphs = read_document(REPO / "kb" / "prv1.md")
    lines = [t for ts in graphs.values() for t in ts][:60]
    return "\n".join(lines) + "\n"


TABLE_SEED = (
    "Product,Op,Operation,Description,Tool,Parts,Time (s),After\n"
    "vx1,10,Press,Press the valve seat,pressing tool,1 valve seat S1 (assembly); valve body B1 (base),12,\n"
    "vx1,20,Screw,Screw the cover on,electric screwdriver,4 screws M4,8,10\n"
    "vx1,30,Test,Leak test,leak tester,,30,20\n"
)
NUMBERED_SEED = (
    "Assembly Process for valve vx1\n"
    "1. Press: press the seat. Tool: pressing tool. Part: 1 valve seat s1, 1 valve body b1. Time: 31 s.\n"
    "2. Screw: screw the cover. Tool: electric screwdriver. Part: 4 screws m4. Time: 1.5 min. After: 1.\n"
    "3. Test: leak test. Tool: leak tester. Time: 0:45. After: 1, 2.\n"
)


def _reader_seeds(fmt: str) -> Callable[[], list[str]]:
    def seeds() -> list[str]:
        if fmt == "numbered":
            return [NUMBERED_SEED, _lines(PAPER / "QA" / "data_valve.txt", 40)]
        if fmt == "prose":
            return [_lines(PAPER / "QA" / "data_connector.txt", 40)]
        if fmt == "markdown":
            return [(REPO / "kb" / "prv1.md").read_text(encoding="utf-8")]
        if fmt == "table":
            return [TABLE_SEED, TABLE_SEED.replace(",", "\t")]
        if fmt == "json":
            return [_document_model_json()]
        if fmt == "yaml":  # JSON is YAML: the tree mutations parse it as JSON, the text ones see YAML-looking text too
            return [_document_model_yaml(), _document_model_json()]
        if fmt == "rdf":
            return [_turtle()]
        # auto: the layout detected from the content
        return [NUMBERED_SEED, _lines(PAPER / "QA" / "data_connector.txt", 20),
                (REPO / "kb" / "prv1.md").read_text(encoding="utf-8")]
    return seeds


for _fmt, _suffix in (("numbered", ".txt"), ("prose", ".txt"), ("markdown", ".md"), ("table", ".csv"),
                      ("json", ".json"), ("yaml", ".yaml"), ("rdf", ".ttl"), ("auto", ".txt")):
    _setup, _parse = _file_reader(_fmt, _suffix)
    register(Target(name=f"reader.{_fmt}", parse=_parse, seeds=_reader_seeds(_fmt), setup=_setup,
                    dump={"json": _json_dump, "yaml": _yaml_dump}.get(_fmt)))


# Balance problem files (assemplanner.balance.formats and Problem.from_dict).
IN2_SEED = "11\n6\n5\n4\n5\n4\n5\n1\n4\n4\n5\n2\n1,2\n1,3\n1,4\n1,5\n2,6\n3,7\n4,7\n5,7\n6,8\n7,9\n8,10\n9,11\n10,11\n-1,-1\nJackson (1956)\n"
ALB_SEED = ("<number of tasks>\n5\n<cycle time>\n10\n<order strength>\n0,500\n<task times>\n1 3\n2 4\n3 5\n4 2\n5 6\n"
            "<precedence relations>\n1,2\n1,3\n2,4\n3,5\n<end>\n")


def _balance_seeds(kind: str) -> Callable[[], list[str]]:
    def seeds() -> list[str]:
        if kind == "in2":
            return [IN2_SEED]
        if kind == "alb":
            return [ALB_SEED]
        return [(REPO / "benchmarks" / "data" / "valve" / "valve_table2.json").read_text(encoding="utf-8")]
    return seeds


def _balance_parse(kind: str):
    def parse(_ctx: Any, text: str) -> Any:
        from assemplanner.balance import formats

        if kind == "in2":
            return formats.read_in2_text(text, "line.IN2", name="line")
        if kind == "alb":
            return formats.read_alb_text(text, "line.alb", name="line")
        return formats.read_json_text(text, "line.json")
    return parse


def _balance_solve(kind: str):
    """Read, then solve what was read (heuristic, a short limit): the numbers a file can hold
    must not break the solver's set-up or its messages either."""
    read = _balance_parse(kind)

    def parse(ctx: Any, text: str) -> Any:
        from assemplanner.balance.solvers import solve

        problem = read(ctx, text)
        if problem.cycle_time is None and problem.stations is None:
            problem = problem.copy_with(stations=min(3, problem.n))
        return solve(problem, solver="heuristic", time_limit=0.05)
    return parse


for _kind in ("in2", "alb", "json"):
    _dump = _json_dump if _kind == "json" else None
    register(Target(name=f"balance.{_kind}", parse=_balance_parse(_kind), seeds=_balance_seeds(_kind), dump=_dump))
    register(Target(name=f"balance.{_kind}+solve", parse=_balance_solve(_kind), seeds=_balance_seeds(_kind),
                    allowed=(InputError, CheckFailed), examples=100, dump=_dump))


# Questions: the parser alone, and the whole engine over a real store (which must not change).
def _questions() -> list[str]:
    out = []
    for path in sorted((PAPER / "QA" / "questions-reference").glob("questions_*.json")):
        out += [q["question"] for q in json.loads(path.read_text(encoding="utf-8"))[::25]]
    return out + ["Which step of connector cm1 uses part p17?", "Is part p201 used in prv1?",
                  "What tools does prv1 need?", "How long does prv1 take?"]


def _catalog():
    from assemplanner.knowledge.qa.parse import Catalog

    ids = {f"cm{i}": "connector" for i in range(1, 20)} | {f"cn{i}": "valve" for i in range(1, 20)}
    return Catalog(products={**ids, "prv1": "pressure reducing valve"})


def _qa_parse(ctx: Any, text: str) -> Any:
    from assemplanner.knowledge.qa.parse import parse

    if ctx is None:
        raise RuntimeError("no catalog")
    return parse(text, ctx)


register(Target(name="qa.parse", parse=_qa_parse, seeds=_questions, setup=lambda _w: _catalog(), max_size=400))


def _store_setup(workdir: Path) -> Any:
    from assemplanner.knowledge.ingest import ingest_paths
    from assemplanner.knowledge.store import open_knowledge_base

    kb_dir = workdir / "kb"
    kb_dir.mkdir(parents=True, exist_ok=True)
    with open_knowledge_base(kb_dir=kb_dir, write=True) as store:
        ingest_paths(store, [REPO / "kb" / "prv1.md", PAPER / "QA" / "data_connector.txt"])
    return kb_dir


class _QAContext:
    def __init__(self, workdir: Path) -> None:
        from assemplanner.knowledge.qa import QAEngine
        from assemplanner.knowledge.store import open_knowledge_base

        self.kb_dir = _store_setup(workdir)
        self.store = open_knowledge_base(kb_dir=self.kb_dir)
        self.engine = QAEngine(self.store)


def _qa_state(ctx: _QAContext) -> Any:
    return _store_digest(ctx.store)


register(Target(
    name="qa.answer", parse=lambda ctx, text: ctx.engine.ask(text), seeds=_questions, setup=_QAContext,
    teardown=lambda ctx: ctx.store.close(), snapshot=_qa_state, allowed=(InputError, CheckFailed),
    examples=150, max_size=400,
))


class _IngestContext:
    """One store opened for writing for the whole run, holding prv1 and the paper's connectors."""

    def __init__(self, workdir: Path) -> None:
        from assemplanner.knowledge.store import open_knowledge_base

        self.kb_dir = _store_setup(workdir)
        self.store = open_knowledge_base(kb_dir=self.kb_dir, write=True)
        self.incoming = workdir / "incoming" / "fuzzed.txt"
        self.incoming.parent.mkdir(parents=True, exist_ok=True)

    def state(self) -> Any:
        return _store_digest(self.store)


def _store_digest(store: Any) -> str:
    """Every quad of the store, as one digest (straight from pyoxigraph when the store is the
    embedded one: the SPARQL way converts 30k rows into Python terms, 0.3 s a call)."""
    import hashlib

    raw = getattr(store, "_store", None)
    if raw is not None and hasattr(raw, "quads_for_pattern"):
        quads = sorted(str(q) for q in raw.quads_for_pattern(None, None, None, None))
    else:
        rows = store.query("SELECT ?g ?s ?p ?o WHERE { GRAPH ?g { ?s ?p ?o } }", union=False).rows
        quads = sorted(" ".join(str(t) for t in r.values()) for r in rows)
    return hashlib.sha256("\n".join(quads).encode("utf-8", "surrogatepass")).hexdigest() + f":{len(quads)}"


def _ingest_case(ctx: _IngestContext, text: str) -> Any:
    """Ingest one fuzzed document beside the ones already there: a document that fails leaves
    the store exactly as it was; one that reads is taken out again (so the next case starts
    from the same store)."""
    from assemplanner.knowledge.ingest import ingest_paths

    ctx.incoming.write_bytes(text.encode("utf-8", "surrogateescape"))
    before = ctx.state()
    [result] = ingest_paths(ctx.store, [ctx.incoming])
    if result.status == "failed":
        if not result.error or ":" not in result.error:
            raise Violation(f"ingest failed without a location: {result.error!r}")
        if ctx.state() != before:
            raise Violation(f"a failed ingest changed the store ({result.error})")
    else:
        ctx.store.remove_document(ctx.incoming.name)
    return result


register(Target(
    name="ingest.store", parse=_ingest_case, seeds=_reader_seeds("auto"), setup=_IngestContext,
    teardown=lambda ctx: ctx.store.close(), snapshot=lambda ctx: ctx.state(), examples=60, max_size=3000,
))


# Inputs the fuzzer found breaking the property (fixed since); each is run before every fuzz run.
TARGETS["balance.alb"].found += [
    "<number of tasks>\n-1\n<order strength>\n10\n<cycle time>\n0,500\n<task times>",  # StopIteration
    "<number of tasks>\n99999999999999999\n<task times>\n1 3\n<end>\n",  # a set of all n tasks: out of memory
]
TARGETS["balance.json"].found += [
    '{"tasks": [{"id": "1", "time": 3}], "precedence": -1, "stations": 1}',  # TypeError
    '{"tasks": [{"id": "1", "time": 3}], "cycle_time": 1' + "0" * 400 + "}",  # OverflowError
]
TARGETS["reader.table"].found += [
    "Product,Op,Operation,Description,Tool,Parts,Time (s),After\nvx1,\x85|\nvx1,\x85|\n\n\x0c10,P",  # IndexError
]


# ---------------------------------------------------------------------------- the plan reader of `check`


class _PlanContext:
    """prv1's knowledge base, the valve cell and a real plan of it: the seed every case mutates."""

    def __init__(self, workdir: Path) -> None:
        from assemplanner.knowledge.store import open_knowledge_base
        from assemplanner.plan.agent import Request
        from assemplanner.plan.planner import make_plan
        from assemplanner.scene import load_scene

        kb_dir = workdir / "plan-kb"
        kb_dir.mkdir(parents=True, exist_ok=True)
        (kb_dir / "prv1.md").write_bytes((REPO / "kb" / "prv1.md").read_bytes())
        self.store = open_knowledge_base(kb_dir=kb_dir)
        self.scene = load_scene()
        self.product = self.store.load_product("prv1")
        self.seed = json.dumps(make_plan(Request("prv1"), self.store, self.scene).plan, indent=1)


def _check_plan(ctx: Any, text: str) -> Any:
    from assemplanner.plan.checker import check_plan, read_plan

    plan = read_plan(text, "plan.json")
    if plan["product"].strip().lower() != "prv1":
        raise InputError(f"the plan is for product {plan['product']!r}", "plan.json")  # as `check` refuses it
    report = check_plan(plan, ctx.product, ctx.scene)
    assert isinstance(report["valid"], bool) and all(v["message"] for v in report["violations"])
    return report


_PLAN_CTX: list[Any] = []


def _plan_seeds() -> list[str]:
    return [_PLAN_CTX[0].seed] if _PLAN_CTX else []


def _plan_setup(workdir: Path) -> Any:
    ctx = _PlanContext(workdir)
    _PLAN_CTX[:] = [ctx]
    return ctx


register(Target(name="plan.check", parse=_check_plan, seeds=_plan_seeds, setup=_plan_setup,
                teardown=lambda ctx: ctx.store.close(), dump=lambda tree: json.dumps(tree), examples=150))


# ---------------------------------------------------------------------------- the input reader of `replay`


class _ReplayContext(_PlanContext):
    """A plan of prv1 and its skills program: `replay` takes either."""

    def __init__(self, workdir: Path) -> None:
        from assemplanner.skills.program import map_plan

        super().__init__(workdir)
        self.program_seed = json.dumps(map_plan(json.loads(self.seed), self.scene), indent=1)
        self.incoming = workdir / "replay-input.json"


_REPLAY_CTX: list[Any] = []


def _replay_setup(workdir: Path) -> Any:
    ctx = _ReplayContext(workdir)
    _REPLAY_CTX[:] = [ctx]
    return ctx


def _replay_input(ctx: Any, text: str) -> Any:
    """Read a fuzzed plan or program the way `replay` does, up to the program it would run."""
    from assemplanner.sim import load_input

    ctx.incoming.write_bytes(text.encode("utf-8", "surrogateescape"))
    return load_input(ctx.incoming, ctx.scene)


register(Target(name="replay.input", parse=_replay_input,
                seeds=lambda: [_REPLAY_CTX[0].seed, _REPLAY_CTX[0].program_seed] if _REPLAY_CTX else [],
                setup=_replay_setup, teardown=lambda ctx: ctx.store.close(), dump=lambda tree: json.dumps(tree),
                examples=120))
TARGETS["replay.input"].found += ["\udc94\udcff{}"]  # not UTF-8: a UnicodeDecodeError traceback
