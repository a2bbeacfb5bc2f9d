"""Median ratios of Google Benchmark results against the baseline of each group.

Usage: /usr/bin/python3 benchmarks/ratios.py results.json [baseline-suffix]
Benchmarks are named <group>/<variant>; the baseline variant defaults to "hand_written".
The ratio is baseline_time / variant_time: 1.0 means as fast as the baseline, 0.9 is 10 % slower.
"""
import json
import sys


def main() -> int:
    path = sys.argv[1]
    baseline = sys.argv[2] if len(sys.argv) > 2 else "hand_written"
    with open(path) as f:
        data = json.load(f)
    medians = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") == "median":
            medians[b["run_name"]] = b["real_time"], b["time_unit"]
    if not medians:
        for b in data["benchmarks"]:
            medians[b["name"]] = b["real_time"], b["time_unit"]
    print(f"{'benchmark':34s} {'median':>14s} {'ratio vs ' + baseline:>22s}")
    for name, (t, unit) in medians.items():
        group = name.split("/")[0]
        base = medians.get(f"{group}/{baseline}")
        ratio = f"{base[0] / t:.3f}" if base else "-"
        print(f"{name:34s} {t:11.1f} {unit:2s} {ratio:>22s}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
