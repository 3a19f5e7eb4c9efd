"""PNG plots of ``symrep simulate nonlinear-repetitive`` (matplotlib, Agg backend)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (backend first)
import numpy as np  # noqa: E402


def _save(fig, path):
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_z_convergence(out_dir, model, runs, result):
    """|z(t)| of (7) with the corrected envelope (15), R_z and eps (first period, log scale)."""
    tr, conv = runs["paper"], result["convergence"]
    N = model.buffer_length
    t, z = tr.t[:N], np.abs(tr.z[:N])
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.semilogy(t, np.maximum(z, 1e-12), label="|z(t)|, controller (7)")
    for key, style in (("paper_rate", "--"), ("sharp_rate", ":")):
        c = conv[key]
        envelope = np.sqrt(2 / model.constants["g_l"] * conv["V1_0"] * np.exp(-c["eta"] * t) + c["radius"]**2)
        ax.semilogy(t, envelope, style, label=f"envelope (15), eta = {c['eta']:g}/s")
        ax.axhline(c["radius"], color="grey", linestyle=style, linewidth=0.8)
    ax.axhline(model.constants["eps"], color="red", linewidth=0.8, label="eps (mode switch)")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("|z|")
    ax.set_title("z enters R_z (grey: radius at each rate)")
    ax.legend(fontsize=8)
    return _save(fig, out_dir / "z_convergence.png")


def plot_per_period(out_dir, result):
    """max|e|, max|u_i^(j) - u_i^(j-1)| per period, (7) vs classic."""
    rows = result["periods"]
    j = [r["period"] for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.semilogy(j, [r["max_abs_e"] for r in rows], "o-", label="max|e|, (7)")
    ax.semilogy(j, result["comparison"]["classic"]["max_abs_e_per_period"], "s-", label="max|e|, classic K sign(z)")
    ax.semilogy(j[1:], [r["max_abs_delta_u_i"] for r in rows[1:]], "^-", label="max|u_i - u_i(prev period)|")
    ax.set_xlabel("period")
    ax.set_title("learning period by period")
    ax.legend(fontsize=8)
    return _save(fig, out_dir / "per_period.png")


def plot_chattering(out_dir, model, runs):
    """u(t) over the last period: (7) against the classic constant-magnitude switching."""
    N = model.buffer_length
    fig, axes = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    for ax, name, label in ((axes[0], "paper", "(7): u_f = -(alpha/2) z - k_l ||E|| sign(z)"),
                            (axes[1], "classic", "classic: -(alpha/2) z - K sign(z)")):
        tr = runs[name]
        ax.plot(tr.t[-N:], tr.u[-N:], linewidth=0.6)
        ax.set_ylabel("u (N m)")
        ax.set_title(label, fontsize=9)
    axes[1].set_xlabel("t (s)")
    return _save(fig, out_dir / "chattering.png")


def plot_tracking(out_dir, runs):
    """|e(t)| of both controllers over the whole run (log scale)."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for name, label in (("paper", "(7)"), ("classic", "classic K sign(z)")):
        tr = runs[name]
        ax.semilogy(tr.t, np.maximum(np.abs(tr.e), 1e-12), linewidth=0.5, label=label)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("|e| (rad)")
    ax.legend(fontsize=8)
    return _save(fig, out_dir / "tracking_error.png")


def write_plots(out_dir, model, runs, result):
    """Write every plot under ``out_dir``; returns the paths."""
    return [plot_z_convergence(out_dir, model, runs, result), plot_per_period(out_dir, result),
            plot_chattering(out_dir, model, runs), plot_tracking(out_dir, runs)]
