"""Experiments: scenario files, the in-process runner, and their metrics."""
