"""Plot the columns of a ct trajectory CSV (first column: time) into a PNG file."""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("csv")
    parser.add_argument("png")
    parser.add_argument("--title", default="")
    parser.add_argument("--columns", default="", help="comma-separated column names to plot")
    parser.add_argument("--ylabel", default="value")
    args = parser.parse_args()

    try:
        with open(args.csv, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        print(f"plot: cannot read {args.csv}: {e}", file=sys.stderr)
        return 1
    if len(rows) < 2:
        print(f"plot: {args.csv} has no data rows", file=sys.stderr)
        return 1
    header, data = rows[0], rows[1:]
    try:
        values = [[float(v) for v in row] for row in data]
    except ValueError as e:
        print(f"plot: {args.csv} holds a non-numeric value: {e}", file=sys.stderr)
        return 1
    wanted = [c for c in args.columns.split(",") if c] or header[1:]
    missing = [c for c in wanted if c not in header]
    if missing:
        print(f"plot: columns {missing} not in {header}", file=sys.stderr)
        return 1

    t = [row[0] for row in values]
    fig, ax = plt.subplots(figsize=(10, 5.5), dpi=110)
    for name in wanted:
        j = header.index(name)
        ax.plot(t, [row[j] for row in values], label=name, linewidth=1.4)
    ax.set_xlabel(header[0] + " [s]")
    ax.set_ylabel(args.ylabel)
    ax.set_title(args.title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small", ncol=2)
    fig.tight_layout()
    fig.savefig(args.png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
