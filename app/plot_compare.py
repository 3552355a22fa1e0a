#!/usr/bin/python3
"""Plots of a run against a reference trajectory (`rlvsim compare --plot`).

    plot_compare.py RUN.h5 REFERENCE.h5 OUTDIR

Figures (PNG, in OUTDIR):
  fig05_altitude_vs_time       simulation against reference altitude, with the
                               run's events (the paper's Figure 5)
  altitude_vs_downrange        both trajectories in the vertical plane
  speed_vs_time                |velocity_ned| (Earth-relative) of both
  flight_path_angle_vs_time    flight-path angle of both
  ascent_deviation_vs_time     run minus reference up to the earlier apogee,
                               reference interpolated at the run's times (the
                               alignment of sim/reference/trajectory_comparison.h)

Uses Debian's python3-matplotlib, python3-h5py and python3-numpy. The files
have been checked by `rlvsim compare` before this runs (it needs time,
altitude, velocity_ned, flight_path_angle, downrange). SI in the files; the
axes show km, deg, m/s.
"""
import json
import math
import os
import sys

import h5py
import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEG = 180.0 / math.pi
RUN_STYLE = {"color": "tab:blue", "linewidth": 1.3}
MIN_SPEED_FOR_GAMMA = 1.0  # [m/s]
REF_STYLE = {"color": "tab:red", "linewidth": 1.3, "linestyle": "--"}


class Track:
    """The signals of one file that the figures need, and its first events."""

    def __init__(self, path, role):
        with h5py.File(path, "r") as f:
            traj = f["trajectory"]
            self.t = traj["time"][()]
            self.h = traj["altitude"][()]
            self.speed = np.linalg.norm(traj["velocity_ned"][()], axis=1)
            # Below 1 m/s (on the pad, at lift-off) v has no direction: no flight-path angle drawn,
            # as in the comparison itself (sim/reference/trajectory_comparison.h).
            self.gamma = np.where(self.speed >= MIN_SPEED_FOR_GAMMA, traj["flight_path_angle"][()], np.nan)
            self.downrange = traj["downrange"][()]
            self.events = {}
            if "events" in f and "name" in f["events"]:
                names = [n.decode() if isinstance(n, bytes) else str(n) for n in f["events"]["name"][()]]
                for n, t in zip(names, f["events"]["time"][()]):
                    if not n.startswith("actuator_"):
                        self.events.setdefault(n, float(t))
            name = ""
            if "config" in f.attrs:
                try:
                    name = json.loads(f.attrs["config"]).get("name", "")
                except ValueError:
                    name = ""
        self.label = f"{role}: {name or os.path.basename(path)}"
        self.apogee = self.events.get("apogee", float(self.t[-1]))


