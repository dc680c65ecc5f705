"""Benchmarks and the time-versus-error study (``python -m bench`` writes reports/benchmark.html)."""
