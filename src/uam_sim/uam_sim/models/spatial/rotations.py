"""Rotations as URDF writes them: fixed-axis roll, pitch, yaw (origin rpy), their matrices, and the
roll, pitch, yaw of attitude quaternions."""

from __future__ import annotations

import math

import numpy as np

from uam_sim.models.spatial.params import Triple
from uam_sim.vectors import Vector


def rpy_matrix(rpy: Triple) -> np.ndarray:
    """URDF's fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    (cr, sr), (cp, sp), (cy, sy) = ((math.cos(a), math.sin(a)) for a in rpy)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def matrix_rpy(rotation: np.ndarray) -> Triple:
    """The (roll, pitch, yaw) of a rotation matrix, rpy_matrix's inverse (roll 0 at pitch +-90 deg)."""
    pitch = math.atan2(-rotation[2, 0], math.hypot(rotation[0, 0], rotation[1, 0]))
    if math.hypot(rotation[0, 0], rotation[1, 0]) < 1e-12:
        return 0.0, pitch, math.atan2(-rotation[0, 1], rotation[1, 1])
    return math.atan2(rotation[2, 1], rotation[2, 2]), pitch, math.atan2(rotation[1, 0], rotation[0, 0])


def attitude_rpy(quaternion: Vector) -> Triple:
    """(roll, pitch, yaw) [rad] of a unit quaternion (w, x, y, z), the same angles as rpy_matrix's: R = Rz(yaw)
    Ry(pitch) Rx(roll) (pitch clipped to +-pi/2 against rounding). Scalar arithmetic: a controller calls it each
    step, where numpy's array machinery would cost more than the arithmetic."""
    w, x, y, z = (float(value) for value in quaternion)
    roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    pitch = math.asin(min(max(2.0 * (w * y - z * x), -1.0), 1.0))
    yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return roll, pitch, yaw


def quaternion_rpy(quaternions: np.ndarray) -> np.ndarray:
    """attitude_rpy of unit quaternions (..., 4) -> (..., 3): a run's poses, as scoring and plots read them."""
    quaternion = np.asarray(quaternions, dtype=float)
    angles = np.array([attitude_rpy(row) for row in quaternion.reshape(-1, 4)], dtype=float)
    return angles.reshape(*quaternion.shape[:-1], 3)


def matrix_quaternion(rotation: np.ndarray) -> tuple[float, float, float, float]:
    """The unit quaternion (x, y, z, w) (ROS's order), w >= 0, of a rotation matrix (Shepperd's method: from
    its largest diagonal term, exact to rounding for any rotation)."""
    (a, b, c), (d, e, f), (g, h, i) = rotation.tolist()
    trace = a + e + i
    if trace >= max(a, e, i):
        w = 0.5 * math.sqrt(1.0 + trace)
        x, y, z = (h - f) / (4.0 * w), (c - g) / (4.0 * w), (d - b) / (4.0 * w)
    elif a >= e and a >= i:
        x = 0.5 * math.sqrt(1.0 + a - e - i)
        w, y, z = (h - f) / (4.0 * x), (b + d) / (4.0 * x), (c + g) / (4.0 * x)
    elif e >= i:
        y = 0.5 * math.sqrt(1.0 - a + e - i)
        w, x, z = (c - g) / (4.0 * y), (b + d) / (4.0 * y), (f + h) / (4.0 * y)
    else:
        z = 0.5 * math.sqrt(1.0 - a - e + i)
        w, x, y = (d - b) / (4.0 * z), (c + g) / (4.0 * z), (f + h) / (4.0 * z)
    sign = -1.0 if w < 0.0 else 1.0
    return sign * x, sign * y, sign * z, sign * w
