#!/usr/bin/python3
"""Writes the WBRV guidance tables of config/wbrv/guidance/ (see README.md):

  ascent_steering.csv     open-loop steering angles against time since lift-off
  descent_alpha_mach.csv  commanded angle of attack against Mach

Both are INITIAL GUESSES written for this project (no third-party data in
them). The ascent table is checked here by a planar point-mass flight of the
lift-off stack with the synthetic HS9-class thrust curve of
../shared/vehicle-data/booster/hs9_representative_synthetic_thrust_time.csv,
whose results go into the CSV header; after burn-out the table is extended by
the flight-path angle of that flight (zero angle of attack in the coast to
separation). A later issue optimises the steering against the point-mass
reference trajectory.

Run from anywhere with /usr/bin/python3 (standard library only):
    /usr/bin/python3 config/wbrv/guidance/derive_guidance_tables.py
"""

import csv
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
SHARED = os.path.normpath(os.path.join(REPO, "..", "shared"))
THRUST_CSV = os.path.join(SHARED, "vehicle-data", "booster", "hs9_representative_synthetic_thrust_time.csv")

# ---- design knots (initial guesses) -------------------------------------------------------------
VERTICAL_RISE_END_S = 6.0  # [s] vertical rise to clear the pad (paper section 4)
# [s], [deg] pitch = elevation of body x above the launch-point horizontal (model/ascent_guidance.h):
# a gravity-turn-like program, 59 deg at 30 s, 28 deg at burn-out (91 s). Tuned by hand with the check
# below to burn-out Mach ~6 and apogee 65-70 km (1 deg less pitch from 30 s on lowers the apogee ~4.5 km).
PITCH_KNOTS = [(0.0, 90.0), (VERTICAL_RISE_END_S, 90.0), (10.0, 86.0), (15.0, 79.5), (20.0, 72.5),
               (25.0, 65.5), (30.0, 59.0), (40.0, 50.0), (50.0, 43.5), (60.0, 38.5), (70.0, 34.0),
               (80.0, 31.0), (91.0, 28.0)]
COAST_KNOT_TIMES_S = [100.0, 110.0, 120.0]  # [s] pitch = flight-path angle of the check flight
YAW_DEG = 90.0   # [deg] due east (launch azimuth 90 deg)
ROLL_DEG = 0.0   # [deg] wings level once pitched over (body z below the horizon)

# [-], [deg]: alpha ~29 deg hypersonic (paper section 4, fig. 7), down through the supersonic
# speed-brake window (Mach 3 .. 1.2) to ~8 deg subsonic, below the 10 deg rudder threshold
# (paper section 3.8: rudders effective for alpha < 10 deg, late in the flight).
ALPHA_KNOTS = [(0.3, 8.0), (0.8, 8.0), (0.95, 9.0), (1.2, 11.0), (2.0, 15.0), (3.0, 20.0),
               (4.0, 25.0), (4.5, 28.0), (5.0, 29.0), (8.0, 29.0)]

# ---- plausibility check: planar point mass over a spherical rotating Earth ---------------------
LIFTOFF_MASS_KG = 12750.0      # ../shared/vehicle-data/mission/hex01_public_facts.csv (estimate)
WINGED_BODY_MASS_KG = 1750.0   # same file
LAUNCH_LATITUDE_RAD = math.radians(13.72)
MU_M3_S2 = 398600.448e9        # paper Table 1
EARTH_RADIUS_M = 6378137.0     # paper Table 1 (equatorial; the launch site is near the equator)
OMEGA_EARTH_RAD_S = 0.7292115e-4
SEPARATION_Q_PA = 2000.0       # paper section 3.8 / README: separation when q falls below 2 kPa
# [-], [m^2] drag area C_D S of the stack at zero alpha: an assumption for this check, within ~15 %
# of CA * S of config/wbrv/aero/stack_small_alpha.csv (S = 0.785 m^2) at every Mach.
STACK_DRAG_AREA = [(0.0, 0.70), (0.8, 0.73), (1.05, 1.40), (1.2, 1.47), (1.5, 1.40), (2.0, 1.18),
                   (3.0, 0.91), (5.0, 0.72), (8.0, 0.64)]
WINGED_BODY_DRAG_AREA_M2 = 0.6  # [m^2] ~0.08 x 7.6 m^2 at low alpha (assumption)
DT_S = 0.01


def lerp(knots, x):
    if x <= knots[0][0]:
        return knots[0][1]
    for (x0, y0), (x1, y1) in zip(knots, knots[1:]):
        if x <= x1:
            return y0 + (x - x0) / (x1 - x0) * (y1 - y0)
    return knots[-1][1]


