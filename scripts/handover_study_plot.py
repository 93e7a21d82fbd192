#!/usr/bin/env python3
"""Plots the a3 speed study of scripts/handover-study.sh.

Usage: handover_study_plot.py OUT_DIR PNG

Reads OUT_DIR/speed-{fast,default,slow,ideal}/sweep.csv (skylink sweep over uav.altitude_m
with fixed:V policies) and draws, against the speed, per altitude and trigger setting:
handovers, handover failures, ping-pongs and radio link failures per km. Writes PNG and,
beside it, the plotted table (.dat). Exit codes: 0 done, 2 bad usage or missing input.
"""
import csv
import os
import subprocess
import sys

SETTINGS = [("ideal", "ideal (strongest cell)", "dt 3"),
            ("fast", "a3 TTT 40 ms, Off 0 dB", "dt 1"),
            ("default", "a3 TTT 160 ms, Off 2 dB", "dt 2"),
            ("slow", "a3 TTT 480 ms, Off 3 dB", "dt 4")]
ALTITUDES = ["100", "150", "300"]
COLOURS = {"100": "#1b9e77", "150": "#d95f02", "300": "#7570b3"}
# (axis title, sweep.csv column); the first is per km already, the others per mission.
PANELS = [("handovers per km", "ho_rate_per_km_mean"),
          ("handover failures per km", "ho_failures_mean"),
          ("ping-pongs per km", "ping_pongs_mean"),
          ("radio link failures per km", "rlfs_mean")]


def fail(message):
    print(f"handover_study_plot: {message}", file=sys.stderr)
    sys.exit(2)


def path_length_km(scenario_yaml):
    """mission.path_length_m of an effective scenario.yaml, in km."""
    section = None
    with open(scenario_yaml) as f:
        for line in f:
            if line and not line[0].isspace() and ":" in line:
                section = line.split(":")[0]
            elif section == "mission" and line.strip().startswith("path_length_m:"):
                return float(line.split(":")[1].split("#")[0]) / 1000.0
    fail(f"{scenario_yaml}: no mission.path_length_m")


def main():
    if len(sys.argv) != 3:
        fail("usage: handover_study_plot.py OUT_DIR PNG")
    out_dir, png = sys.argv[1], sys.argv[2]
    table = {}  # (setting, altitude) -> [(speed, values...)]
    for setting, _, _ in SETTINGS:
        path = os.path.join(out_dir, f"speed-{setting}", "sweep.csv")
        if not os.path.exists(path):
            fail(f"{path}: missing (run scripts/handover-study.sh speed)")
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                if not row["policy"].startswith("fixed:"):
                    continue
                speed = float(row["policy"][len("fixed:"):])
                key = (setting, str(int(float(row["value"]))))
                table.setdefault(key, []).append(
                    [speed] + [float(row[column]) for _, column in PANELS])
    # The per-mission counts become per km, over the sweeps' own path length.
    path_km = path_length_km(os.path.join(out_dir, "speed-default", "scenario.yaml"))
    dat = os.path.splitext(png)[0] + ".dat"
    blocks = []
    with open(dat, "w") as f:
        f.write("# speed_mps " + " ".join(c for _, c in PANELS) + " (per km)\n")
        for setting, _, _ in SETTINGS:
            for altitude in ALTITUDES:
                rows = sorted(table.get((setting, altitude), []))
                if not rows:
                    fail(f"no rows for {setting} at {altitude} m")
                f.write(f"# {setting} {altitude} m\n")
                for r in rows:
                    values = [r[0], r[1]] + [v / path_km for v in r[2:]]
                    f.write(" ".join(f"{v:.6g}" for v in values) + "\n")
                f.write("\n\n")
                blocks.append((setting, altitude))
    script = ["set terminal pngcairo size 1400,1150 font 'Sans,11'",
              f"set output '{png}'",
              "set multiplot layout 2,2 margins 0.07,0.98,0.16,0.94 spacing 0.08,0.1 "
              "title 'Handovers against speed: ideal and a3 models, three altitudes "
              "(10 km random-direction paths)'",
              "set grid", "set xlabel 'speed [m/s]'", "set logscale x", "set xrange [0.9:32]",
              "set xtics (1, 2, 3, 5, 10, 20, 30)",
              # One legend for the four panels, below them.
              "set key at screen 0.5,0.075 center horizontal maxrows 3 font 'Sans,10' "
              "width -2 samplen 3"]
    for p, (title, _) in enumerate(PANELS):
        script.append(f"set ylabel '{title} (log scale; 0 not drawn)'")
        # The settings span three decades: a log axis shows them all (0, the ideal model's
        # failures, is not drawn).
        script.append("set logscale y")
        script.append("set yrange [0.01:*]")
        if p > 0:
            script.append("unset key")
        plots = []
        for index, (setting, altitude) in enumerate(blocks):
            label = next(l for s, l, _ in SETTINGS if s == setting)
            dash = next(d for s, _, d in SETTINGS if s == setting)
            plots.append(f"'{dat}' index {index} using 1:{p + 2} with linespoints {dash} lw 2 "
                         f"pt 7 ps 0.7 lc rgb '{COLOURS[altitude]}' title '{label}, {altitude} m'")
        script.append("plot " + ", \\\n  ".join(plots))
    script.append("unset multiplot")
    result = subprocess.run(["gnuplot"], input="\n".join(script), text=True)
    if result.returncode != 0:
        fail("gnuplot failed")
    print(f"handover_study_plot: wrote {png} and {dat}")


if __name__ == "__main__":
    main()
