"""Benchmarks and batch runs; each writes its figures to a results file."""
