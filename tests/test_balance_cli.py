"""`assemplanner balance`, `bench balance` and `bench salbp` through the real console entry."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
VALVE = REPO / "benchmarks" / "data" / "valve" / "valve_table2.json"
from kbtools import EXE
from shared_data import SALBP, needs_shared


def run(*args: str, cwd: Path | None = None, env: dict | None = None) -> subprocess.CompletedProcess:
    """The installed console script (the venv's `assemplanner`), as a user runs it: never
    `python -m` from the source tree, which would import the tree instead of the install.
    No COLUMNS: piped output must come out at full width by itself."""
    assert EXE, "the assemplanner console script is not installed next to this Python"
    full_env = {k: v for k, v in os.environ.items() if k != "COLUMNS"}
    full_env.update(env or {})
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=300, cwd=cwd, env=full_env)


def test_balance_file_json():
    r = run("balance", str(VALVE), "--json")
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert data["status"] == "optimal"
    assert data["cycle_time"] == 240
    assert data["lower_bound"] == 240
    assert len(data["stations"]) == 5
    st = data["stations"][0]
    assert set(st) >= {"index", "tasks", "load", "tools"}
    assert sorted(t for s in data["stations"] for t in s["tasks"]) == sorted(str(i) for i in range(1, 13))
    assert set(data["metrics"]) >= {"CT", "LBR", "NWU", "TCT", "NITC", "idle_time", "smoothness_index"}


def test_balance_table_output_and_options():
    r = run("balance", str(VALVE), "--stations", "4", "--cycle-time", "300", "--solver", "heuristic")
    assert r.returncode == 0, r.stderr
    assert "Station" in r.stdout and "LBR" in r.stdout and "█" in r.stdout
    r = run("balance", str(VALVE), "--objective", "salbp1", "--cycle-time", "300", "--stations", "6", "--json")
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert data["objective"] == "salbp1" and data["metrics"]["CT"] <= 300


def test_balance_infeasible_exit_1():
    r = run("balance", str(VALVE), "--cycle-time", "140")
    assert r.returncode == 1
    assert "cycle time 140 s is below the longest task, 147 s" in r.stderr
    assert "Traceback" not in r.stderr
    r = run("balance", str(VALVE), "--cycle-time", "220")
    assert r.returncode == 1 and "5 stations need at least 227 s" in r.stderr


def test_balance_bad_input_exit_2(tmp_path):
    bad = tmp_path / "bad.IN2"
    bad.write_text("3\n1\nx\n", encoding="utf-8")
    r = run("balance", str(bad), "--stations", "2")
    assert r.returncode == 2 and f"{bad}:3" in r.stderr
    r = run("balance", str(VALVE), "--solver", "magic")
    assert r.returncode == 2 and "unknown solver" in r.stderr


def test_balance_product_from_knowledge_base():
    r = run("balance", "prv1", "--stations", "5", "--cycle-time", "250", "--json")
    assert r.returncode == 0, r.stderr  # the packaged knowledge base ships prv1: no reason to skip
    data = json.loads(r.stdout)
    assert data["status"] == "optimal"
    assert data["metrics"]["NWU"] == 5
    assert data["cycle_time"] <= 250


def test_bench_balance_json():
    r = run("bench", "balance", "--json", "--time-limit", "20")
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    rows = {(x["variant"], x["method"]): x for x in data["rows"]}
    assert rows["table2", "exact"]["CT"] == 240 and rows["table2", "exact"]["status"] == "optimal"
    assert rows["dataset", "exact"]["status"] == "optimal"
    assert rows["table2", "heuristic"]["CT"] >= 240
    assert {p["method"] for p in data["paper"]} == {"LineBalanceAgent (paper)", "DQN (paper)"}


@needs_shared("salbp")
def test_bench_salbp_scholl_and_otto():
    r = run("bench", "salbp", str(SALBP / "scholl" / "instances"), "--optima", str(SALBP / "scholl" / "salbp1_optima.csv"),
            "--every", "40", "--time-limit", "5", "--json")
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    s = data["summary"]
    assert s["instances"] == len(data["results"]) >= 5
    assert s["wrong_optimal"] == 0
    for res in data["results"]:
        if res["status"] == "optimal" and res["known"] is not None:
            assert res["matched"] is True
    r = run("bench", "salbp", str(SALBP / "otto2013" / "small_n20"), "--limit", "3", "--json")
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert data["summary"]["instances"] == 3 and data["summary"]["matched_known_optimum"] == 3


def test_bench_salbp_needs_table_for_in2(tmp_path):
    (tmp_path / "G.IN2").write_text("2\n1\n2\n1,2\n-1,-1\n", encoding="utf-8")
    r = run("bench", "salbp", str(tmp_path))
    assert r.returncode == 2 and "--optima" in r.stderr


def test_bench_salbp_bad_optima_table(tmp_path):
    (tmp_path / "G.IN2").write_text("2\n1\n2\n1,2\n-1,-1\n", encoding="utf-8")
    table = tmp_path / "optima.csv"
    table.write_text("garbage;columns\nG;5\n", encoding="utf-8")
    r = run("bench", "salbp", str(tmp_path), "--optima", str(table))
    assert r.returncode == 2, r.stderr
    assert f"{table}:1: the optima table needs the columns instance" in r.stderr
    assert "Traceback" not in r.stderr


def test_bench_salbp_exits_1_when_instances_fail(tmp_path):
    (tmp_path / "good.alb").write_text("<number of tasks>\n2\n<cycle time>\n5\n<task times>\n1 3\n2 2\n<end>\n", encoding="utf-8")
    (tmp_path / "bad.alb").write_text("<number of tasks>\n2\n<task times>\n1 3\n2 x\n<end>\n", encoding="utf-8")
    r = run("bench", "salbp", str(tmp_path), "--json")
    assert r.returncode == 1, r.stderr
    data = json.loads(r.stdout)  # the report is still printed in full
    assert data["summary"]["errors"] == 1 and data["summary"]["optimal"] == 1
    assert "1 instances could not be read or solved" in r.stderr


def test_piped_table_is_not_cut_at_80_columns(tmp_path):
    long_name = "a-problem-file-with-a-name-long-enough-to-pass-eighty-columns-on-its-own-" + "x" * 20
    path = tmp_path / f"{long_name}.json"
    path.write_text(VALVE.read_text(encoding="utf-8"), encoding="utf-8")
    r = run("balance", str(path), "--solver", "heuristic")
    assert r.returncode == 0, r.stderr
    assert "smoothness" in r.stdout and "smoothn…" not in r.stdout
    assert "valve_table2: SALBP2 by heuristic" in r.stdout  # the file's own name, one line
    assert any(len(line) > 80 for line in r.stdout.splitlines())


def test_non_finite_options_and_times_are_input_errors(tmp_path):
    for value in ("nan", "inf", "-inf"):
        r = run("balance", str(VALVE), "--cycle-time", value)
        assert r.returncode == 2, (value, r.stderr)
        assert "--cycle-time" in r.stderr and "Traceback" not in r.stderr
    r = run("balance", str(VALVE), "--time-limit", "inf")
    assert r.returncode == 2 and "--time-limit" in r.stderr and "Traceback" not in r.stderr
    big = tmp_path / "big.IN2"
    big.write_text("3\n1e308\n5\n6\n1,2\n-1,-1\n", encoding="utf-8")
    r = run("balance", str(big), "--stations", "2")
    assert r.returncode == 2 and str(big) in r.stderr and "more than the solvers handle" in r.stderr
    assert "Traceback" not in r.stderr
    huge = tmp_path / "huge.IN2"
    huge.write_text("3\n1e400\n5\n6\n1,2\n-1,-1\n", encoding="utf-8")
    r = run("balance", str(huge), "--stations", "2")
    assert r.returncode == 2 and f"{huge}:2" in r.stderr and "finite" in r.stderr, r.stderr
    nan = tmp_path / "nan.json"
    nan.write_text('{"tasks": [{"id": "1", "time": NaN}], "cycle_time": 5}', encoding="utf-8")
    r = run("balance", str(nan))
    assert r.returncode == 2 and "finite" in r.stderr and "Traceback" not in r.stderr


def test_tie_break_time_is_its_own_and_reported():
    r = run("balance", str(VALVE), "--json", "--tie-break-time", "0.5")
    assert r.returncode == 0, r.stderr
    data = json.loads(r.stdout)
    assert data["tie_break"] in ("optimal", "feasible", "skipped")
    assert 0 <= data["tie_break_seconds"] <= data["time_seconds"]
    r = run("balance", str(VALVE), "--json", "--no-tie-break")
    assert "tie_break_seconds" not in json.loads(r.stdout)
    r = run("balance", str(VALVE))
    assert "Tie-breakers (fewest tool changes, then most even loads):" in r.stdout and " s of the " in r.stdout


def test_bench_works_from_a_regular_install_in_another_folder(tmp_path):
    """`pip install .` (not editable), then `bench balance` and `bench qa` from an unrelated
    folder: their data must come with the package, not from the source tree or the cwd."""
    target = tmp_path / "site"
    pip = subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps",
                          "--target", str(target), str(REPO)], capture_output=True, text=True, timeout=600)
    assert pip.returncode == 0, pip.stderr
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    env = {"PYTHONPATH": str(target), "ASSEMPLANNER_HOME": str(tmp_path / "home")}
    code = "import assemplanner, sys; print(assemplanner.__file__)"
    where = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=elsewhere,
                           env={**os.environ, **env}).stdout.strip()
    assert where.startswith(str(target)), where  # the install, not the source tree
    exe = [str(target / "bin" / "assemplanner")] if (target / "bin" / "assemplanner").exists() else None
    assert exe, "the regular install has no console script"
    for args in (("bench", "balance", "--json", "--solver", "heuristic"), ("bench", "qa", "--json")):
        r = subprocess.run([*exe, *args], capture_output=True, text=True, cwd=elsewhere, timeout=300,
                           env={**{k: v for k, v in os.environ.items() if k != "ASSEMPLANNER_BENCH_DATA"}, **env})
        assert r.returncode == 0, (args, r.stderr)
        data = json.loads(r.stdout)
        assert data.get("rows") or data.get("questions"), args
