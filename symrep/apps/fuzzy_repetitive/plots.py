"""PNG plots of the Kim, Kim & Ahn reproduction, like the paper's Figs. 8-11 (Agg backend)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from symrep.codegen.files import write_atomically  # noqa: E402
from symrep.apps.fuzzy_repetitive.design import PERIOD, PERIOD_S  # noqa: E402

FIGURE = {("exact", "fixed"): 8, ("exact", "fuzzy"): 9, ("perturbed", "fixed"): 10,
          ("perturbed", "fuzzy"): 11}


def _save(fig, path):
    import io

    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=110)
    plt.close(fig)
    write_atomically(path, buffer.getvalue())
    return path


def case_figure(gf, tuning, result, summary):
    """Error per axis vs time and k_r per period for one case."""
    h, e = result["h"], result["e_fine"]
    t = (np.arange(e.shape[0]) + 1) * h
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=False)
    for axis, limit in enumerate((0.002, 0.01)):
        axes[axis].plot(t, e[:, axis], lw=0.7)
        axes[axis].axhline(limit, color="r", lw=0.5, ls="--")
        axes[axis].axhline(-limit, color="r", lw=0.5, ls="--")
        if summary["convergence_time_s"][axis] is not None:   # None: not reached within the run
            axes[axis].axvline(summary["convergence_time_s"][axis], color="k", lw=0.5, ls=":")
        axes[axis].set_ylabel(f"e{axis + 1} (rad)")
    axes[1].set_xlabel("t (s)")
    gains = result["gain"][PERIOD - 1::PERIOD]
    periods = np.arange(1, gains.shape[0] + 1)
    axes[2].step(periods * PERIOD_S, gains[:, 0], where="post", label="axis 1")
    axes[2].step(periods * PERIOD_S, gains[:, 1], where="post", label="axis 2", ls="--")
    axes[2].set_ylabel("k_r after period")
    axes[2].set_xlabel("t (s)")
    axes[2].legend()
    fig.suptitle(f"Kim, Kim & Ahn, G_f {gf}, {tuning} k_r (cf. paper Fig. {FIGURE[(gf, tuning)]})")
    fig.tight_layout()
    return fig


def envelope_figure(results):
    """max |e| per period, all four cases, both axes (log scale)."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for (gf, tuning), result in results.items():
        substeps = round(0.04 / result["h"])
        per = PERIOD * substeps
        n = result["e_fine"].shape[0] // per
        env = np.abs(result["e_fine"][:n * per]).reshape(n, per, 2).max(axis=1)
        for axis in range(2):
            axes[axis].semilogy(np.arange(1, n + 1), env[:, axis], marker=".", label=f"{gf}/{tuning}")
    for axis, limit in enumerate((0.002, 0.01)):
        axes[axis].axhline(limit, color="r", lw=0.5, ls="--")
        axes[axis].set_title(f"axis {axis + 1}: max |e| per period")
        axes[axis].set_xlabel("period")
        axes[axis].legend(fontsize=7)
    fig.tight_layout()
    return fig


def write_plots(out_dir, results, cases):
    """Write one PNG per case plus the envelope comparison; returns the paths."""
    by = {(c["gf"], c["tuning"]): c for c in cases}
    paths = []
    for key, result in results.items():
        paths.append(_save(case_figure(*key, result, by[key]),
                           out_dir / f"fig{FIGURE[key]}_{key[0]}_{key[1]}.png"))
    paths.append(_save(envelope_figure(results), out_dir / "envelope.png"))
    return paths
