"""Property-based fuzzing of every reader of user input (targets in tests/fuzz_targets.py).

Each target runs a few hundred cases here (deterministic: hypothesis derandomised, so a
failure reproduces); `FUZZ_EXAMPLES=N` runs N per target instead. Longer runs that count
cases and failures: `benchmarks/bench_fuzz.py`.
"""

from __future__ import annotations

import os

import pytest

from fuzz_targets import TARGETS, Target, Violation, check_case, run


@pytest.mark.parametrize("name", sorted(TARGETS))
def test_fuzz_target(name, tmp_path):
    target = TARGETS[name]
    examples = int(os.environ.get("FUZZ_EXAMPLES", target.examples))
    report = run(target, tmp_path, examples=examples)
    assert report.cases > 0


def test_every_seed_parses(tmp_path):
    """The seeds are valid documents: the fuzzer mutates inputs that work."""
    for name, target in sorted(TARGETS.items()):
        ctx = target.setup(tmp_path / name) if target.setup else None
        try:
            for seed in target.seeds():
                target.parse(ctx, seed)
        finally:
            if target.teardown:
                target.teardown(ctx)


def test_the_property_catches_a_bad_reader(tmp_path):
    """A reader that crashes, or raises InputError without a location, breaks the property."""
    from assemplanner.errors import InputError

    crash = Target(name="crash", parse=lambda _c, text: int(text), seeds=lambda: ["1"])
    with pytest.raises(Violation, match="ValueError"):
        check_case(crash, None, "x")
    nowhere = Target(name="nowhere", parse=lambda _c, text: (_ for _ in ()).throw(InputError("bad")), seeds=lambda: ["1"])
    with pytest.raises(Violation, match="without a location"):
        check_case(nowhere, None, "x")
    report = run(crash, tmp_path, examples=50, collect=True)
    assert report.failures > 0 and report.first
