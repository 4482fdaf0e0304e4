"""Simulated time of a step as a message stamp, and back. Step k is at t = k dt."""

from __future__ import annotations

from builtin_interfaces.msg import Time


def dt_nanoseconds(dt: float) -> int:
    return int(round(dt * 1e9))


def stamp(step: int, dt_ns: int) -> Time:
    ns = step * dt_ns
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def step_of(time: Time, dt_ns: int) -> int:
    return int(round((time.sec * 1_000_000_000 + time.nanosec) / dt_ns))
