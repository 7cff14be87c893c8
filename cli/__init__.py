"""The typer app: one module per command group, thin over the library."""

import time as _time

# When the command started (as near the process start as the CLI can see): `balance
# --time-limit` counts the whole command from here, start-up and reading included.
STARTED = _time.monotonic()

# Set by a command whose work is done and whose time counts (balance --time-limit): the
# console script then exits without the interpreter's teardown (see main.run).
FAST_EXIT = False
