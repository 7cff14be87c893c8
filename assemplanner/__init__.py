"""AssemPlanner: task planning for flexible assembly lines.

The library never prints; `assemplanner.cli` renders its results.
"""

__version__ = "0.1.0"
