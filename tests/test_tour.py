"""The README's tour, run as written: each command of its `## A tour` block in order, through
the installed console script, against a fresh ASSEMPLANNER_HOME (the default store).

The commands are read from README.md itself, so a tour edited there is the tour tested here.
They run in a scratch folder that sees the repository's `benchmarks/` (the tour's paths are
relative to the clone), so `kb export -o backup.trig` writes there and not into the tree.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
from pathlib import Path

from kbtools import EXE

REPO = Path(__file__).resolve().parents[1]


def tour_commands() -> list[list[str]]:
    text = (REPO / "README.md").read_text(encoding="utf-8")
    section = text.split("\n## A tour", 1)[1]
    block = re.search(r"```bash\n(.*?)```", section, re.S)
    assert block, "README.md: the tour has no bash block"
    commands = []
    for line in block.group(1).splitlines():
        words = shlex.split(line, comments=True)
        if words:
            assert words[0] == "assemplanner", f"the tour runs only assemplanner commands: {line}"
            commands.append(words[1:])
    return commands


def test_readme_tour_runs_as_written(tmp_path):
    commands = tour_commands()
    assert [c[:2] for c in commands][:2] == [["kb", "ingest"], ["kb", "list"]]
    work = tmp_path / "clone"
    work.mkdir()
    (work / "benchmarks").symlink_to(REPO / "benchmarks", target_is_directory=True)
    env = {k: v for k, v in os.environ.items() if not k.startswith("ASSEMPLANNER_")}
    env.update(ASSEMPLANNER_HOME=str(tmp_path / "home"), LITELLM_LOCAL_MODEL_COST_MAP="True")
    outputs = {}
    for args in commands:
        r = subprocess.run([EXE, *args], cwd=work, env=env, capture_output=True, text=True, timeout=600)
        # `kb validate` exits 1 when it finds conflicts (the README's exit codes), and the
        # paper's two documents do have some: that is its answer, not a failure of the tour.
        expected = 1 if args[:2] == ["kb", "validate"] else 0
        assert r.returncode == expected, f"`assemplanner {shlex.join(args)}` exited {r.returncode}: {r.stderr}"
        assert "Traceback" not in r.stderr
        outputs[" ".join(args[:2])] = r.stdout
    ingest = outputs["kb ingest"]
    assert "data_connector.txt" in ingest and "data_valve.txt" in ingest
    assert "questions_1.json" not in ingest and "reference_1.json" not in ingest  # data, not documents
    assert "failed" not in ingest
    # The tour adds the paper's documents to the default store, beside the packaged prv1.
    assert "3 documents" in outputs["kb list"]
    assert re.search(r"\b[1-9]\d* conflicts", outputs["kb validate"])
    qa = next(out for key, out in outputs.items() if key.startswith("qa "))
    assert "p17" in qa and "electric screwdriver" in qa
    assert (work / "backup.trig").stat().st_size > 0
    assert "optimal" in outputs["balance prv1"]