def read_thrust():
    """[(t_s, thrust_vac_N, mdot_kg_s)] and the nozzle exit area [m^2] from the header."""
    rows, exit_area = [], None
    with open(THRUST_CSV) as f:
        for line in f:
            if line.startswith("#"):
                for token in line.replace(";", " ").split():
                    if token.startswith("Ae_m2="):
                        exit_area = float(token.split("=")[1])
                continue
            if line.startswith("t_s"):
                continue
            t, f_vac, mdot = (float(v) for v in line.split(",")[:3])
            rows.append((t, f_vac, mdot))
    if exit_area is None:
        raise SystemExit(THRUST_CSV + ": no Ae_m2= in the header")
    return rows, exit_area


def us1976(h_m):
    """Density [kg/m^3], speed of sound [m/s], pressure [Pa] of the US Standard Atmosphere 1976
    below 86 km (NOAA/NASA/USAF 1976, Table 4 layer constants; geopotential altitude)."""
    layers = [(0.0, 288.15, -0.0065, 101325.0), (11000.0, 216.65, 0.0, 22632.06),
              (20000.0, 216.65, 0.001, 5474.889), (32000.0, 228.65, 0.0028, 868.0187),
              (47000.0, 270.65, 0.0, 110.9063), (51000.0, 270.65, -0.0028, 66.93887),
              (71000.0, 214.65, -0.002, 3.956420)]
    r_gas, g0, r0 = 287.05287, 9.80665, 6356766.0
    h = min(max(h_m, 0.0), 86000.0)
    hp = r0 * h / (r0 + h)
    hb, tb, lapse, pb = next(layer for layer in reversed(layers) if hp >= layer[0])
    t = tb + lapse * (hp - hb)
    p = pb * math.exp(-g0 * (hp - hb) / (r_gas * tb)) if lapse == 0.0 else pb * (t / tb) ** (-g0 / (r_gas * lapse))
    if h_m > 86000.0:
        p *= math.exp(-(h_m - 86000.0) / 6000.0)  # thin tail, irrelevant to the check
    return p / (r_gas * t), math.sqrt(1.4 * r_gas * t), p


def fly(thrust_rows, exit_area):
    """Point-mass flight along the table; returns a summary and the flight-path angles [deg] at
    COAST_KNOT_TIMES_S. Thrust along the commanded pitch (zero thrust angle), no lift; the
    Earth's rotation enters as the centrifugal and Coriolis terms of eastward flight."""
    burn_end = thrust_rows[-1][0]

    def thrust(t, p):
        if t >= burn_end:
            return 0.0, 0.0
        f_vac, mdot = lerp([(r[0], r[1]) for r in thrust_rows], t), lerp([(r[0], r[2]) for r in thrust_rows], t)
        return max(f_vac - p * exit_area, 0.0), mdot

    w_cos = OMEGA_EARTH_RAD_S * math.cos(LAUNCH_LATITUDE_RAD)
    state = [EARTH_RADIUS_M, 0.0, 0.0, 0.0, LIFTOFF_MASS_KG]  # r, downrange angle, v_r, v_t, m
    separated = False
    summary = {"q_max_Pa": 0.0, "apogee_m": 0.0}
    coast = {}

    def deriv(t, s):
        r, _, vr, vt, m = s
        rho, a, p = us1976(r - EARTH_RADIUS_M)
        v = math.hypot(vr, vt)
        gamma = math.atan2(vr, vt) if v > 1.0 else math.pi / 2
        f, mdot = thrust(t, p)
        pitch = math.radians(lerp(PITCH_KNOTS, t)) if f > 0.0 else gamma
        area = WINGED_BODY_DRAG_AREA_M2 if separated else lerp(STACK_DRAG_AREA, v / a)
        drag = 0.5 * rho * v * v * area
        g = MU_M3_S2 / r**2
        ar = (f * math.sin(pitch) - drag * math.sin(gamma)) / m - g + vt * vt / r \
            + 2.0 * w_cos * vt + w_cos * w_cos * r
        at = (f * math.cos(pitch) - drag * math.cos(gamma)) / m - vr * vt / r - 2.0 * w_cos * vr
        return [vr, vt / r, ar, at, -mdot], (rho, a, v, gamma)

    t = 0.0
    while t < 600.0:
        d1, (rho, a, v, gamma) = deriv(t, state)
        h = state[0] - EARTH_RADIUS_M
        q = 0.5 * rho * v * v
        summary["q_max_Pa"] = max(summary["q_max_Pa"], q)
        summary["apogee_m"] = max(summary["apogee_m"], h)
        if "burnout" not in summary and t >= burn_end:
            summary["burnout"] = (t, h, v / a, math.degrees(gamma))
        if not separated and t > burn_end and q < SEPARATION_Q_PA:
            separated = True
            summary["separation"] = (t, h, v / a)
            state[4] = WINGED_BODY_MASS_KG
        for tc in COAST_KNOT_TIMES_S:
            if tc not in coast and t >= tc - 1e-9:
                coast[tc] = math.degrees(gamma)
        if state[2] < 0.0 and h < summary["apogee_m"] - 1.0:
            break
        k = [d1]
        for c in (0.5, 0.5, 1.0):
            s = [x + c * DT_S * dx for x, dx in zip(state, k[-1])]
            k.append(deriv(t + c * DT_S, s)[0])
        state = [x + DT_S / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4) for x, a1, a2, a3, a4 in zip(state, *k)]
        state[4] = max(state[4], WINGED_BODY_MASS_KG if separated else 0.0)
        t += DT_S
    summary["downrange_at_apogee_m"] = state[1] * EARTH_RADIUS_M
    return summary, coast


