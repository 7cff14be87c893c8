try:
    from assemplanner.cli.main import run
except ModuleNotFoundError as exc:  # the source tree imported without an install: cli/ sits beside it
    if exc.name not in ("assemplanner.cli", "assemplanner.cli.main"):
        raise
    raise SystemExit("assemplanner: the command-line layer (cli/) is not installed beside this copy of the package; "
                     "run `pip install -e .` in the repository, or start `python -m assemplanner` outside it") from None

run()
