"""Denavit-Hartenberg tables as joint placements (two named conventions).

* ``standard`` (Corke's Robotics Toolbox, the classic DH of Spong): link frame i is reached from
  frame i-1 by ``Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``; joint i moves about / along z_{i-1};
  link i's centre of mass and inertia are given in frame i.
* ``modified`` (Craig's DH): frame i is reached from frame i-1 by
  ``Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)``; joint i moves about / along z_i, the frame
  the link's data are given in.

symrep's joint frame i is the frame joint i moves about its z axis. For the standard convention
that is frame i-1 of the table turned by the joint, so link data are carried from frame i into it
by the constant ``X_i = Tz(d_i) Tx(a_i) Rx(alpha_i)``. ``theta_i`` (revolute) and ``d_i``
(prismatic) are offsets added to the joint variable.
"""

import numpy as np

from symrep.models.placements import rotation_x, rotation_z, snapped

CONVENTIONS = ("standard", "modified")


def _transform(rotation, translation):
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = rotation, translation
    return T


def _rz(angle):
    return _transform(rotation_z(angle), np.zeros(3))


def _rx(angle):
    return _transform(rotation_x(angle), np.zeros(3))


def _tz(d):
    return _transform(np.eye(3), np.array([0.0, 0.0, d]))


def _tx(a):
    return _transform(np.eye(3), np.array([a, 0.0, 0.0]))


def dh_placements(rows, convention):
    """Joint placements and link-data transforms of a DH table.

    Parameters
    ----------
    rows : list of dict
        Each with ``a``, ``alpha``, ``d``, ``theta`` (m, rad).
    convention : {"standard", "modified"}

    Returns
    -------
    placements : list of (3x3 ndarray, ndarray[3])
        Placement of joint i in joint i-1's frame (joint 1: in the base frame).
    link_transforms : list of 4x4 ndarray
        Transform from the frame link i's data are given in to joint frame i.
    tip : 4x4 ndarray
        Placement of the last table frame (the end effector) in the last joint frame.
    """
    placements, link_transforms = [], []
    previous = np.eye(4)      # standard: X_{i-1}, the part of the table after joint i-1's motion
    for row in rows:
        if convention == "standard":
            T = previous @ _rz(row["theta"])
            previous = _tz(row["d"]) @ _tx(row["a"]) @ _rx(row["alpha"])
            link_transforms.append(previous)
        else:
            T = _rx(row["alpha"]) @ _tx(row["a"]) @ _rz(row["theta"]) @ _tz(row["d"])
            link_transforms.append(np.eye(4))
        placements.append((snapped(T[:3, :3]), T[:3, 3].copy()))
    tip = previous if convention == "standard" else np.eye(4)
    return placements, link_transforms, tip
