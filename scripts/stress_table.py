"""Markdown table of skylink-stress runs: one row per run, the median of each figure per
variant, and the ratio of each variant's medians to the first variant's.

    python3 scripts/stress_table.py OUT NAME REPS VARIANT [VARIANT...]

reads OUT/NAME-VARIANT-RUN/stress.json for RUN in 1..REPS (a missing run is skipped).
"""
import json
import statistics
import sys

COLUMNS = [
    ("segments", lambda j: j["kpis"]["segments"]),
    ("lost", lambda j: j["kpis"]["lost"]),
    ("seg/s", lambda j: j["throughput"]["segments_per_s"]),
    ("p50 ms", lambda j: j["loop_ms"]["p50"]),
    ("p99 ms", lambda j: j["loop_ms"]["p99"]),
    ("svc us/seg", lambda j: j["service"]["cpu_us_per_segment"]),
    ("agents us/seg", lambda j: j["agents"]["cpu_us_per_segment"]),
    ("svc peak MiB", lambda j: j["service"]["end"]["peak_rss_kib"] / 1024),
]


def main(out, name, reps, variants):
    print("| run | " + " | ".join(c for c, _ in COLUMNS) + " | verdict |")
    print("|---" * (len(COLUMNS) + 2) + "|")
    medians = {}
    for variant in variants:
        rows = []
        for r in range(1, reps + 1):
            try:
                with open(f"{out}/{name}-{variant}-{r}/stress.json") as f:
                    j = json.load(f)
            except OSError:
                continue
            rows.append(j)
            cells = " | ".join(f"{fn(j):.4g}" for _, fn in COLUMNS)
            verdict = "PASS" if not j["problems"] else "FAIL"
            print(f"| {name}-{variant}-{r} | {cells} | {verdict} |")
        if rows:
            medians[variant] = [statistics.median(fn(j) for j in rows) for _, fn in COLUMNS]
            cells = " | ".join(f"{m:.4g}" for m in medians[variant])
            print(f"| **{name}-{variant} median** | {cells} | |")
    base = variants[0]
    for variant in variants[1:]:
        if base in medians and variant in medians:
            ratio = [b / a if a else float("nan") for a, b in zip(medians[base], medians[variant])]
            cells = " | ".join(f"{x:.3f}" for x in ratio)
            print(f"| **{name} {variant} / {base}** | {cells} | |")


if __name__ == "__main__":
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:])
