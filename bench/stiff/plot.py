"""Plot and tabulate the stiff-spring benchmark (issue 12); run with /usr/bin/python3 (matplotlib).

    /usr/bin/python3 bench/stiff/plot.py stiff.json docs/benchmarks.md docs/images/stiff.png

Reads Google Benchmark's JSON (the medians of three repetitions), draws the wall time per
simulated second and the fraction of the energy lost against k for velocity Verlet at 90 % of
its stable step and implicit Euler at 1/60 s and 1/120 s, and replaces the part of
docs/benchmarks.md between <!-- stiff:begin --> and <!-- stiff:end --> with the table, the
targets' verdicts and the machine.
"""

import json
import platform
import re
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

METHODS = [
    ("velocity-verlet/dt:0.9_limit", "velocity Verlet, 90 % of its stable dt", "C0", "o"),
    ("implicit-euler/dt:1_60", "implicit Euler, dt = 1/60 s", "C3", "s"),
    ("implicit-euler/dt:1_120", "implicit Euler, dt = 1/120 s", "C1", "^"),
]


def load(path):
    with open(path) as f:
        data = json.load(f)
    rows = defaultdict(dict)  # (scene, method) -> k -> row
    for b in data["benchmarks"]:
        if b.get("aggregate_name", "median") != "median":
            continue
        name = b.get("run_name", b["name"]).split("/iterations:")[0]
        scene, _, rest = name.split("/", 2)
        rows[(scene, rest)][float(b["k_N_per_m"])] = b
    return data["context"], rows


def seconds(b):
    return b["real_time"] / 1000.0  # ms per simulated second -> s


def table(rows):
    lines = [
        "| scene | k [N/m] | method | dt [s] | CG it./step | wall s per simulated s"
        " | steps/s | energy lost (of E0) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for scene in ("cube", "cloth"):
        ks = sorted({k for (s, _), byk in rows.items() if s == scene for k in byk})
        for k in ks:
            for key, label, _, _ in METHODS:
                b = rows.get((scene, key), {}).get(k)
                if b is None:
                    continue
                lost = b["energy_lost_J"] / b["energy_start_J"]
                flags = "" if b["finite"] and b["converged"] else " (not converged)"
                lines.append(
                    f"| {scene} ({int(b['points']):,} pts) | {k:.0e} | {label} | {b['dt_s']:.3g}"
                    f" | {b['cg_iterations_per_step']:.0f} | {seconds(b):.3g}"
                    f" | {1 / (seconds(b) * b['dt_s']):.3g} | {100 * lost:.1f} %"
                    f" over {b['simulated_s']:.2g} s{flags} |"
                )
    return "\n".join(lines)


def verdicts(rows):
    out = []
    vv = rows[("cube", METHODS[0][0])].get(1e5)
    ie = rows[("cube", METHODS[1][0])].get(1e5)
    if vv and ie:
        ratio = seconds(vv) / seconds(ie)
        out.append(
            f"- cube, k = 1e5 N/m, one thread: implicit Euler at 1/60 s simulates a second in "
            f"{ratio:.1f}x less wall time than velocity Verlet at its stable step (target >= 10x:"
            f" {'met' if ratio >= 10 else 'NOT met'})."
        )
    cloth = rows[("cloth", METHODS[1][0])].get(1e4)
    if cloth:
        rate = 1 / (seconds(cloth) * cloth["dt_s"])
        out.append(
            f"- cloth of {int(cloth['points']):,} points, k = 1e4 N/m: {rate:.0f} implicit steps"
            f" of 1/60 s a second (target >= 60: {'met' if rate >= 60 else 'NOT met'})."
        )
    return "\n".join(out)


def plot(rows, png_path):
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5), sharex=True)
    for column, scene in enumerate(("cube", "cloth")):
        for key, label, colour, marker in METHODS:
            byk = rows.get((scene, key), {})
            ks = sorted(byk)
            if not ks:
                continue
            axes[0][column].plot(ks, [seconds(byk[k]) for k in ks], "-", color=colour,
                                 marker=marker, label=label)
            axes[1][column].plot(ks, [100 * byk[k]["energy_lost_J"] / byk[k]["energy_start_J"]
                                      for k in ks], "-", color=colour, marker=marker, label=label)
        first = next(iter(rows[(scene, METHODS[0][0])].values()))
        axes[0][column].set_title(f"{scene} ({int(first['points']):,} points)")
        axes[0][column].axhline(1, color="grey", lw=0.8, ls=":")
        for row in (0, 1):
            axes[row][column].set_xscale("log")
            axes[row][column].grid(True, alpha=0.3)
        axes[0][column].set_yscale("log")
        axes[1][column].set_xlabel("spring stiffness k [N/m]")
    axes[0][0].set_ylabel("wall seconds per simulated second\n(below the dotted line: real time)")
    axes[1][0].set_ylabel("energy lost over the run [% of E0]")
    axes[0][1].legend(fontsize=8)
    fig.suptitle("Stiff springs: velocity Verlet at its stable step against implicit Euler")
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


def main(json_path, doc_path, png_path):
    context, rows = load(json_path)
    plot(rows, png_path)
    machine = (
        f"{platform.processor() or platform.machine()}, {context.get('num_cpus')} CPUs at "
        f"{context.get('mhz_per_cpu')} MHz, load {context.get('load_avg')}, {context.get('date')}"
    )
    block = (
        "<!-- stiff:begin -->\n"
        + table(rows)
        + "\n\n"
        + verdicts(rows)
        + f"\n\nMachine: {machine}; one thread; medians of 3 runs.\n"
        + "<!-- stiff:end -->"
    )
    with open(doc_path) as f:
        doc = f.read()
    doc = re.sub(r"<!-- stiff:begin -->.*?<!-- stiff:end -->", lambda _: block, doc, flags=re.S)
    with open(doc_path, "w") as f:
        f.write(doc)


if __name__ == "__main__":
    main(*sys.argv[1:4])
