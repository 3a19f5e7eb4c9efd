"""Constant joint placements: roll-pitch-yaw angles to rotation matrices, and exact-unit cleanup.

URDF and DH tables give rotations by angles (pi/2 printed to 17 digits); their matrices then hold
entries like 6.1e-17 where the intended value is 0. Entries within ``SNAP`` of 0 or +-1 are set to
it exactly, so that the derivation prunes them (a change of at most 1e-15 in a unit-size entry,
far below the 1e-12 the cross-checks demand; the pinocchio oracle is built from the same matrix).
"""

import math

import numpy as np

SNAP = 1e-15


def snapped(matrix):
    """``matrix`` with entries within :data:`SNAP` of 0, 1 or -1 replaced by that value."""
    result = np.array(matrix, dtype=float)
    for target in (0.0, 1.0, -1.0):
        result[np.abs(result - target) < SNAP] = target
    return result


def rotation_rpy(roll, pitch, yaw):
    """URDF convention: ``R = Rz(yaw) Ry(pitch) Rx(roll)`` (fixed axes x, y, z)."""
    return snapped(rotation_z(yaw) @ rotation_y(pitch) @ rotation_x(roll))


def rotation_x(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rotation_y(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rotation_z(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rpy_of(rotation):
    """Roll, pitch, yaw of a rotation matrix (inverse of :func:`rotation_rpy` away from gimbal lock)."""
    R = np.asarray(rotation, float)
    pitch = math.atan2(-R[2, 0], math.hypot(R[0, 0], R[1, 0]))
    if math.hypot(R[0, 0], R[1, 0]) < 1e-12:        # gimbal lock: put everything in roll
        return (math.atan2(-R[1, 2], R[1, 1]), pitch, 0.0)
    return (math.atan2(R[2, 1], R[2, 2]), pitch, math.atan2(R[1, 0], R[0, 0]))
