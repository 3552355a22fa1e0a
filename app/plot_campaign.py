#!/usr/bin/python3
"""Plots of an rlvsim Monte Carlo campaign file (rlvsim montecarlo).

    plot_campaign.py CAMPAIGN.h5 OUTDIR

Writes, from the complete runs (layout in sim/campaign/campaign_file.h):
  campaign_footprint.png   touch-down points and the 3-sigma covariance
                           ellipse over the nominal ground track (left: the
                           whole flight with the booster impacts; right: the
                           touch-down area in east/north km about the mean
                           touch-down point), as `rlvsim report` computes it
                           (io/campaign_report.h: sample covariance, n - 1,
                           WGS-84 tangent plane).
  campaign_histograms.png  histograms of the extrema, with the campaign's
                           limits (root attribute "limits") as red lines.
  campaign_deflection_histograms.png  max |deflection| of every surface.
  campaign_deflection_envelopes.png   deflection of every surface against
                           time for the kept runs (--keep): each kept run
                           thin, their min-max envelope shaded, the nominal
                           black. Skipped with a note without kept runs.
Uses Debian's python3-matplotlib, python3-h5py and python3-numpy. Figures
whose data the file does not have are skipped with a note.
"""
import json
import math
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEG = 180.0 / math.pi
WGS84_A = 6378137.0
WGS84_F = 1.0 / 298.257223563
K_SIGMA = 3.0


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def east_north(lat0, lon0, lat, lon):
    """Local tangent-plane metres, as wgs84_east_north in io/campaign_report.cpp."""
    e2 = WGS84_F * (2.0 - WGS84_F)
    s = math.sin(lat0)
    w = math.sqrt(1.0 - e2 * s * s)
    n = WGS84_A / w
    m = WGS84_A * (1.0 - e2) / w ** 3
    dlon = np.remainder(lon - lon0 + math.pi, 2.0 * math.pi) - math.pi
    return dlon * n * math.cos(lat0), (lat - lat0) * m


def ellipse_points(x, y, k=K_SIGMA):
    """Mean, and points of the k-sigma ellipse of (x, y) (sample covariance, n - 1)."""
    c = np.cov(np.vstack([x, y]), ddof=1)
    values, vectors = np.linalg.eigh(c)
    a = np.linspace(0.0, 2.0 * math.pi, 200)
    unit = np.vstack([np.cos(a), np.sin(a)])
    pts = vectors @ (np.sqrt(np.maximum(values, 0.0))[:, None] * k * unit)
    return np.mean(x), np.mean(y), pts[0] + np.mean(x), pts[1] + np.mean(y)


def load(path):
    f = h5py.File(path, "r")
    runs = f["runs"]
    status = np.array([text(s) for s in runs["status"][()]])
    complete = status == "complete"
    outputs = {}
    units = {}
    for name in runs:
        if name in ("index", "seed", "inputs", "status", "error", "wall_time_s"):
            continue
        outputs[name] = runs[name][()]
        units[name] = text(runs[name].attrs.get("units", ""))
    limits = []
    if "limits" in f.attrs:
        try:
            limits = json.loads(text(f.attrs["limits"]))
        except ValueError:
            limits = []
    kept = {}
    if "trajectories" in f:
        for name in f["trajectories"]:
            t = f["trajectories"][name]["trajectory"]
            kept[name] = {s: t[s][()] for s in t}
    return f, status, complete, outputs, units, limits, kept


