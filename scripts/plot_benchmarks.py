#!/usr/bin/env python3
"""Plots mesh build time and LOD frame time against heightfield size from Google Benchmark JSON.

    scripts/plot_benchmarks.py build/benchmarks.json docs/images/performance-size.png

Reads the BM_MeshBuild runs (TerrainMesh build into reused storage, per sample count) and the
BM_FrameHeightfieldSize runs (a whole frame with CDLOD, every feature on) and draws both on
log-log axes. With repetitions, the median aggregate is used; otherwise the mean of the runs.

Needs matplotlib (Debian: apt-get install python3-matplotlib). It is only for regenerating the
docs' figure, so it is not among the packages scripts/common.sh installs; without it this script
exits with status 2 and says so, and scripts/benchmarks.sh skips the plot.
--if-present: when the JSON lacks either benchmark (a filtered run), say so and exit 0 without
writing, so a partial run never replaces the figure.
"""
import json
import re
import sys

SERIES = {
    "mesh build, all threads (BM_MeshBuild/auto_threads)": re.compile(
        r"^BM_MeshBuild/auto_threads/(\d+)(/|$)"),
    "mesh build, one thread (BM_MeshBuild/one_thread)": re.compile(
        r"^BM_MeshBuild/one_thread/(\d+)(/|$)"),
    # perPass:1 runs fence every pass with glFinish (per-pass timings), so their totals are
    # slower than a real frame: only the unfenced runs (perPass:0, or no such argument) count.
    "frame with LOD, every feature on (BM_FrameHeightfieldSize)": re.compile(
        r"^BM_FrameHeightfieldSize/side:(\d+)(?!.*perPass:1)(/|$)"),
}
# The frame series is required, and at least one mesh build series.
REQUIRED = [["mesh build, all threads (BM_MeshBuild/auto_threads)",
             "mesh build, one thread (BM_MeshBuild/one_thread)"],
            ["frame with LOD, every feature on (BM_FrameHeightfieldSize)"]]
TO_MS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}


def series(data):
    """label -> sorted [(side, milliseconds)]."""
    runs = {}  # (label, side) -> (medians, plain times)
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            continue
        name = b.get("run_name", b["name"])
        for label, pattern in SERIES.items():
            match = pattern.match(name)
            if not match:
                continue
            ms = b["real_time"] * TO_MS[b["time_unit"]]
            medians, plain = runs.setdefault((label, int(match.group(1))), ([], []))
            if b.get("run_type") == "aggregate":
                if b.get("aggregate_name") == "median":
                    medians.append(ms)
            else:
                plain.append(ms)
    out = {}
    for (label, side), (medians, plain) in runs.items():
        value = medians[0] if medians else sum(plain) / len(plain) if plain else None
        if value is not None:
            out.setdefault(label, []).append((side, value))
    return {label: sorted(points) for label, points in out.items()}


def plot(data, points, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.0, 4.2), dpi=100)
    markers = iter(["o", "s", "^"])
    for label in SERIES:
        if label in points:
            sides = [p[0] for p in points[label]]
            ax.plot(sides, [p[1] for p in points[label]], marker=next(markers), label=label)
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    sides = sorted({side for pts in points.values() for side, _ in pts})
    ax.set_xticks(sides)
    ax.set_xticklabels([f"{s}²" for s in sides])
    ax.minorticks_off()
    ax.set_xlabel("heightfield size, samples")
    ax.set_ylabel("time, ms (log)")
    ctx = data.get("context", {})
    ax.set_title(f"Time against heightfield size ({ctx.get('num_cpus', '?')} CPUs, "
                 f"{ctx.get('date', '?')[:10]})", fontsize=10)
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=100)


def main(argv):
    if_present = "--if-present" in argv
    args = [a for a in argv if a != "--if-present"]
    if len(args) != 2:
        sys.exit("usage: plot_benchmarks.py [--if-present] BENCHMARKS.json OUT.png")
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("plot_benchmarks.py: matplotlib is missing (Debian: apt-get install "
              "python3-matplotlib); no plot written", file=sys.stderr)
        return 2
    data = json.load(open(args[0]))
    points = series(data)
    missing = [" or ".join(group) for group in REQUIRED if not any(l in points for l in group)]
    if missing:
        print(f"plot_benchmarks.py: {args[0]} has no {'; no '.join(missing)} results; "
              "no plot written", file=sys.stderr)
        return 0 if if_present else 1
    plot(data, points, args[1])
    print(f"wrote {args[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
