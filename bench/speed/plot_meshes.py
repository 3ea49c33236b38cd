"""Plot the mesh benchmark (issue 11); run with /usr/bin/python3 (matplotlib).

    build/bench/speed/pointmass_mesh_speed --markdown=mesh.md
    /usr/bin/python3 bench/speed/plot_meshes.py mesh.md docs/images/meshes.png

Reads the benchmark's own results table (one row a mesh and size) and draws the cost of a spring
in an Euler-Cromer step against n for each mesh, on one thread (solid) and two (dashed).
"""

import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MESHES = [
    ("lattice", "sceny::Kostka's lattice", "C0"),
    ("coords", "lattice, rest lengths from coordinates", "C1"),
    ("shuffled", "lattice, points in a random order", "C3"),
    ("tets", "tetrahedral mesh (6 a cell, jittered)", "C2"),
    ("cloth", "cloth from a triangle list (jittered)", "C4"),
    ("cloud", "unstructured: random points, no order", "C5"),
]


def read_table(path):
    """{mesh: [(n, ns a spring on 1 thread, on 2)]} from the table of the --markdown file."""
    rows = defaultdict(list)
    header = None
    with open(path, encoding="utf-8") as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if "ns/spring 1t" in cells:
                header = cells
                continue
            if header is None or len(cells) != len(header) or not cells[1].isdigit():
                continue
            row = dict(zip(header, cells))
            rows[row["mesh"]].append((int(row["n"]), float(row["ns/spring 1t"]), float(row["2t"])))
    if not rows:
        sys.exit(f"{path}: no results table")
    return rows


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = read_table(sys.argv[1])
    fig, ax = plt.subplots(figsize=(8, 5))
    for mesh, label, colour in MESHES:
        points = sorted(rows.get(mesh, []))
        if not points:
            continue
        n = [p[0] for p in points]
        ax.plot(n, [p[1] for p in points], "-o", color=colour, label=f"{label}, 1 thread")
        ax.plot(n, [p[2] for p in points], "--s", color=colour, label="  2 threads", alpha=0.7)
    ax.set_xscale("log")
    ax.set_xticks(sorted({p[0] for points in rows.values() for p in points}))
    ax.get_xaxis().set_major_formatter(plt.ScalarFormatter())
    ax.get_xaxis().set_minor_locator(plt.NullLocator())
    ax.set_ylim(bottom=0)
    ax.set_xlabel("n (points per edge; the cloth has about n^3 points)")
    ax.set_ylabel("ns a spring a step (Euler-Cromer, double)")
    ax.set_title("The meshes users bring: the cost of a spring")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
