"""Every option of every command says what it is for (`--help` text), and options do not contradict each other."""

from __future__ import annotations

import typer.main

from assemplanner.cli.main import app


def _commands(cmd, path: tuple[str, ...] = ()):
    # Duck-typed: typer may carry its own copy of click's classes.
    yield path, cmd
    if hasattr(cmd, "commands"):
        for name, sub in cmd.commands.items():
            yield from _commands(sub, path + (name,))


def test_every_option_has_help_text():
    root = typer.main.get_command(app)
    missing = []
    for path, cmd in _commands(root):
        for param in cmd.params:
            if getattr(param, "param_type_name", "") == "option" and not (param.help or "").strip() and "--help" not in param.opts:
                missing.append(f"assemplanner {' '.join(path)} {'/'.join(param.opts)}")
    assert not missing, "options without help text: " + ", ".join(missing)


def test_kb_query_has_one_way_to_choose_the_format():
    from kbtools import cli

    q = "SELECT ?s WHERE { ?s a ap:Product } LIMIT 1"
    r = cli("kb", "query", "--json", "--format", "csv", q)
    assert r.returncode == 2 and "--json" in r.stderr and "--format csv" in r.stderr, r.stderr
    r = cli("kb", "query", "--format", "csv", q)
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines()[0] == "s"
    r = cli("kb", "query", "--json", q)
    assert r.returncode == 0 and r.stdout.lstrip().startswith("{")
    r = cli("kb", "query", "--json", "--format", "json", q)
    assert r.returncode == 0 and r.stdout.lstrip().startswith("{")