def main():
    thrust_rows, exit_area = read_thrust()
    summary, coast = fly(thrust_rows, exit_area)
    tb, hb, mb, gb = summary["burnout"]
    ts, hs, ms = summary["separation"]
    check = (f"# point-mass check (derive_guidance_tables.py): burn-out t = {tb:.1f} s, h = {hb / 1e3:.1f} km, "
             f"Mach {mb:.2f}, flight-path angle {gb:.1f} deg; q_max = {summary['q_max_Pa'] / 1e3:.0f} kPa; "
             f"separation (q < 2 kPa) t = {ts:.0f} s, h = {hs / 1e3:.1f} km, Mach {ms:.2f}; "
             f"apogee {summary['apogee_m'] / 1e3:.1f} km at {summary['downrange_at_apogee_m'] / 1e3:.0f} km downrange")
    knots = list(PITCH_KNOTS) + [(tc, round(coast[tc], 1)) for tc in COAST_KNOT_TIMES_S]

    with open(os.path.join(HERE, "ascent_steering.csv"), "w", newline="") as f:
        f.write("# WBRV open-loop ascent steering table: INITIAL GUESS written for this project (no third-party data);\n"
                "#   a later issue optimises it. Written by derive_guidance_tables.py (do not edit by hand).\n"
                "# angles: 3-2-1 Euler angles of the commanded body w.r.t. the launch-point NED frame frozen at lift-off\n"
                "#   (model/ascent_guidance.h): pitch = elevation of body x above the launch horizontal (90 = up),\n"
                "#   yaw = azimuth from north (90 = due east), roll about body x (0 = wings level once pitched over)\n"
                f"# launch due east from 13.72 N, 80.23 E; vertical rise to {VERTICAL_RISE_END_S:g} s, gravity-turn-like pitch-over;\n"
                f"#   rows after burn-out ({', '.join(f'{t:g}' for t in COAST_KNOT_TIMES_S)} s) follow the flight-path angle of the check\n"
                "#   flight (zero alpha in the coast to separation); the table holds its last row beyond 120 s\n"
                "# units: time_s [s] since lift-off; pitch_deg, yaw_deg, roll_deg [deg] (read as radians by sim/config/gnc_config.cpp)\n"
                + check + "\n"
                "#   12.75 t stack, HS9-class synthetic thrust (../shared/vehicle-data/booster), assumed drag area, no lift\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["time_s", "pitch_deg", "yaw_deg", "roll_deg"])
        for t, p in knots:
            w.writerow([f"{t:g}", f"{p:g}", f"{YAW_DEG:g}", f"{ROLL_DEG:g}"])

    with open(os.path.join(HERE, "descent_alpha_mach.csv"), "w", newline="") as f:
        f.write("# WBRV descent angle-of-attack schedule: INITIAL GUESS written for this project (no third-party data).\n"
                "#   Written by derive_guidance_tables.py (do not edit by hand).\n"
                "# shape from the paper (section 4, fig. 7: alpha rises to ~29 deg in the descent; section 3.8: rudders\n"
                "#   effective below alpha 10 deg, late in the flight): 29 deg from Mach 5 up, a ramp down through the\n"
                "#   speed-brake window (Mach 3 .. 1.2) to 8 deg subsonic; held constant beyond both ends\n"
                "# units: mach [-]; alpha_deg [deg] (read as radians by sim/config/gnc_config.cpp)\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["mach", "alpha_deg"])
        for m, a in ALPHA_KNOTS:
            w.writerow([f"{m:g}", f"{a:g}"])
    print(check.lstrip("# "))


if __name__ == "__main__":
    main()
