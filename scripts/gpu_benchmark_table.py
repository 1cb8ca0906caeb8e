#!/usr/bin/env python3
"""The frame benchmarks' JSON as a Markdown table of frame times, frames per second and GPU pass
times, with the renderer, device and size each ran on (scripts/gpu-benchmarks.sh)."""
import json
import sys

PASSES = ["shadow", "reflection", "terrain", "water", "sky", "particles", "post"]


def main(path):
    data = json.load(open(path))
    ctx = data["context"]
    print(f"Host: {ctx.get('host_name', '?')}, {ctx.get('num_cpus', '?')} CPUs, run "
          f"{ctx.get('date', '?')}\n")
    print("| benchmark | renderer, device, size | frame | fps | GPU ms per pass ("
          + ", ".join(PASSES) + ") |")
    print("| --- | --- | ---: | ---: | --- |")
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            print(f"| {b['name']} | skipped: {b.get('error_message', '')} | | | |")
            continue
        ms = b["real_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
        gpu = ", ".join(f"{b[f'gpu_{p}_ms']:.3f}" for p in PASSES if f"gpu_{p}_ms" in b)
        print(f"| {b['name']} | {b.get('label', '')} | {ms:.3f} ms | {1000.0 / ms:.0f} | {gpu} |")


if __name__ == "__main__":
    main(sys.argv[1])
