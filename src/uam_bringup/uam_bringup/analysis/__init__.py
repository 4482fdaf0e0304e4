"""Judging recorded runs (no ROS needed): reading a bag back, the metrics and the score, their
tables and figures, the claims' verdicts and the paper reproduction table."""
