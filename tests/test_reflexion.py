"""The reflexion solver (assemplanner.balance.reflexion) end to end through the scripted server."""

from __future__ import annotations

import json

import pytest

from assemplanner.balance import reflexion
from assemplanner.balance.problem import Problem
from assemplanner.balance.solvers import solve
from assemplanner.errors import CheckFailed, InputError
from assemplanner.llm import LLMClient
from llm_server import scripted_llm  # noqa: F401

# Four tasks, 1 -> 2, 1 -> 3 -> 4, on two stations: the lower bound is 18 / 2 = 9 s,
# met by [[1, 2], [3, 4]].
OPTIMAL = {"reasoning": "balance 9 and 9", "stations": [["1", "2"], ["3", "4"]]}
FEASIBLE_CT10 = {"stations": [[1, 3], [2, 4]]}  # integer IDs are accepted too; loads 8 and 10
INFEASIBLE = {"stations": [["1", "4"], ["2", "3"]]}  # task 4 before its predecessor 3
LESSON = "Task 4 needs task 3 first: keep 3 on the same or an earlier station than 4."


def problem(**changes) -> Problem:
    data = {
        "name": "four",
        "tasks": [
            {"id": "1", "name": "base", "time": 5, "tools": ["press"]},
            {"id": "2", "name": "pin", "time": 4},
            {"id": "3", "name": "seal", "time": 3, "tools": ["press"]},
            {"id": "4", "name": "cover", "time": 6},
        ],
        "precedence": [["1", "2"], ["1", "3"], ["3", "4"]],
        "stations": 2,
    }
    data.update(changes)
    return Problem.from_dict({k: v for k, v in data.items() if v is not None})


def client_for(server) -> LLMClient:
    client = LLMClient(server.model, api_base=server.url, timeout=10)
    client.backoff = 0.01
    return client


def user_text(request: dict) -> str:
    return request["messages"][-1]["content"]


def test_infeasible_then_feasible_nitc_2_and_lesson_in_memory(scripted_llm, tmp_path):
    memory = tmp_path / "lessons.json"
    scripted_llm.push(json=INFEASIBLE)
    scripted_llm.push(json={"lesson": LESSON})
    scripted_llm.push(json=OPTIMAL)
    sol = solve(problem(), solver="reflexion", client=client_for(scripted_llm), memory_path=memory)
    assert sol.solver == "reflexion"
    assert sol.iterations == 2 and sol.metrics["NITC"] == 2
    assert [s.tasks for s in sol.stations] == [["1", "2"], ["3", "4"]]
    assert sol.cycle_time == 9 and sol.status == "optimal" and sol.lower_bound == 9
    assert "iteration 2 of 2" in sol.message and "objective met" in sol.message
    # The script was used exactly: Actor, Self-Reflexion, Actor (no reflection after success).
    assert len(scripted_llm.chat_requests) == 3 and scripted_llm.pending == 0
    first_actor, reflection, second_actor = (user_text(r) for r in scripted_llm.chat_requests)
    assert first_actor.startswith("Propose an allocation") and "- 4: cover, 6 s" in first_actor and "3 -> 4" in first_actor
    assert "Infeasible. task 3 must come before task 4" in reflection
    # Short-term memory (the trajectory) and long-term memory (the lesson) reach the next proposal.
    assert 'Iteration 1: [["1", "4"], ["2", "3"]]' in second_actor
    assert "task 3 must come before task 4" in second_actor
    assert LESSON in second_actor
    saved = json.loads(memory.read_text())
    assert [x["text"] for x in saved["lessons"]] == [LESSON]
    assert saved["lessons"][0]["problem"] == "four" and saved["lessons"][0]["iteration"] == 1


def test_budget_exhausted_without_feasible_plan_raises(scripted_llm):
    for _ in range(2):
        scripted_llm.push(json=INFEASIBLE)
        scripted_llm.push(json={"lesson": LESSON})
    with pytest.raises(CheckFailed) as err:
        solve(problem(), solver="reflexion", client=client_for(scripted_llm), max_iterations=2)
    assert "no feasible plan in 2 iterations" in err.value.message
    assert "task 3 must come before task 4" in err.value.message
    assert len(scripted_llm.chat_requests) == 4


