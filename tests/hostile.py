"""Shared by the hardening tests: timing with every cache cleared, so a memo cannot hide a bomb."""

import sys
import time

from sympy.core.cache import clear_cache


def clear_all_caches() -> None:
    """sympy's cache and every functools cache of the solver's modules."""
    clear_cache()
    for name, module in list(sys.modules.items()):
        if name == "solver" or name.startswith("solver."):
            for value in list(vars(module).values()):
                if callable(getattr(value, "cache_clear", None)):
                    value.cache_clear()


def cold_seconds(fn, tries: int = 3) -> float:
    """The best of ``tries`` runs of ``fn()``, each with every cache cleared first."""
    best = float("inf")
    for _ in range(tries):
        clear_all_caches()
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best