def save(fig, outdir, name, notes):
    fig.tight_layout()
    path = os.path.join(outdir, name + ".png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    notes.append(f"{name}: {path}")


def both(title, xlabel, ylabel, run, ref, x, y):
    """One figure with the run and the reference: y(track) against x(track)."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(x(run), y(run), label=run.label, **RUN_STYLE)
    ax.plot(x(ref), y(ref), label=ref.label, **REF_STYLE)
    ax.set_title(title)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.4)
    ax.legend(loc="best", fontsize=8)
    return fig, ax


def figure5(outdir, run, ref, notes):
    fig, ax = both("Altitude: simulation against reference (Figure 5)",
                   "time [s]", "altitude [km]", run, ref, lambda k: k.t, lambda k: k.h / 1e3)
    # Event markers on the run's curve (the mission's events, not the actuator limits, nor the
    # booster's impact, which is not a point of this trajectory). Events closer than 3 % of the
    # time span and 5 % of the altitude span share one label, so that lift-off and the two events
    # seconds later stay legible.
    marked = sorted(((n, te) for n, te in run.events.items() if n != "booster_impact"), key=lambda kv: kv[1])
    span = float(run.t[-1] - run.t[0]) or 1.0
    h_span = float(run.h.max() - run.h.min()) or 1.0
    groups = []
    for name, te in marked:
        if (groups and te - groups[-1][0][1] < 0.03 * span
                and abs(np.interp(te, run.t, run.h) - np.interp(groups[-1][0][1], run.t, run.h)) < 0.05 * h_span):
            groups[-1].append((name, te))
        else:
            groups.append([(name, te)])
    for group in groups:
        for _, te in group:
            ax.plot([te], [float(np.interp(te, run.t, run.h)) / 1e3], marker="o", markersize=4, color="black",
                    linestyle="none")
        t0 = group[0][1]
        ax.annotate("\n".join(n for n, _ in group), (t0, float(np.interp(t0, run.t, run.h)) / 1e3),
                    textcoords="offset points", xytext=(6, 2), fontsize=7, va="bottom")
    for name, te in ref.events.items():
        if name == "booster_impact":
            continue
        he = float(np.interp(te, ref.t, ref.h)) / 1e3
        ax.plot([te], [he], marker="x", markersize=5, color="tab:red", linestyle="none")
    ax.set_ylim(bottom=0.0, top=max(run.h.max(), ref.h.max()) / 1e3 * 1.12)
    ax.plot([], [], marker="o", color="black", linestyle="none", markersize=4, label="run events")
    ax.plot([], [], marker="x", color="tab:red", linestyle="none", markersize=5, label="reference events")
    ax.legend(loc="upper right", fontsize=8)
    save(fig, outdir, "fig05_altitude_vs_time", notes)


def ascent_deviation(outdir, run, ref, notes):
    t_end = min(run.apogee, ref.apogee)
    sel = (run.t >= ref.t[0]) & (run.t <= t_end)
    rsel = ref.t <= ref.apogee
    t = run.t[sel]
    if t.size == 0:
        notes.append("ascent_deviation_vs_time: skipped (no common ascent times)")
        return
    rows = [("altitude [m]", run.h, ref.h, 1.0), ("speed [m/s]", run.speed, ref.speed, 1.0),
            ("flight-path angle [deg]", run.gamma, ref.gamma, DEG), ("downrange [m]", run.downrange, ref.downrange, 1.0)]
    fig, axes = plt.subplots(len(rows), 1, figsize=(8, 8), sharex=True)
    for ax, (label, a, b, scale) in zip(axes, rows):
        d = (a[sel] - np.interp(t, ref.t[rsel], b[rsel])) * scale
        ax.plot(t, d, color="tab:purple", linewidth=1.1)
        ax.axhline(0.0, color="gray", linewidth=0.6)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, alpha=0.4)
    axes[0].set_title(f"Ascent deviation, run minus reference (by time, up to t = {t_end:.1f} s)")
    axes[-1].set_xlabel("time [s]")
    save(fig, outdir, "ascent_deviation_vs_time", notes)


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    run_path, ref_path, outdir = sys.argv[1:4]
    os.makedirs(outdir, exist_ok=True)
    run, ref = Track(run_path, "run"), Track(ref_path, "reference")
    notes = []
    figure5(outdir, run, ref, notes)
    fig, _ = both("Altitude against downrange", "downrange [km]", "altitude [km]",
                  run, ref, lambda k: k.downrange / 1e3, lambda k: k.h / 1e3)
    save(fig, outdir, "altitude_vs_downrange", notes)
    fig, _ = both("Speed (Earth-relative)", "time [s]", "speed [m/s]", run, ref,
                  lambda k: k.t, lambda k: k.speed)
    save(fig, outdir, "speed_vs_time", notes)
    fig, _ = both("Flight-path angle", "time [s]", "flight-path angle [deg]",
                  run, ref, lambda k: k.t, lambda k: k.gamma * DEG)
    save(fig, outdir, "flight_path_angle_vs_time", notes)
    ascent_deviation(outdir, run, ref, notes)
    for n in notes:
        print(n)
    return 0


if __name__ == "__main__":
    sys.exit(main())
