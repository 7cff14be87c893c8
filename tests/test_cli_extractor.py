"""`kb ingest --extractor llm` from the command line, through the scripted OpenAI-compatible server."""

from __future__ import annotations

from kbtools import cli, cli_json, write
from llm_server import scripted_llm  # noqa: F401

MEMO = """Shift memo, line 3, housing hx1.
First the operator fits O-ring p501 into housing p500, which takes about 20 s, with the O-ring tool.
Then the cover p502 is screwed on with a torque driver (35 s).
"""


def test_free_form_memo_becomes_a_checked_product(tmp_path, scripted_llm):
    memo = write(tmp_path / "memo.txt", MEMO)
    scripted_llm.push(json={"products": [{"id": "hx1", "kind": "housing", "steps": [
        {"operation": "Fit O-ring", "duration": 20, "tools": ["O-ring tool"], "line": 2,
         "parts": [{"name": "O-ring", "part_number": "p501", "role": "assembly"},
                   {"name": "housing", "part_number": "p500", "role": "base"}]},
        {"operation": "Screw cover", "duration": 35, "tools": ["torque driver"], "line": 3,
         "parts": [{"name": "cover", "part_number": "p502"}]}]}]})
    kb = str(tmp_path / "kb")
    res = cli("kb", "ingest", str(memo), "--extractor", "llm", "--kb", kb, "--json", env=scripted_llm.env)
    assert res.returncode == 0, res.stdout
    shown = cli_json("kb", "show", "hx1", "--kb", kb)
    assert [s["operation"] for s in shown["steps"]] == ["Fit O-ring", "Screw cover"]
    housing = shown["steps"][0]["parts"][1]
    assert (housing["name"], housing["part_number"], housing["role"]) == ("housing", "p500", "base")
    assert shown["steps"][1]["duration"] == 35
    listed = cli_json("kb", "list", "--kb", kb)
    assert listed["documents"][0]["reader"] == "llm"
    assert len(scripted_llm.chat_requests) == 1


def test_extractor_llm_without_a_model_is_one_clear_error(tmp_path):
    memo = write(tmp_path / "memo.txt", MEMO)
    res = cli("kb", "ingest", str(memo), "--extractor", "llm", "--kb", str(tmp_path / "kb"))
    assert res.returncode == 2 and "needs a model" in res.stderr and "Traceback" not in res.stderr
