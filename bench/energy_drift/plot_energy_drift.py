#!/usr/bin/python3
"""Plots of the energy_drift benchmark, from its CSV files, and the tables of docs/benchmarks.md.

Run with Debian's /usr/bin/python3 (python3-matplotlib):

    /usr/bin/python3 bench/energy_drift/plot_energy_drift.py --results DIR --images DIR \
        [--docs docs/benchmarks.md]

DIR holds samples.csv, runs.csv and orders.csv written by `energy_drift --out DIR`. With --docs,
the block between <!-- energy_drift:tables:begin --> and <!-- energy_drift:tables:end --> in that
file is replaced by DIR/tables.md.
"""

import argparse
import csv
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ALGORITHMS = ["euler", "euler-cromer", "verlet", "velocity-verlet"]
COLORS = {"euler": "#d62728", "euler-cromer": "#ff7f0e", "verlet": "#1f77b4",
          "velocity-verlet": "#2ca02c"}
STYLES = {"euler": "-", "euler-cromer": (0, (7, 3)), "verlet": "-", "velocity-verlet": (0, (4, 3))}
BEGIN = "<!-- energy_drift:tables:begin -->"
END = "<!-- energy_drift:tables:end -->"


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def log10_or_nan(x):
    return math.log10(x) if x > 0 and math.isfinite(x) else math.nan


def samples_of(samples, scene, purpose, label=None):
    """{(scalar, algorithm): [rows]} for one run family, optionally one dt label."""
    out = defaultdict(list)
    for r in samples:
        if r["scene"] != scene or r["purpose"] != purpose:
            continue
        if label is not None and not math.isclose(number(r["dt_label"]), label, rel_tol=1e-9):
            continue
        out[(r["scalar"], r["algorithm"])].append(r)
    return out


