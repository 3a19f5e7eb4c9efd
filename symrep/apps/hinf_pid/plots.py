"""PNG plots of the Hong (2007) gain studies, like the paper's Figs. 6-7 (joint errors over time)."""

import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

JOINTS = ("theta_11", "theta_12")


def _figure(outcomes, label, title, units, path):
    """Rows: runs; columns: the two motor joints; failed runs show their error text."""
    fig, axes = plt.subplots(len(outcomes), 2, figsize=(10, 2.4 * len(outcomes)), squeeze=False,
                             sharex=True)
    for row, outcome in enumerate(outcomes):
        for j in range(2):
            ax = axes[row, j]
            if outcome.ok:
                ax.plot(outcome.result["t"], [e[j] for e in outcome.result["e"]], lw=0.8)
            else:
                text = "\n".join(textwrap.wrap(f"failed: {outcome.error}", 60)[:4])
                ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes,
                        fontsize=7, color="red")
                ax.set_yticks([])
            ax.set_title(f"{JOINTS[j]} error, {label(outcome.task)}", fontsize=9)
            ax.set_ylabel(f"e [{units}]")
            ax.grid(True, lw=0.3)
        axes[-1, 0].set_xlabel("t [s]")
        axes[-1, 1].set_xlabel("t [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_plots(out_dir, table1, table2, settings):
    """Figs. 6-7 analogues: one PNG per k of Table 1 (gamma rows), one for Table 2."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    units = settings["units"]
    paths = []
    for k in settings["table1_k"]:
        group = [o for o in table1 if o.task["k"] == k]
        paths.append(_figure(group, lambda t: f"gamma = {t['gamma']:g}",
                             f"k = {k:g}, K_P = 30, K_I = 120 (cf. Figs. 6 (k = 2), 7 (k = 80))",
                             units, out_dir / f"table1_k{k:g}.png"))
    if table2:
        paths.append(_figure(table2, lambda t: f"K_P/K_I = {t['kp']:g}/{t['ki']:g}",
                             "gamma = 0.07, k = 80 (Table 2)", units, out_dir / "table2.png"))
    return paths
