"""The contact network (force chains) of one snapshot, from its frame_<step>_contacts.csv
(`output.contacts = "csv"` or `"both"`). Each contact is a line from grain to partner, its width and
colour set by the normal force F_n over the mean; the intruder (read from the run directory the
CSV lies in: config.toml, manifest.json, timeseries.csv) is drawn at its pose of that step."""
import argparse
import json
import math
import os
import re
import tomllib

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.patches import Ellipse

from plotstyle import plt, read_csv


def intruder_pose(run_dir, step):
    """(x, y, theta, R1, R2) of the intruder at `step`, x wrapped into the box; None without one."""
    with open(os.path.join(run_dir, "config.toml"), "rb") as f:
        cfg = tomllib.load(f)
    if not cfg.get("intruder", {}).get("enabled", True):
        return None
    with open(os.path.join(run_dir, "manifest.json")) as f:
        length_x = json.load(f)["box"][0]
    ts = read_csv(os.path.join(run_dir, "timeseries.csv"))
    at = np.nonzero(ts["step"] == step)[0]
    if len(at) == 0:
        return None
    k = at[0]
    x = math.remainder(ts["x"][k], length_x)
    return x, ts["y"][k], ts["theta"][k], cfg["intruder"]["semi_major"], cfg["intruder"]["semi_minor"]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--input", required=True, help="RUN/snapshots/frame_<step>_contacts.csv")
    ap.add_argument("--output", required=True, help="PNG (a PDF is written beside it)")
    ap.add_argument("--half-width", type=float, default=0.0,
                    help="show |x - x_intruder|, |y - y_intruder| <= this [d]; 0 = everything")
    args = ap.parse_args()
    c = read_csv(args.input)
    match = re.search(r"frame_(\d+)_contacts\.csv$", args.input)
    run_dir = os.path.dirname(os.path.dirname(os.path.abspath(args.input)))
    pose = intruder_pose(run_dir, int(match.group(1))) if match else None

    fn = c["force_normal"]
    mean = fn[fn > 0].mean() if np.any(fn > 0) else 1.0
    segments = np.stack([np.column_stack([c["x1"], c["y1"]]), np.column_stack([c["x2"], c["y2"]])], axis=1)
    fig, ax = plt.subplots(figsize=(6.0, 5.0))
    ax.grid(False)
    lines = LineCollection(segments, linewidths=0.4 * np.clip(fn / mean, 0, 6), cmap="magma_r",
                           array=np.clip(fn / mean, 0, 4))
    ax.add_collection(lines)
    fig.colorbar(lines, ax=ax, label="$F_n$ / mean $F_n$")
    if pose:
        x, y, theta, r1, r2 = pose
        ax.add_patch(Ellipse((x, y), 2 * r1, 2 * r2, angle=math.degrees(theta), fc="0.85", ec="k", lw=0.8))
    if pose and args.half_width > 0:
        ax.set_xlim(pose[0] - args.half_width, pose[0] + args.half_width)
        ax.set_ylim(pose[1] - args.half_width, pose[1] + args.half_width)
    else:
        ax.autoscale_view()
    ax.set_aspect("equal")
    ax.set_xlabel("$x/d$")
    ax.set_ylabel("$y/d$")
    step = f"step {match.group(1).lstrip('0') or '0'}" if match else ""
    ax.set_title(f"contact network, {step}: {len(fn)} contacts", fontsize=9)
    fig.savefig(args.output)
    fig.savefig(os.path.splitext(args.output)[0] + ".pdf")


if __name__ == "__main__":
    main()
