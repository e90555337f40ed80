#!/usr/bin/env python3
"""Plots logged jumps and the fitted jump model (like the paper's Figure 8).

usage: plot_jumps.py SAMPLES.csv MODEL.json OUT.png
Left: sampled trajectories (height above take-off vs time), coloured by the
effective hold, with the model's prediction for a few holds. Middle: apex
height vs effective hold with the least-squares quadratic. Right: apex height
at a full press vs speed with the least-squares line.
"""
import csv
import json
import math
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def height(m, t, hold):
    def hold_h(t):
        if t <= m["early_s"]:
            return m["early_rise_px_s"] * t
        return m["early_rise_px_s"] * m["early_s"] + m["rise_px_s"] * (t - m["early_s"])

    if t <= hold:
        return hold_h(t)
    if hold <= m["early_s"]:
        u = m.get("early_release_px_s") or m["early_rise_px_s"]
    else:
        u = m.get("release_px_s") or m["rise_px_s"]
    g, vmax = m["gravity_px_s2"], m["max_fall_px_s"]
    tau, t_term = t - hold, (u + vmax) / g
    y0 = hold_h(hold)
    if tau <= t_term:
        return y0 + u * tau - 0.5 * g * tau * tau
    return y0 + u * t_term - 0.5 * g * t_term ** 2 - vmax * (tau - t_term)


def effective_hold(m, press, speed):
    limit = m["press_cap_s"]
    if m["limit_s_per_px_s"] > 0:
        limit = min(limit, m["limit_s_per_px_s"] * speed)
    limit = max(0.0, limit)
    tick = m.get("tick_s", 0)
    if tick <= 0:
        return max(0.0, min(press, limit))
    if press <= limit:
        return max(1.0, round(press / tick)) * tick
    return max(1.0, math.floor(limit / tick + 1e-6)) * tick


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    samples_path, model_path, out_path = sys.argv[1:]
    with open(model_path) as f:
        m = json.load(f)
    jumps = defaultdict(list)
    info = {}
    with open(samples_path) as f:
        for row in csv.DictReader(f):
            j = int(row["jump"])
            jumps[j].append((float(row["t_s"]), float(row["height_px"])))
            info[j] = (float(row["press_s"]), float(row["speed_px_s"]))
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    cmap = plt.get_cmap("viridis")
    cap = m["press_cap_s"]
    holds, apexes, full_v, full_apex = [], [], [], []
    for j, pts in jumps.items():
        press, speed = info[j]
        hold = effective_hold(m, press, speed)
        ts, ys = zip(*pts)
        ax[0].plot(ts, ys, color=cmap(hold / cap), lw=0.6, alpha=0.5)
        holds.append(hold)
        apexes.append(max(ys))
        if press >= cap - 1e-6 and hold < cap - 1.5 * m.get("tick_s", 0):
            full_v.append(speed)
            full_apex.append(max(ys))
    for hold in (1 / 60, 0.1, 0.2, cap):
        ts = [i / 200 for i in range(0, 241)]
        ys = [height(m, t, hold) for t in ts]
        ax[0].plot(ts, ys, "r-", lw=1.6)
    ax[0].set_ylim(bottom=-5)
    ax[0].set_xlabel("time since the key went down (s)")
    ax[0].set_ylabel("height above take-off (frame px)")
    ax[0].set_title(f"{len(jumps)} logged jumps (blue..yellow: hold) and the model (red)")
    c = m["height_vs_press"]
    ax[1].scatter(holds, apexes, s=6, alpha=0.5)
    xs = [i * cap / 100 for i in range(101)]
    ax[1].plot(xs, [c[0] + c[1] * x + c[2] * x * x for x in xs], "r-")
    ax[1].set_xlabel("effective key hold (s)")
    ax[1].set_ylabel("apex height (frame px)")
    ax[1].set_title("apex vs press duration (least squares)")
    s = m["height_vs_speed"]
    ax[2].scatter(full_v, full_apex, s=6, alpha=0.5)
    if full_v:
        xs = [min(full_v) + i * (max(full_v) - min(full_v)) / 100 for i in range(101)]
        ax[2].plot(xs, [s[0] + s[1] * x for x in xs], "r-")
    ax[2].set_xlabel("speed (frame px/s)")
    ax[2].set_ylabel("apex height at a full press (frame px)")
    ax[2].set_title("apex vs speed below the 350 ms cap")
    fig.suptitle(
        f"jump model: gravity {m['gravity_px_s2']:.0f} px/s², rise {m['rise_px_s']:.0f} px/s, "
        f"cap {m['press_cap_s'] * 1000:.0f} ms, rms {m['rms_px']:.2f} px"
    )
    fig.tight_layout()
    fig.savefig(out_path, dpi=90)


if __name__ == "__main__":
    main()
