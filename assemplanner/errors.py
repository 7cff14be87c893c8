"""The error types every module raises, and what the CLI turns them into.

A user mistake (bad file, bad option, unknown product) is an `InputError`: the CLI prints
one sentence with its location and exits 2. A check that ran and failed (an invalid plan,
an infeasible balance, a knowledge base with conflicts) is a `CheckFailed`: exit 1. A
resource that is there but not available now (a store another process holds, a SPARQL
server that cannot be reached) is `Unavailable`: exit 3, so scripts can retry it and tell it
from their own mistakes.
"""

from __future__ import annotations


class AssemPlannerError(Exception):
    """Base class. `where` is a location such as 'valve.md:12' or '--stations'."""

    exit_code = 2

    def __init__(self, message: str, where: str | None = None):
        super().__init__(message)
        self.message = message
        self.where = where

    def __str__(self) -> str:
        return f"{self.where}: {self.message}" if self.where else self.message


class InputError(AssemPlannerError):
    """Bad input: a file that cannot be read, an option out of range, an unknown name."""

    exit_code = 2


class CheckFailed(AssemPlannerError):
    """A check ran and said no: an invalid solution, an infeasible problem, a conflict."""

    exit_code = 1


class ExternalError(AssemPlannerError):
    """A service outside the process failed: a SPARQL endpoint, an LLM provider."""

    exit_code = 2


class Unavailable(ExternalError):
    """A resource that is not available now: try again later (exit 3)."""

    exit_code = 3


class StoreBusy(Unavailable):
    """Another process holds the same knowledge base (writing, or reading while a write waits)."""
