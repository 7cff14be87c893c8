"""The time limit's parts: progress reports, the tie-breakers' own budget, cancellable model
builds. (No timing is asserted here: benchmarks/bench_time_limit.py measures the limit.)"""

from __future__ import annotations

from pathlib import Path

import pytest

from assemplanner.balance import exact
from assemplanner.balance import heuristic as H
from assemplanner.balance.formats import read_problem
from assemplanner.balance.solution import Progress
from assemplanner.balance.solvers import solve

VALVE = Path(__file__).resolve().parents[1] / "benchmarks" / "data" / "valve" / "valve_table2.json"


def test_progress_reports_best_bound_and_stage():
    events: list[Progress] = []
    sol = solve(read_problem(VALVE).copy_with(stations=5), time_limit=20, progress=events.append)
    assert events, "the exact solver reported nothing"
    assert {e.stage for e in events} <= {"search", "tie-break"}
    assert events[0].stage == "search" and events[-1].stage == "tie-break"
    assert all(e.objective == "salbp2" and e.unit == "s" for e in events)
    assert [e.elapsed for e in events] == sorted(e.elapsed for e in events)
    last = events[-1]
    assert last.best == sol.cycle_time == 240 and last.bound == 240
    for e in events:
        assert e.bound is not None and (e.best is None or e.bound <= e.best)


def test_progress_for_salbp1_counts_stations():
    events: list[Progress] = []
    solve(read_problem(VALVE).copy_with(cycle_time=300), objective="salbp1", time_limit=20, tie_break=False,
          progress=events.append)
    assert events and all(e.unit == "stations" and e.stage == "search" for e in events)


def test_tie_break_budget_is_reported_and_can_be_zero():
    p = read_problem(VALVE).copy_with(stations=5)
    sol = solve(p, time_limit=20, tie_break_time=0)
    assert sol.tie_break == "skipped" and sol.tie_break_seconds is not None
    assert sol.status == "optimal" and sol.cycle_time == 240  # the objective does not wait on the tie-breakers
    d = sol.to_dict()
    assert d["tie_break"] == "skipped" and "tie_break_seconds" in d
    sol = solve(p, time_limit=20)
    assert sol.tie_break in ("optimal", "feasible")
    assert 0 <= sol.tie_break_seconds <= sol.time_seconds
    assert "tie_break_seconds" not in solve(p, time_limit=20, tie_break=False).to_dict()


def test_a_model_build_stops_when_asked():
    ctx = H.Context.build(read_problem(VALVE))
    asked = []

    def abort() -> bool:
        asked.append(1)
        return True

    with pytest.raises(exact.Aborted):
        exact.Model(ctx, 250, 5, False, abort=abort)
    assert asked
    model = exact.Model(ctx, 250, 5, False, abort=lambda: False)  # not asked to stop: built
    assert model.x


def test_cp_model_import_is_shared():
    assert exact.cp_model_ready(None) in (True, False)
    import time

    assert exact.cp_model_ready(time.monotonic() + 120)
    assert exact.cp_model_ready(None, start=False)
