#!/usr/bin/env python3
"""Markdown summary of a bench_laws JSON file (--benchmark_out=laws.json --benchmark_out_format=json).

One row per (benchmark family, tyre, regime): throughput (batch mean, CPU time per call), per-call
latency min/p50/p99/p99.9/max (each including the timer), the timer's own p50 beside them, the net
p50 (latency p50 - timer p50), and the cold-cache p50/p99.

Usage: bench/summarize_laws.py laws.json [> laws.md]
"""
import collections
import json
import sys


def main(path):
    with open(path) as f:
        data = json.load(f)
    rows = collections.OrderedDict()
    timer = None
    for b in data["benchmarks"]:
        name = b["name"]
        if name.startswith("timer/overhead"):
            timer = b
            continue
        parts = name.split("/")
        # family/law/tyre/regime/kind[/...]
        key = tuple(parts[:4])
        kind = parts[4]
        r = rows.setdefault(key, {})
        if kind == "throughput":
            threads = b.get("threads", 1)
            unit = b.get("time_unit", "ns")
            scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[unit]
            r["thr%d" % threads] = b["cpu_time"] * scale if threads == 1 else 1e9 / b["items_per_second"]
        elif kind == "latency":
            r["lat"] = b
        elif kind == "latency_cold":
            r["cold"] = b
    ctx = data.get("context", {})
    print("Machine: %s CPUs at %s MHz (%s); timer %s; pinned CPU %s; load average %s." % (
        ctx.get("num_cpus"), ctx.get("mhz_per_cpu"), ctx.get("host_name"), ctx.get("rtire_timer"),
        ctx.get("rtire_pinned_cpu"), ctx.get("load_avg")))
    if timer:
        print("Timer alone (empty timed region, 2^20 samples): min %.1f, p50 %.1f, p99 %.1f, p99.9 %.1f, max %.0f ns." % (
            timer["min_ns"], timer["p50_ns"], timer["p99_ns"], timer["p999_ns"], timer["max_ns"]))
    print()
    print("| benchmark | tyre | regime | throughput ns/call | 2 threads ns/call | latency min | p50 | p99 | p99.9 | max | timer p50 | net p50 | cold p50 | cold p99 |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for (fam, law, tyre, regime), r in rows.items():
        lat, cold = r.get("lat"), r.get("cold")
        def g(b, k):
            return "%.0f" % b[k] if b and k in b else "-"
        print("| %s/%s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            fam, law, tyre, regime,
            "%.1f" % r["thr1"] if "thr1" in r else "-",
            "%.1f" % r["thr2"] if "thr2" in r else "-",
            g(lat, "min_ns"), g(lat, "p50_ns"), g(lat, "p99_ns"), g(lat, "p999_ns"), g(lat, "max_ns"),
            g(lat, "timer_p50_ns"), g(lat, "net_p50_ns"), g(cold, "p50_ns"), g(cold, "p99_ns")))


if __name__ == "__main__":
    main(sys.argv[1])
