"""Disturbances acting on the plant: wind gusts on the base, impulses on the end-effector."""
