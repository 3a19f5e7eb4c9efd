"""PNG figures of the motion simulator: workspace map, Fig. 4 (pose reference), Fig. 5 (motor
angles through the IK). matplotlib with the Agg backend (no display)."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from symrep.kinematics.trajectories import joint_trajectory, reference_pose, reference_profiles  # noqa: E402


def plot_workspace(result, model, path):
    """Reachable poses coloured by the distance to the singular sets; unreachable in grey."""
    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    extent = np.degrees([result.pitch[0], result.pitch[-1], result.roll[0], result.roll[-1]])
    ax.imshow(np.where(result.reachable, np.nan, 1.0), origin="lower", extent=extent, cmap="Greys",
              vmin=0, vmax=2, aspect="auto")
    image = ax.imshow(result.distance, origin="lower", extent=extent, cmap="viridis", aspect="auto",
                      vmin=0, vmax=1)
    fig.colorbar(image, ax=ax, label="distance to singularity (|sin|, 0 = singular)")
    ax.set_xlabel("pitch phi (deg)")
    ax.set_ylabel("roll psi (deg)")
    ax.set_title(f"{model.name}: reachable {100 * result.fraction:.1f} % (grey: unreachable)")
    return _save(fig, path)


def plot_reference(model, fig4_path, fig5_path, samples=801):
    """Fig. 4 (roll, pitch and rates) and Fig. 5 (theta_11, theta_12 and rates) as PNG files, for
    the model's ``[reference]``."""
    t = np.linspace(0.0, reference_profiles(model)[2], samples)
    x, xd, _ = reference_pose(model, t)
    q, qd, _ = joint_trajectory(model, t)
    paths = []
    for data, rates, labels, path, title in (
            (x, xd, ("roll psi", "pitch phi"), fig4_path, "Fig. 4: platform reference (quintic)"),
            (q, qd, ("theta_11", "theta_12"), fig5_path, "Fig. 5: motor angles through the IK")):
        fig, (top, bottom) = plt.subplots(2, 1, figsize=(6.4, 5.6), sharex=True)
        for k in range(2):
            top.plot(t, np.degrees(data[:, k]), label=labels[k])
            bottom.plot(t, np.degrees(rates[:, k]), label=labels[k])
        top.set_ylabel("angle (deg)")
        bottom.set_ylabel("rate (deg/s)")
        bottom.set_xlabel("t (s)")
        top.set_title(f"{model.name} -- {title}")
        top.legend()
        bottom.legend()
        paths.append(_save(fig, path))
    return paths


def _save(fig, path):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
