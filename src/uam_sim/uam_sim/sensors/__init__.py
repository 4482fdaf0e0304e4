"""Sensors of the plant: noisy base measurements."""
