#!/usr/bin/env python3
"""Regenerate the README's results table from dualquat_bench's JSON output.

    python3 bench/summary_to_markdown.py build/release/bench/bench_results.json > table.md

The same table as `dualquat_bench --dq_markdown=FILE` writes (run_benchmarks writes it to
<build>/bench/bench_summary.md), but from a saved JSON file, e.g. a CI artifact. Rows are the
benchmarks named <kernel>/<impl>/<precision>; the baseline and the target are read from the label
("vs <kernel>/<impl>, target <= x" or "BASELINE: ..."). ns per item = 1e9 / items_per_second,
median over the repetitions (or the "median" aggregate if only aggregates were saved).
"""
import json
import re
import statistics
import sys


def main(path):
    with open(path) as f:
        data = json.load(f)
    ctx = data.get("context", {})
    samples, aggregates, labels, order = {}, {}, {}, []
    for b in data["benchmarks"]:
        name = b.get("run_name", b["name"])
        parts = name.split("/")
        if len(parts) < 3 or parts[2] not in ("float", "double") or b.get("error_occurred"):
            continue
        key = (parts[0], parts[1])
        if key not in order:
            order.append(key)
        labels[key] = b.get("label", "")
        ips = b.get("items_per_second")
        ns = 1e9 / ips if ips else None
        if ns is None:
            continue
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                aggregates[key + (parts[2],)] = (ns, b.get("repetitions", 1))
        else:
            samples.setdefault(key + (parts[2],), []).append(ns)

    def median(key):
        if key in samples:
            return statistics.median(samples[key]), len(samples[key])
        return aggregates.get(key, (None, 0))

    def fmt_ns(ns):
        if ns is None:
            return "-"
        return f"{ns:.2f}" if ns < 10 else f"{ns:.1f}" if ns < 1000 else f"{ns:.0f}"

    reps = 0
    print("| kernel | impl | float ns | float ratio | double ns | double ratio | baseline | target |")
    print("|---|---|---:|---:|---:|---:|---|---|")
    for kernel, impl in order:
        label = labels[(kernel, impl)]
        m = re.match(r"vs (\S+?)(?:, target <= ([0-9.]+))?(?:;|$)", label)
        baseline = m.group(1) if m else None
        target = float(m.group(2)) if m and m.group(2) else None
        cells, status = [], []
        for prec in ("float", "double"):
            ns, n = median((kernel, impl, prec))
            reps = max(reps, n)
            ratio = None
            if baseline and ns:
                bk, bi = baseline.split("/", 1)
                base, _ = median((bk, bi, prec))
                ratio = ns / base if base else None
            cells += [fmt_ns(ns), f"{ratio:.2f}" if ratio else ""]
            if target:
                status.append("-" if ratio is None else "ok" if ratio <= target else "MISS")
        base_text = "*baseline*" if label.startswith("BASELINE") else (baseline or "")
        target_text = f"<= {target:.2f}  {status[0]}/{status[1]}" if target else ""
        print(f"| {kernel} | {impl} | " + " | ".join(cells) + f" | {base_text} | {target_text} |")
    runs = f"Median of {reps} repetitions" if reps > 1 else "One run"
    print(f"\n{runs}, ns per operation on one core (ratio < 1: faster than the baseline). "
          f"{ctx.get('dualquat_cpu', '?')} ({ctx.get('dualquat_isa', 'ISA not recorded')}), "
          f"{ctx.get('dualquat_compiler', '?')}, "
          f"`{ctx.get('dualquat_flags', '?')}`, load average "
          f"{' '.join(f'{x:.2f}' for x in ctx.get('load_avg', []))}, {ctx.get('date', '?')}.")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
