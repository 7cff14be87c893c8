"""The typer app: one module per command group, thin over the library."""

import time as _time

# When the command started (as near the process start as the CLI can see): `balance
# --time-limit` counts the whole command from here, start-up and reading included.
STARTED = _time.monotonic()