def test_best_feasible_kept_when_target_not_met(scripted_llm):
    scripted_llm.push(json=FEASIBLE_CT10)
    scripted_llm.push(json={"lesson": "Put task 4 with task 3 to even the loads."})
    scripted_llm.push(json=INFEASIBLE)
    scripted_llm.push(json={"lesson": LESSON})
    run = reflexion.run(problem(), client=client_for(scripted_llm), max_iterations=2)
    sol = run.solution
    assert [s.tasks for s in sol.stations] == [["1", "3"], ["2", "4"]]
    assert sol.cycle_time == 10 and sol.status == "feasible" and sol.iterations == 2
    assert "iteration 1 of 2" in sol.message and "target 9 s not met" in sol.message
    assert run.stopped_by == "budget" and not run.objective_met
    assert [a.feasible for a in run.attempts] == [True, False]
    assert len(run.lessons) == 2  # no memory file: lessons live in this run only
    assert sum(e["prompt_tokens"] for e in run.llm_trace) > 0


def test_target_option_ends_the_loop_early(scripted_llm):
    scripted_llm.push(json=FEASIBLE_CT10)
    sol = solve(problem(), solver="reflexion", client=client_for(scripted_llm), target=10)
    assert sol.iterations == 1 and sol.cycle_time == 10 and sol.status == "feasible"
    assert len(scripted_llm.chat_requests) == 1


def test_salbp1_counts_stations(scripted_llm):
    scripted_llm.push(json={"stations": [["1", "2"], ["3", "4"], []]})  # an empty third station is not "used"
    sol = solve(problem(stations=None, cycle_time=10), solver="reflexion", client=client_for(scripted_llm))
    assert sol.objective == "salbp1" and sol.metrics["NWU"] == 2 and sol.status == "optimal"
    assert "as few stations as possible" in user_text(scripted_llm.chat_requests[0])


def test_long_term_memory_is_read_from_file(scripted_llm, tmp_path):
    memory = tmp_path / "lessons.json"
    memory.write_text(json.dumps({"version": 1, "lessons": [
        {"text": "Lesson about another line.", "problem": "valve"},
        {"text": "Station 1 should hold tasks 1 and 2.", "problem": "four"},
    ]}))
    scripted_llm.push(json=OPTIMAL)
    solve(problem(), solver="reflexion", client=client_for(scripted_llm), memory_path=memory)
    prompt = user_text(scripted_llm.chat_requests[0])
    assert "Station 1 should hold tasks 1 and 2." in prompt and "Lesson about another line." in prompt
    assert prompt.index("Station 1 should hold") < prompt.index("another line")  # same problem first


def test_corrupt_memory_file_is_an_input_error(scripted_llm, tmp_path):
    memory = tmp_path / "lessons.json"
    memory.write_text("{not json")
    with pytest.raises(InputError) as err:
        solve(problem(), solver="reflexion", client=client_for(scripted_llm), memory_path=memory)
    assert err.value.where == str(memory)


def test_unknown_task_is_reasked_within_the_iteration(scripted_llm):
    scripted_llm.push(json={"stations": [["1", "2"], ["3", "9"]]})
    scripted_llm.push(json=OPTIMAL)
    sol = solve(problem(), solver="reflexion", client=client_for(scripted_llm))
    assert sol.iterations == 1
    assert "task 9 is not in the problem" in user_text(scripted_llm.chat_requests[1])


def test_llm_evaluator_judgement_feeds_the_reflection(scripted_llm):
    scripted_llm.rule("Propose an allocation", json=INFEASIBLE, times=1)
    scripted_llm.rule("Propose an allocation", json=OPTIMAL)
    scripted_llm.rule("Judge this proposal", json={"judgement": "Task 4 runs before its predecessor 3."})
    scripted_llm.rule("Reflect on this attempt", json={"lesson": LESSON})
    run = reflexion.run(problem(), client=client_for(scripted_llm), evaluator="llm")
    assert run.solution.iterations == 2 and run.objective_met
    kinds = [user_text(r).split(".")[0].split("\n")[0] for r in scripted_llm.chat_requests]
    assert kinds == ["Propose an allocation of the tasks to stations", "Judge this proposal",
                     "Reflect on this attempt and write one lesson",
                     "Propose an allocation of the tasks to stations"]  # no judgement once the objective is met
    assert "Evaluator: Task 4 runs before its predecessor 3." in user_text(scripted_llm.chat_requests[2])


