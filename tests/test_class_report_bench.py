"""Smoke test of bench/report_overhead.py on a small class: both runs grade the same rows to the
same graded.csv, and the numbers it prints are there."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

import report_overhead  # noqa: E402


def test_the_overhead_benchmark_runs_on_a_small_class():
    r = report_overhead.run(rows=310, repeat=1, problems=str(ROOT / "problems"))
    assert r["parts_per_student"] == 31 and r["students"] == 10      # 310 rows = 10 students × 31 parts
    assert r["graded_csv_identical"]
    assert r["without_report_s"] > 0 and r["with_report_s"] > r["write_report_s"] > 0
    assert r["ratio"] == r["with_report_s"] / r["without_report_s"]
    assert r["cpu"]["ratio"] == r["cpu"]["with_report_s"] / r["cpu"]["without_report_s"]
    assert r["bytes_per_row"] > 0 and r["index_html_kb"] > 0
