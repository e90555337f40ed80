#!/usr/bin/env python3
"""Draws the figures of `star-rt report` from its statistics (stats.json).

usage: report.py STATS.json OUT_DIR

Every number is computed by star-rt (src/run/results.cpp); this script only
draws: score_hist.png, press_hist.png, causes.png, and, when the statistics
have them, timing.png, detection.png, speed_error.png and jump_model.png.
"""
import json
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("report.py: matplotlib is missing (expected Debian's python3-matplotlib: apt-get install python3-matplotlib)")


def bars_from_hist(ax, hist, **kw):
    edges, counts = hist["edges"], hist["counts"]
    widths = [b - a for a, b in zip(edges[:-1], edges[1:])]
    ax.bar(edges[:-1], counts, width=widths, align="edge", edgecolor="white", linewidth=0.5, **kw)


def save(fig, out_dir, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, name), dpi=110)
    plt.close(fig)


def title_of(s):
    return f"{s.get('game', '')}, {s.get('player', '')} ({s.get('mode', '')}), {s['games']} games"


def score_hist(rep, out_dir):
    s = rep["summary"]
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    bars_from_hist(ax, rep["distance_hist"], color="#4878a8")
    ax.axvline(s["distance_mean_m"], color="#c03030", linestyle="--", label=f"mean {s['distance_mean_m']:.0f} m")
    ax.axvline(s["distance_median_m"], color="#303030", linestyle=":", label=f"median {s['distance_median_m']:.0f} m")
    ax.set_xlabel("distance (m)")
    ax.set_ylabel("games")
    ax.set_title("Score distribution: " + title_of(s), fontsize=10)
    ax.legend(fontsize=8)
    save(fig, out_dir, "score_hist.png")


def press_hist(rep, out_dir):
    p = rep["press"]
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    if p["n"] > 0:
        bars_from_hist(ax, p["hist"], color="#58a058")
    ref = p["reference_ms"]
    ax.axvline(ref["humans"], color="#c03030", linestyle="--", label=f"humans, mean {ref['humans']} ms (paper)")
    ax.axvline(ref["paper_agent"], color="#8040a0", linestyle="--",
               label=f"paper's agent, mean {ref['paper_agent']} ms")
    if p["n"] > 0:
        ax.axvline(p["mean_ms"], color="#202020", linestyle="-", label=f"ours, mean {p['mean_ms']:.0f} ms")
    ax.set_xlabel("key press duration (ms)")
    ax.set_ylabel("presses")
    ax.set_title(f"Key-press durations: {p['n']} presses", fontsize=10)
    ax.legend(fontsize=8)
    save(fig, out_dir, "press_hist.png")


def causes(rep, out_dir):
    c = rep["causes"]
    fig, ax = plt.subplots(figsize=(6.4, 3.2))
    names = [x["cause"] for x in c]
    counts = [x["count"] for x in c]
    ax.barh(names[::-1], counts[::-1], color="#a86848")
    for i, n in enumerate(counts[::-1]):
        ax.text(n, i, f" {n}", va="center", fontsize=8)
    ax.set_xlabel("games")
    ax.set_title("Causes of death", fontsize=10)
    save(fig, out_dir, "causes.png")


def timing(rep, out_dir):
    rows = rep["timing"]
    fig, ax = plt.subplots(figsize=(6.4, 0.5 + 0.35 * len(rows) + 1.2))
    names = [r["stage"] for r in rows][::-1]
    med = [r["median_ms"] for r in rows][::-1]
    p99 = [r["p99_ms"] for r in rows][::-1]
    y = range(len(rows))
    ax.barh([i + 0.2 for i in y], p99, height=0.4, color="#e0a040", label="p99")
    ax.barh([i - 0.2 for i in y], med, height=0.4, color="#4878a8", label="median")
    ax.set_yticks(list(y))
    ax.set_yticklabels(names, fontsize=8)
    positive = [v for v in med + p99 if v > 0]
    if positive and max(positive) / min(positive) > 100:
        ax.set_xscale("log")  # stages differ by orders of magnitude
    ax.set_xlabel("ms per agent step")
    ax.set_title("Per-stage timing (the paper's Table 1)", fontsize=10)
    ax.legend(fontsize=8)
    save(fig, out_dir, "timing.png")