def test_provider_failure_after_a_feasible_plan_keeps_it(scripted_llm):
    scripted_llm.push(json=FEASIBLE_CT10)
    # Nothing scripted for the reflection: the server answers 400, the gateway raises ExternalError.
    run = reflexion.run(problem(), client=client_for(scripted_llm), max_iterations=3)
    assert run.solution.cycle_time == 10 and run.stopped_by.startswith("stopped at iteration 1")
    assert "stopped at iteration 1" in run.solution.message


def test_provider_failure_before_any_plan_raises(scripted_llm):
    from assemplanner.errors import ExternalError

    with pytest.raises(ExternalError):
        solve(problem(), solver="reflexion", client=client_for(scripted_llm))


def test_infeasible_request_is_rejected_before_any_llm_call(scripted_llm):
    with pytest.raises(CheckFailed, match="below the longest task"):
        solve(problem(cycle_time=5), solver="reflexion", client=client_for(scripted_llm))
    assert scripted_llm.requests == []


def test_needs_a_model(monkeypatch):
    monkeypatch.delenv("ASSEMPLANNER_MODEL", raising=False)
    with pytest.raises(InputError, match="needs a model") as err:
        solve(problem(), solver="reflexion")
    assert err.value.where == "--model"


def test_cli_balance_with_reflexion_solver(scripted_llm, tmp_path, monkeypatch):
    from typer.testing import CliRunner

    from assemplanner.cli.main import app

    path = tmp_path / "four.json"
    path.write_text(json.dumps(problem().to_dict()))
    monkeypatch.setenv("ASSEMPLANNER_API_BASE", scripted_llm.url)
    scripted_llm.push(json=INFEASIBLE)
    scripted_llm.push(json={"lesson": LESSON})
    scripted_llm.push(json=OPTIMAL)
    result = CliRunner().invoke(app, ["balance", str(path), "--solver", "reflexion", "--model", scripted_llm.model, "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["solver"] == "reflexion" and data["iterations"] == 2 and data["metrics"]["NITC"] == 2
    assert [s["tasks"] for s in data["stations"]] == [["1", "2"], ["3", "4"]] and data["cycle_time"] == 9


def test_memory_merges_lessons_written_by_another_run(tmp_path):
    path = tmp_path / "lessons.json"
    a = reflexion.LongTermMemory.load(path)
    b = reflexion.LongTermMemory.load(path)
    assert a.add(reflexion.Lesson("Lesson from run A.", problem="four"))
    assert b.add(reflexion.Lesson("Lesson from run B.", problem="four"))
    assert not b.add(reflexion.Lesson("lesson from  run a.", problem="four"))  # same lesson, other spacing/case
    texts = [x["text"] for x in json.loads(path.read_text())["lessons"]]
    assert sorted(texts) == ["Lesson from run A.", "Lesson from run B."]


def test_cli_reflexion_budget_and_memory_options(scripted_llm, tmp_path, monkeypatch):
    from typer.testing import CliRunner

    from assemplanner.cli.main import app

    path = tmp_path / "four.json"
    path.write_text(json.dumps(problem().to_dict()))
    memory = tmp_path / "lessons.json"
    monkeypatch.setenv("ASSEMPLANNER_API_BASE", scripted_llm.url)
    scripted_llm.push(json=INFEASIBLE)
    scripted_llm.push(json={"lesson": LESSON})
    args = ["balance", str(path), "--solver", "reflexion", "--model", scripted_llm.model,
            "--iterations", "1", "--memory", str(memory), "--json"]
    result = CliRunner().invoke(app, args)
    # One proposal, and it breaks precedence: no checked plan, so the command fails (exit 1) ...
    assert result.exit_code == 1
    assert len(scripted_llm.chat_requests) == 2  # the Actor once, then Self-Reflexion
    # ... and the lesson is in the long-term memory file for the next run.
    assert LESSON in memory.read_text()
