#!/usr/bin/env python3
"""Turns Google Benchmark JSON into a Markdown table: name, real time, throughput counters."""
import json
import sys


def main(path):
    data = json.load(open(path))
    ctx = data["context"]
    print(f"Machine: {ctx.get('host_name', '?')}, {ctx.get('num_cpus', '?')} CPUs at "
          f"{ctx.get('mhz_per_cpu', '?')} MHz, run {ctx.get('date', '?')}\n")
    print("| benchmark | real time | items/s | bytes/s | counters |")
    print("| --- | ---: | ---: | ---: | --- |")
    skip = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads",
            "iterations", "real_time", "cpu_time", "time_unit", "items_per_second",
            "bytes_per_second", "family_index", "per_family_instance_index", "aggregate_name",
            "error_occurred", "error_message", "label"}
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            print(f"| {b['name']} | skipped: {b.get('error_message', '')} | | | |")
            continue
        counters = ", ".join(f"{k}={v:.4g}" for k, v in b.items()
                             if k not in skip and isinstance(v, (int, float)))
        ips = f"{b['items_per_second']:.3g}" if "items_per_second" in b else ""
        bps = f"{b['bytes_per_second'] / 1e9:.2f} GB/s" if "bytes_per_second" in b else ""
        print(f"| {b['name']} | {b['real_time']:.4g} {b['time_unit']} | {ips} | {bps} | {counters} |")


if __name__ == "__main__":
    main(sys.argv[1])
