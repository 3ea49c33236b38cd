"""Plot and tabulate the speed benchmark (issue 5); run with /usr/bin/python3 (matplotlib).

    /usr/bin/python3 bench/speed/plot.py RESULTS.csv RESULTS.md LOG.txt docs/performance.md docs/images/performance.png

Draws point-steps per second against n (points per edge of the jelly cube) on log axes for the
library and each peer, and replaces the part of docs/performance.md between the markers
<!-- results:begin --> and <!-- results:end --> with the benchmark's own table and summary, the
machine and its load.
"""

import csv
import platform
import re
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

CURVES = [
    ("pointmass_double_euler-cromer_1t", "pointmass, 1 thread", "C0", "-", "o"),
    ("pointmass_double_euler-cromer_2t", "pointmass, 2 threads", "C0", "--", "s"),
    ("pointmass_float_euler-cromer_1t", "pointmass float, 1 thread", "C2", "-", "^"),
    ("article_euler-cromer", "the article's design", "C1", "-", "D"),
    ("odeint_symplectic_euler", "Boost.Odeint symplectic_euler", "C4", "-", "v"),
    ("bullet_softbody", "Bullet soft body (other algorithm)", "C3", "-", "x"),
]


def main(csv_path, results_md, log_path, doc_path, png_path):
    rates = defaultdict(dict)
    with open(csv_path, newline="") as f:
        for row in csv.DictReader(f):
            rates[row["implementation"]][int(row["n"])] = float(row["point_steps_per_second"])

    fig, ax = plt.subplots(figsize=(9.5, 5))
    for key, label, colour, style, marker in CURVES:
        if key not in rates:
            continue
        ns = sorted(rates[key])
        ax.plot(ns, [rates[key][n] for n in ns], style, color=colour, marker=marker, label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ns = sorted({n for curve in rates.values() for n in curve})
    ax.set_xticks(ns)
    ax.set_xticklabels([f"{n}\n({n ** 3:,} pts)" for n in ns])
    ax.minorticks_off()
    ax.yaxis.set_major_locator(matplotlib.ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda y, _: f"{y:.0e}"))
    ax.set_xlabel("n (points per edge of the jelly cube; n^3 points, about 13 n^3 springs)")
    ax.set_ylabel("point-steps per second (Euler-Cromer; double unless marked)")
    ax.set_title("TZbiorPunktowMaterialnych against its peers")
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1))
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)

    with open(results_md) as f:
        results = f.read().strip()
    with open(log_path) as f:
        log = re.sub(r"\x1b\[[0-9;]*m", "", f.read())  # the console reporter's colours
    load = re.findall(r"load average: ([0-9., ]+)", log)
    extra = [line for line in log.splitlines()
             if line.startswith(("STREAM-like", "n = 100:", "10^7 points:"))]
    machine = f"{platform.node()}: {cpu_name()}, {platform.machine()}, Linux {platform.release()}"
    block = "\n".join([
        "<!-- results:begin -->",
        f"Machine: {machine}." + (f" Load average at the start: {load[0]}." if load else ""),
        "",
        results,
        "",
        *[f"    {line}" for line in extra],
        "<!-- results:end -->",
    ])
    with open(doc_path) as f:
        doc = f.read()
    doc = re.sub(r"<!-- results:begin -->.*<!-- results:end -->", lambda _: block, doc, flags=re.S)
    with open(doc_path, "w") as f:
        f.write(doc)


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip() + f" ({cpu_count()} cores)"
    except OSError:
        pass
    return "unknown CPU"


def cpu_count():
    import os
    return os.cpu_count()


if __name__ == "__main__":
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    main(*sys.argv[1:])
