"""Benchmark results: OMPL's logs into Planner Arena's database and plots (bench_report.py), and
batches of TAMP runs over configurations, seeds and motion planners (tamp_bench.py)."""
