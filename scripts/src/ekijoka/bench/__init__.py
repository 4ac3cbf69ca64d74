"""Benchmarks: each `ekijoka bench-NAME` command runs bench/NAME.py."""
