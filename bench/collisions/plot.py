"""Plot the collision benchmark (issue 13); run with /usr/bin/python3 (matplotlib).

    build/release/bench/collisions/pointmass_collisions --benchmark_out=collisions.json
    /usr/bin/python3 bench/collisions/plot.py collisions.json [more.json ...] docs/images/collisions.png

Reads Google Benchmark's JSON files (medians when there are repetitions; a later file's run of a
size replaces an earlier's, so that 10^6 can run on its own) and draws the cost of a
point-step of the granular pile against the number of balls, for each number of relaxation
passes it ran (and, for the default passes, a point in contact), with the issue's targets: flat within 1.5x of the smallest, and 10^5 points in
10 ms a step (100 ns a point-step). Prints the table it drew.
"""

import json
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path, runs):
    with open(path) as f:
        data = json.load(f)
    for b in data["benchmarks"]:
        if b.get("error_occurred") or b.get("aggregate_name", "median") != "median":
            continue
        name = b.get("run_name", b["name"])
        if not name.startswith("pile/"):
            continue
        _, count, passes = name.split("/")[:3]
        n = int(count)
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
        runs[int(passes)][n] = (b["real_time"] * scale / n, b.get("contacts a step", 0.0))
    return data["context"]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    runs = defaultdict(dict)  # passes -> N -> (ns a point-step, contacts a step)
    for path in sys.argv[1:-1]:
        context = load(path, runs)
    if not runs:
        sys.exit("no pile runs in " + " ".join(sys.argv[1:-1]))
    print("| passes | N | ns a point-step | ms a step | points in contact a step |")
    print("|---|---|---|---|---|")
    for passes in sorted(runs, reverse=True):
        for n, (ns, contacts) in sorted(runs[passes].items()):
            print(f"| {passes} | {n:,} | {ns:.0f} | {ns * n * 1e-6:.2f} | {contacts:,.0f} |")
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for passes in sorted(runs, reverse=True):
        ns = sorted(runs[passes].items())
        ax.plot([n for n, _ in ns], [v for _, (v, _) in ns], marker="o",
                label=f"{passes} relaxation pass{'es' if passes > 1 else ''}")
    main_passes = max(runs, key=lambda p: len(runs[p]))
    # A taller pile has a smaller part of its balls in contact: the cost a ball in contact shows
    # the method's scaling without that.
    ns = sorted(runs[main_passes].items())
    ax.plot([n for n, _ in ns], [v * n / c for n, (v, c) in ns], marker="s", linestyle="--",
            color="C0", alpha=0.6, label=f"{main_passes} passes, ns a ball in contact")
    smallest = min(v for v, _ in runs[main_passes].values())
    ax.axhline(1.5 * smallest, color="gray", linestyle=":", label="1.5x the smallest (target)")
    ax.axhline(100, color="C3", linestyle="--", label="10 ms at 10^5 points (target)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("balls in the pile")
    ax.set_ylabel("ns a point-step (one thread)")
    ax.set_title("Collisions between points: a granular pile, velocity Verlet at 0.5 ms")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.text(0.01, 0.01, f"{context.get('host_name', '')}, {context.get('num_cpus', '?')} CPUs",
             fontsize=7, color="gray")
    fig.tight_layout()
    fig.savefig(sys.argv[-1], dpi=110)


if __name__ == "__main__":
    main()
