"""Samples for test_sweep, in a module of their own: a spawned process-pool worker imports the
module of the function it runs, and this one imports nothing heavy."""

from __future__ import annotations


def square_unless_three(x: int) -> int:
    if x == 3:
        raise ValueError("three is not allowed")
    return x * x
