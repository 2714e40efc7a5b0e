"""Measuring chains and solvers: conditioning, path tracking, damping sweeps, benchmarks.

The public names are imported from the flat API, ``ikteach``; this package re-exports nothing."""
