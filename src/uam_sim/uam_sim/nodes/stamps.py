"""Simulated time of a step as a message stamp, and back. Step k is at t = k dt."""

from __future__ import annotations

from typing import Any

from builtin_interfaces.msg import Time

from uam_sim.models.planar.urdf import WORLD


def dt_nanoseconds(dt: float) -> int:
    return int(round(dt * 1e9))


def stamp(step: int, dt_ns: int) -> Time:
    sec, nanosec = divmod(step * dt_ns, 1_000_000_000)
    return Time(sec=sec, nanosec=nanosec)


def step_of(stamp_ns: int, dt_ns: int) -> int:
    return int(round(stamp_ns / dt_ns))


def time_fields(step: int, dt_ns: int, prefix: str) -> dict[str, int]:
    """A builtin_interfaces/Time at step k as codec fields under `prefix` (uam_sim.cdr)."""
    sec, nanosec = divmod(step * dt_ns, 1_000_000_000)
    return {f'{prefix}.sec': sec, f'{prefix}.nanosec': nanosec}


def header_fields(step: int, dt_ns: int, frame_id: str = WORLD) -> dict[str, Any]:
    """A std_msgs/Header stamped at step k, in the world frame by default, as codec fields."""
    return {**time_fields(step, dt_ns, 'header.stamp'), 'header.frame_id': frame_id}