def plot_footprint(outdir, outputs, complete, kept, notes):
    need = ["touchdown_latitude", "touchdown_longitude"]
    if any(n not in outputs for n in need):
        notes.append("campaign_footprint.png: skipped (no touch-down outputs)")
        return
    lat = outputs["touchdown_latitude"][complete]
    lon = outputs["touchdown_longitude"][complete]
    ok = np.isfinite(lat) & np.isfinite(lon)
    lat, lon = lat[ok], lon[ok]
    if len(lat) == 0:
        notes.append("campaign_footprint.png: skipped (no complete run touched down)")
        return
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 5.5))
    nominal = kept.get("nominal")
    if nominal is not None and "latitude" in nominal:
        ax1.plot(nominal["longitude"] * DEG, nominal["latitude"] * DEG, "k-", linewidth=1.0,
                 label="nominal ground track")
        if "booster_latitude" in nominal:
            b = nominal["booster_altitude"] > 0.0 if "booster_altitude" in nominal else slice(None)
            ax1.plot(nominal["booster_longitude"][b] * DEG, nominal["booster_latitude"][b] * DEG, "--",
                     color="0.5", linewidth=0.8, label="nominal booster track")
    else:
        notes.append("campaign_footprint.png: no nominal trajectory in the file (montecarlo --keep N draws it)")
    ax1.plot(lon * DEG, lat * DEG, ".", color="tab:blue", markersize=4, label=f"touch-down ({len(lat)} runs)")
    if "booster_impact_latitude" in outputs:
        blat = outputs["booster_impact_latitude"][complete]
        blon = outputs["booster_impact_longitude"][complete]
        bok = np.isfinite(blat) & np.isfinite(blon)
        if bok.any():
            ax1.plot(blon[bok] * DEG, blat[bok] * DEG, "x", color="tab:orange", markersize=4,
                     label="booster impact")
    lat0, lon0 = float(np.mean(lat)), float(math.atan2(np.mean(np.sin(lon)), np.mean(np.cos(lon))))
    e, n = east_north(lat0, lon0, lat, lon)
    if len(lat) >= 3:
        _, _, ex, ny = ellipse_points(e, n)
        # Back to degrees for the left panel (the same tangent plane, inverted).
        e2 = WGS84_F * (2.0 - WGS84_F)
        w = math.sqrt(1.0 - e2 * math.sin(lat0) ** 2)
        nn, mm = WGS84_A / w, WGS84_A * (1.0 - e2) / w ** 3
        ax1.plot((lon0 + ex / (nn * math.cos(lat0))) * DEG, (lat0 + ny / mm) * DEG, "r-", linewidth=1.2,
                 label="3-sigma ellipse")
        ax2.plot(ex / 1e3, ny / 1e3, "r-", linewidth=1.5, label="3-sigma ellipse (98.9 % of a 2-D normal)")
    ax1.set_xlabel("longitude [deg]")
    ax1.set_ylabel("latitude [deg]")
    ax1.set_title("ground track and landing footprint")
    ax1.grid(True, alpha=0.4)
    ax1.legend(fontsize=8, loc="best")
    ax2.plot(e / 1e3, n / 1e3, ".", color="tab:blue", markersize=5, label="touch-down")
    ax2.plot([0.0], [0.0], "k+", markersize=10, label="mean touch-down")
    if nominal is not None and "latitude" in nominal:
        ne, nn_ = east_north(lat0, lon0, nominal["latitude"], nominal["longitude"])
        span = max(np.ptp(e), np.ptp(n), 1.0) * 1.5 / 1e3
        near = (np.abs(ne / 1e3) < 3 * span) & (np.abs(nn_ / 1e3) < 3 * span)
        ax2.plot(ne[near] / 1e3, nn_[near] / 1e3, "k-", linewidth=1.0, label="nominal ground track")
        ax2.plot([ne[-1] / 1e3], [nn_[-1] / 1e3], "ks", markersize=6, label="nominal touch-down")
    ax2.set_xlabel("east of the mean touch-down [km]")
    ax2.set_ylabel("north [km]")
    ax2.set_title(f"touch-down area, lat {lat0 * DEG:.4f} deg, lon {lon0 * DEG:.4f} deg")
    ax2.set_aspect("equal", adjustable="datalim")
    ax2.grid(True, alpha=0.4)
    ax2.legend(fontsize=8, loc="best")
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "campaign_footprint.png"), dpi=110)
    plt.close(fig)


SCALES = {  # output: (factor, axis label)
    "touchdown_downrange": (1e-3, "touch-down downrange [km]"),
    "touchdown_crossrange": (1e-3, "touch-down crossrange [km]"),
    "apogee_altitude": (1e-3, "apogee [km]"),
    "max_dynamic_pressure": (1e-3, "max q [kPa]"),
    "max_q_alpha_ascent": (1.0, "max |q alpha| ascent [Pa rad]"),
    "max_q_alpha_descent": (1.0, "max |q alpha| descent [Pa rad]"),
    "max_heat_flux_ascent": (1e-4, "max heat flux ascent [W/cm^2]"),
    "max_heat_flux_descent": (1e-4, "max heat flux descent [W/cm^2]"),
    "booster_impact_downrange": (1e-3, "booster impact downrange [km]"),
    "touchdown_time": (1.0, "touch-down time [s]"),
}


