"""Scoring runs: metrics over recorded topics (no ROS needed)."""
