"""The error types every module raises, and what the CLI turns them into.

A user mistake (bad file, bad option, unknown product) is an `InputError`: the CLI prints
one sentence with its location and exits 2. A check that ran and failed (an invalid plan,
an infeasible balance, a knowledge base with conflicts) is a `CheckFailed`: exit 1.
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


class StoreBusy(InputError):
    """Another process is writing the same knowledge base."""


class ExternalError(AssemPlannerError):
    """A service outside the process failed: a SPARQL endpoint, an LLM provider."""

    exit_code = 2