def energy_vs_time(samples, scene, purpose, label, title, xlabel, path, theory=None, ymax=None,
                   note=None):
    """log10 of the envelope of |dE/E0| (max over each sample window) against time."""
    runs = samples_of(samples, scene, purpose, label)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.6), sharey=True)
    for ax, scalar in zip(axes, ["double", "float"]):
        for alg in ALGORITHMS:
            rows = runs.get((scalar, alg), [])[1:]
            if not rows:
                continue
            t = [number(r["t"]) for r in rows]
            y = [log10_or_nan(number(r["window_max_abs_rel_error"])) for r in rows]
            ax.plot(t, y, color=COLORS[alg], linestyle=STYLES[alg], linewidth=1.6, label=alg)
        if theory:
            for alg, value in theory.items():
                ax.axhline(math.log10(value), color=COLORS[alg], linestyle=":", linewidth=1.0)
        if ymax is not None:
            ax.set_ylim(top=ymax)
        if note:
            ax.text(0.02, 0.97, note, transform=ax.transAxes, fontsize=8, va="top",
                    bbox={"facecolor": "white", "alpha": 0.8, "edgecolor": "none"})
        ax.set_title(f"{title} ({scalar})")
        ax.set_xlabel(xlabel)
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("log10 max |ΔE / E0| in each sample window")
    axes[0].legend(loc="center right", fontsize=9,
                   title="dotted: theory" if theory else None, title_fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def convergence(runs, orders, path):
    """Error against dt on log-log axes, one panel per scene and error, fitted slopes in legends."""
    panels = [
        ("oscillator", "energy", "max_abs_rel_error", "Oscillator: max |ΔE/E0| over one period",
         "ω dt"),
        ("oscillator", "position", "max_position_error",
         "Oscillator: max position error over one period [m]", "ω dt"),
        ("kepler", "energy", "max_abs_rel_error", "Kepler e = 0.5: max |ΔE/E0| over one orbit",
         "dt [s] (period 2π s)"),
        ("kepler", "position", "max_position_error",
         "Kepler e = 0.5: max position error over one orbit [m]", "dt [s] (period 2π s)"),
        ("cube_spin", "energy", "max_abs_rel_error",
         "Undamped spinning cube: max |ΔE/E0| over the run", "dt [s]"),
        ("cube_damped", "ledger residual", "max_abs_rel_error_before_kick",
         "Damped cube: max |ledger residual| / E0 before the kick", "dt [s]"),
    ]
    slope = {(o["scene"], o["quantity"], o["algorithm"]): number(o["order"])
             for o in orders if o["scalar"] == "double"}
    fig, axes = plt.subplots(2, 3, figsize=(16, 9.5))
    for ax, (scene, quantity, column, title, xlabel) in zip(axes.flat, panels):
        for alg in ALGORITHMS:
            pts = [(number(r["dt"]), number(r[column])) for r in runs
                   if r["scene"] == scene and r["purpose"] == "sweep" and r["scalar"] == "double"
                   and r["algorithm"] == alg]
            shown = [(x, y) for x, y in pts if math.isfinite(y) and 0 < y < 1e3]
            if not shown:
                if pts:  # every point diverged: say so rather than flatten the other curves
                    ax.plot([], [], color=COLORS[alg], label=f"{alg}: diverges (off scale)")
                continue
            off = len(pts) - len(shown)
            pts = shown
            pts.sort()
            p = slope.get((scene, quantity, alg), math.nan)
            label = f"{alg}: slope {p:.2f}" if math.isfinite(p) else f"{alg}: no fit"
            if off:
                label += f" ({off} diverged, off scale)"
            ax.loglog([x for x, _ in pts], [y for _, y in pts], marker="o", markersize=4,
                      color=COLORS[alg], linestyle=STYLES[alg], label=label)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel(xlabel)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    fig.suptitle("Error against time step (double); slope = fitted convergence order", fontsize=12)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def ledger(samples, runs, path):
    """The ledger terms of the damped cube over time, and the residual of every algorithm."""
    labels = sorted({number(r["dt_label"]) for r in runs
                     if r["scene"] == "cube_damped" and r["purpose"] == "sweep"})
    finest = labels[0]
    fam = samples_of(samples, "cube_damped", "sweep", finest)
    rows = fam[("double", "velocity-verlet")]
    t = [number(r["t"]) for r in rows]
    e0 = number(rows[0]["energy"])
    terms = [("kinetic", "K", "#1f77b4", 1), ("potential", "U", "#9467bd", 1),
             ("dissipated_springs", "D springs (dashpots)", "#8c564b", 1),
             ("dissipated_drag", "D drag", "#e377c2", 1),
             ("dissipated_contacts", "D contacts", "#7f7f7f", 1),
             ("work_grab", "−W grab (the mouse)", "#bcbd22", -1),
             ("work_external", "−W external (kick at 3 s)", "#17becf", -1)]
    fig, (ax, bx) = plt.subplots(2, 1, figsize=(11, 9), sharex=True,
                                 gridspec_kw={"height_ratios": [3, 2]})
    total = [0.0] * len(rows)
    for key, name, color, sign in terms:
        y = [sign * number(r[key]) for r in rows]
        total = [a + b for a, b in zip(total, y)]
        ax.plot(t, y, color=color, linewidth=1.5, label=name)
    ax.plot(t, total, color="black", linewidth=2.2, label="K + U + D − W")
    ax.axhline(e0, color="black", linestyle=":", linewidth=1, label=f"E0 = {e0:.3f} J")
    for x, text in [(1.5, "released"), (3.0, "kick")]:
        ax.axvline(x, color="grey", linestyle="--", linewidth=0.8)
        ax.text(x, ax.get_ylim()[1] * 0.97, " " + text, fontsize=8, va="top", color="grey")
    ax.set_ylabel("energy [J]")
    dt = number(rows[0]["dt"])
    ax.set_title(f"Energy ledger of the damped cube (velocity Verlet, double, dt = {dt:.2e} s)")
    ax.legend(fontsize=8, loc="upper left", ncol=2)
    ax.grid(True, alpha=0.3)
    for alg in ALGORITHMS:
        r = fam.get(("double", alg), [])[1:]
        if not r:
            continue
        bx.plot([number(x["t"]) for x in r],
                [log10_or_nan(abs(number(x["ledger_residual"])) / e0) for x in r],
                color=COLORS[alg], linestyle=STYLES[alg], linewidth=1.4, label=alg)
    bx.set_xlabel("t [s]")
    bx.set_ylabel("log10 |K + U + D − W − E0| / E0")
    bx.set_title(f"Ledger residual: the integrator's own error (double, dt = {dt:.2e} s)")
    bx.legend(fontsize=8, loc="lower right")
    bx.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def splice(docs, tables):
    with open(docs) as f:
        text = f.read()
    if BEGIN not in text or END not in text:
        print(f"{docs}: no {BEGIN} ... {END} block; tables not spliced", file=sys.stderr)
        return False
    with open(tables) as f:
        block = f.read().strip()
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    with open(docs, "w") as f:
        f.write(head + BEGIN + "\n" + block + "\n" + END + tail)
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", required=True, help="directory written by energy_drift")
    parser.add_argument("--images", required=True, help="directory for the PNG plots")
    parser.add_argument("--docs", help="markdown file whose tables block is replaced")
    args = parser.parse_args()
    os.makedirs(args.images, exist_ok=True)
    samples = read_csv(os.path.join(args.results, "samples.csv"))
    runs = read_csv(os.path.join(args.results, "runs.csv"))
    orders = read_csv(os.path.join(args.results, "orders.csv"))
    img = lambda name: os.path.join(args.images, name)  # noqa: E731

    energy_vs_time(samples, "oscillator", "headline", 0.01,
                   "Oscillator, ω dt = 0.01, 10^5 steps", "t [s] (ω = 1 rad/s)",
                   img("energy_oscillator.png"),
                   theory={"euler-cromer": 5e-3, "verlet": 2.5e-5})
    energy_vs_time(samples, "kepler", "long", 1000, "Kepler orbit e = 0.5, 1000 steps/orbit",
                   "t [s] (one orbit = 2π s)", img("energy_kepler.png"))
    energy_vs_time(samples, "cube_spin", "sweep", 0.1,
                   "Undamped cube, squashed and spinning, dt = 0.1 dt_pred", "t [s]",
                   img("energy_cube_spin.png"), ymax=1.0,
                   note="euler diverges and leaves the plot (off scale above)")
    energy_vs_time(samples, "free_fall", "sweep", 0.01, "Free fall, dt = 0.01 s", "t [s]",
                   img("energy_free_fall.png"),
                   note="euler and euler-cromer coincide: ΔE = ±m g² dt t / 2")
    convergence(runs, orders, img("convergence.png"))
    ledger(samples, runs, img("ledger_cube_damped.png"))
    written = sorted(n for n in os.listdir(args.images) if n.endswith(".png"))
    print("plots: " + ", ".join(os.path.join(args.images, n) for n in written))
    if args.docs:
        if splice(args.docs, os.path.join(args.results, "tables.md")):
            print(f"tables spliced into {args.docs}")


if __name__ == "__main__":
    main()