def detection(rep, out_dir):
    rows = rep["detection"]["classes"]
    fig, ax = plt.subplots(figsize=(6.4, 3.2))
    x = list(range(len(rows)))
    ax.bar([i - 0.2 for i in x], [r["rate"] for r in rows], width=0.4, color="#4878a8", label="found / present")
    ax.set_ylim(0, 1)
    ax.set_ylabel("detection rate")
    ax.set_xticks(x)
    ax.set_xticklabels([r["class"] for r in rows])
    fp = ax.twinx()
    fp.bar([i + 0.2 for i in x], [r["false_positives_per_frame"] for r in rows], width=0.4, color="#c03030",
           label="false positives / frame")
    fp.set_ylabel("false positives per frame")
    handles = ax.get_legend_handles_labels()[0] + fp.get_legend_handles_labels()[0]
    ax.legend(handles, [h.get_label() for h in handles], fontsize=8, loc="upper right")
    ax.set_title(f"Detection rates over {rep['detection']['frames']} agent frames", fontsize=10)
    save(fig, out_dir, "detection.png")


def speed_error(rep, out_dir):
    e = rep["speed_error"]
    fig, ax = plt.subplots(figsize=(6.4, 3.4))
    bars_from_hist(ax, e, color="#4878a8")
    # Errors outside the binned range, as hatched bars just past each end.
    w = e["edges"][1] - e["edges"][0]
    lo, hi = e["edges"][0], e["edges"][-1]
    ax.bar([lo - 1.5 * w, hi + 0.5 * w], [e["below_range"], e["above_range"]], width=w, align="edge",
           color="#d0d0d0", edgecolor="#606060", hatch="//", label=f"beyond \u00b1{hi:.0f}")
    ax.legend(fontsize=8)
    for x in (-50, 50):
        ax.axvline(x, color="#c03030", linestyle="--")
    ax.set_xlabel("estimated minus true scroll speed (frame px/s)")
    ax.set_ylabel("frames")
    ax.set_title(f"Speed estimation error: {100 * e['within_50_share']:.1f}% within +-50 px/s, "
                 f"{e['below_range']} below / {e['above_range']} above the range", fontsize=9)
    save(fig, out_dir, "speed_error.png")


def jump_model(rep, out_dir):
    jm = rep["jump_model"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(9.6, 3.6))
    for tr in jm["trajectories"]:
        a.plot(tr["t_s"], tr["height_px"], label=f"hold {1000 * tr['hold_s']:.0f} ms")
    a.axhline(0, color="#888888", linewidth=0.5)
    a.set_xlabel("time since take-off (s)")
    a.set_ylabel("height above take-off (px)")
    a.set_title("Model trajectories", fontsize=10)
    a.legend(fontsize=8)
    if "samples" in jm:
        sm = jm["samples"]
        b.scatter(sm["effective_hold_s"], sm["apex_px"], s=6, color="#a0a0a0", label=f"logged jumps ({len(sm['apex_px'])})")
    c = jm["apex_curve"]
    b.plot(c["hold_s"], c["model_apex_px"], color="#4878a8", label="model apex")
    b.plot(c["hold_s"], c["quadratic_apex_px"], color="#c03030", linestyle="--", label="quadratic fit")
    b.set_xlabel("effective hold (s)")
    b.set_ylabel("apex height (px)")
    b.set_title(f"Apex vs hold (rms {jm['params'].get('rms_px', 0):.1f} px)", fontsize=10)
    b.legend(fontsize=8)
    save(fig, out_dir, "jump_model.png")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    stats_path, out_dir = sys.argv[1:]
    with open(stats_path) as f:
        rep = json.load(f)
    score_hist(rep, out_dir)
    press_hist(rep, out_dir)
    causes(rep, out_dir)
    if "timing" in rep:
        timing(rep, out_dir)
    if "detection" in rep:
        detection(rep, out_dir)
    if "speed_error" in rep:
        speed_error(rep, out_dir)
    if "jump_model" in rep:
        jump_model(rep, out_dir)


if __name__ == "__main__":
    main()