def histogram_grid(outdir, filename, names, outputs, complete, limits, labels, notes):
    names = [n for n in names if n in outputs and np.isfinite(outputs[n][complete]).any()]
    if not names:
        notes.append(f"{filename}: skipped (no outputs)")
        return
    cols = 4 if len(names) > 6 else 3
    rows = int(math.ceil(len(names) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.0 * cols, 3.0 * rows), squeeze=False)
    for ax, name in zip(axes.flat, names):
        factor, label = labels(name)
        v = outputs[name][complete]
        v = v[np.isfinite(v)] * factor
        ax.hist(v, bins=max(5, min(40, int(math.sqrt(len(v))) + 1)), color="tab:blue", alpha=0.8)
        for lim in limits:
            if lim.get("output") != name:
                continue
            for key in ("min", "max"):
                if key in lim:
                    ax.axvline(lim[key] * factor, color="red", linewidth=1.2, label=f"limit {key}")
        ax.set_xlabel(label, fontsize=8)
        ax.set_ylabel("runs", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(names):]:
        ax.axis("off")
    fig.suptitle(f"{filename.replace('.png', '').replace('_', ' ')}: {int(complete.sum())} complete runs")
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, filename), dpi=100)
    plt.close(fig)


def surfaces_of(kept):
    for prefix in ("deflection_", "trim_"):
        names = set()
        for t in kept.values():
            names |= {s[len(prefix):] for s in t if s.startswith(prefix) and np.ndim(t[s]) == 1}
        if names:
            return prefix, sorted(names)
    return None, []


def plot_envelopes(outdir, kept, notes):
    if not kept:
        notes.append("campaign_deflection_envelopes.png: skipped (no kept runs: montecarlo --keep N)")
        return
    prefix, surfaces = surfaces_of(kept)
    if not surfaces:
        notes.append("campaign_deflection_envelopes.png: skipped (the kept runs have no deflection signals)")
        return
    cols = 4
    rows = int(math.ceil(len(surfaces) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 2.8 * rows), squeeze=False, sharex=True)
    t_end = max(float(t["time"][-1]) for t in kept.values())
    grid = np.linspace(0.0, t_end, 2000)
    dispersed = {k: t for k, t in kept.items() if k != "nominal"}
    for ax, s in zip(axes.flat, surfaces):
        name = prefix + s
        stack = []
        for t in dispersed.values():
            if name not in t:
                continue
            ax.plot(t["time"], t[name] * DEG, color="tab:blue", linewidth=0.4, alpha=0.5)
            v = np.interp(grid, t["time"], t[name] * DEG, left=np.nan, right=np.nan)
            stack.append(v)
        if stack:
            with np.errstate(all="ignore"):
                arr = np.array(stack)
                lo = np.nanmin(np.where(np.isnan(arr), np.inf, arr), axis=0)
                hi = np.nanmax(np.where(np.isnan(arr), -np.inf, arr), axis=0)
            ok = np.isfinite(lo) & np.isfinite(hi)
            ax.fill_between(grid[ok], lo[ok], hi[ok], color="tab:blue", alpha=0.2, linewidth=0)
        if "nominal" in kept and name in kept["nominal"]:
            ax.plot(kept["nominal"]["time"], kept["nominal"][name] * DEG, "k-", linewidth=0.8)
        ax.set_title(s, fontsize=9)
        ax.set_ylabel("[deg]", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, alpha=0.3)
    for ax in list(axes.flat)[len(surfaces):]:
        ax.axis("off")
    for ax in axes[-1]:
        ax.set_xlabel("time [s]", fontsize=8)
    kind = "trim deflection (point mass)" if prefix == "trim_" else "achieved deflection"
    fig.suptitle(f"{kind} against time: {len(dispersed)} kept runs (blue, min-max shaded), nominal (black)")
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, "campaign_deflection_envelopes.png"), dpi=100)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    path, outdir = sys.argv[1], sys.argv[2]
    os.makedirs(outdir, exist_ok=True)
    f, status, complete, outputs, units, limits, kept = load(path)
    notes = []
    plot_footprint(outdir, outputs, complete, kept, notes)
    histogram_grid(outdir, "campaign_histograms.png", list(SCALES), outputs, complete, limits,
                   lambda n: SCALES[n], notes)
    deflections = sorted(n for n in outputs if n.startswith("max_deflection_"))
    histogram_grid(outdir, "campaign_deflection_histograms.png", deflections, outputs, complete, limits,
                   lambda n: (DEG, n.replace("max_deflection_", "max |") + "| [deg]"), notes)
    plot_envelopes(outdir, kept, notes)
    for n in notes:
        print("note:", n)
    written = sorted(x for x in os.listdir(outdir) if x.startswith("campaign_") and x.endswith(".png"))
    print(f"wrote {len(written)} figures to {outdir}: {', '.join(written)}")
    f.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
