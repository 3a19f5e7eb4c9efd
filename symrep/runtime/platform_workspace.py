"""Workspace maps of a platform mechanism over a slice of its pose space: which poses every leg
reaches (the IK conditions) and how far each is from the singular sets
(:mod:`symrep.runtime.platform_jacobians`); PNG figures (matplotlib, Agg)."""

from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from symrep.errors import DomainError  # noqa: E402
from symrep.kinematics.platform_ik import ik, pose_vector  # noqa: E402
from symrep.runtime.platform_jacobians import jacobians  # noqa: E402
from symrep.models.platform_mechanism import ANGLES  # noqa: E402


@dataclass
class SliceMap:
    """Grid over coordinates ``axes`` (values ``u``, ``v``; SI), the other free coordinates at
    ``fixed``. ``measure``: min of the parallel and leg measures (NaN where unreachable)."""

    model: str
    axes: tuple
    u: np.ndarray
    v: np.ndarray
    fixed: dict
    reachable: np.ndarray
    measure: np.ndarray
    failures: Counter

    @property
    def fraction(self):
        """Reachable fraction of the grid."""
        return float(self.reachable.mean())


def slice_map(model, axes, ranges=None, fixed=None, points=31):
    """Evaluate reachability and the singularity measure on a grid of two free coordinates.

    Parameters
    ----------
    model : PlatformMechanism
    axes : (str, str)
        Two free coordinates, e.g. ``("roll", "pitch")`` or ``("x", "z")``.
    ranges : ((low, high), (low, high)), optional
        SI units; default the model's declared ranges.
    fixed : dict, optional
        Values of the other free coordinates (SI); default home.
    points : int
        Grid points per axis, in [2, 401].
    """
    if len(axes) != 2 or axes[0] == axes[1] or any(a not in model.free for a in axes):
        raise DomainError(f"axes must be two distinct free coordinates of {model.name} ({list(model.free)}), "
                          f"got {axes}")
    if not (isinstance(points, int) and 2 <= points <= 401):
        raise DomainError(f"points must be an integer in [2, 401], got {points!r}")
    ranges = ranges or (model.range_of(axes[0]), model.range_of(axes[1]))
    base = {c: model.home_of(c) for c in model.free}
    base.update(fixed or {})
    u, v = (np.linspace(*r, points) for r in ranges)
    reachable = np.zeros((points, points), bool)
    measure = np.full((points, points), np.nan)
    failures = Counter()
    for i, a in enumerate(u):
        for j, b in enumerate(v):
            pose = pose_vector(model, {**base, axes[0]: a, axes[1]: b})
            result = ik(model, pose)
            if not result.reachable:
                failures.update(leg.name for leg in result.legs if not leg.reachable)
                continue
            m = jacobians(model, pose, result.values)
            reachable[i, j] = True
            measure[i, j] = min(m["parallel"], float(np.min(m["legs"])))
    return SliceMap(model.name, tuple(axes), u, v, base, reachable, measure, failures)


def _display(coordinate, values):
    return (np.degrees(values), f"{coordinate} (deg)") if coordinate in ANGLES else (values, f"{coordinate} (m)")


def plot_slice(result, path):
    """PNG of a :class:`SliceMap`: measure coloured, unreachable grey. Returns the path."""
    (u, ulabel), (v, vlabel) = _display(result.axes[0], result.u), _display(result.axes[1], result.v)
    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    extent = [v[0], v[-1], u[0], u[-1]]
    ax.imshow(np.where(result.reachable, np.nan, 1.0), origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=2,
              aspect="auto")
    image = ax.imshow(result.measure, origin="lower", extent=extent, cmap="viridis", aspect="auto", vmin=0)
    fig.colorbar(image, ax=ax, label="singularity measure (min of Hadamard ratio of A, leg |sin|)")
    ax.set_xlabel(vlabel)
    ax.set_ylabel(ulabel)
    ax.set_title(f"{result.model}: reachable {100 * result.fraction:.1f} % (grey: unreachable)")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
