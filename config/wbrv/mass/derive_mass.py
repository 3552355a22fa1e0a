#!/usr/bin/python3
"""Derives the mass properties of the WBRV stack and of the winged body alone.

Reads   config/wbrv/booster/hs9_motor.csv (written by ../booster/derive_booster.py
        from ../shared/vehicle-data/booster/; run that first)
Writes  config/wbrv/mass/stack_mass_properties.csv        (against burn time)
        config/wbrv/mass/winged_body_mass_properties.csv  (one row: constant)

Run from anywhere with /usr/bin/python3 (standard library only):
    /usr/bin/python3 config/wbrv/mass/derive_mass.py

Method: a build-up from simple solids (cylinders, cone, disks, a conical
nozzle shell), flat plates (wings, fins, body flap) and point masses. Each
component gives its mass m, centroid c and second-moment matrix about the
centroid J_c = integral (p - c)(p - c)^T dm, all in body axes. Totals:
    M = sum m,  c_cm = sum m c / M,
    J_cm = sum (J_c + m c c^T) - M c_cm c_cm^T,
    I = trace(J_cm) 1 - J_cm       (inertia tensor about the CM),
so Ixx = integral (y^2 + z^2) dm, ... and the products of inertia are
Ixy = J_cm[x][y] = integral x y dm (about the CM), the DAVE-ML/NESC sign
convention of model/rigid_body.h inertia_tensor() (the tensor holds -Ixy).
Working with J also guarantees that the principal moments obey the triangle
inequality (J is positive semi-definite by construction).

Axes and origin (body axes of the mission): x forward along the booster and
fuselage centreline, y to starboard, z down; origin at the winged body's nose
tip, so every station behind the nose is negative x.

Every number below is an ESTIMATE unless its comment gives a public source.
README.md in this folder tabulates them.
"""

import math
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parents[2]
MOTOR_TABLE = REPO / "config" / "wbrv" / "booster" / "hs9_motor.csv"
STACK_OUT = HERE / "stack_mass_properties.csv"
WINGED_OUT = HERE / "winged_body_mass_properties.csv"

# ---------------------------------------------------------------------------
# Vehicle facts (public, see ../shared/vehicle-data/README.md and
# mission/hex01_public_facts.csv) and estimates.
WB_MASS_KG = 1750.0          # public: winged body 1.75 t (ISRO/press)
WB_LENGTH_M = 6.5            # public: winged body 6.5 m
WB_HALF_SPAN_M = 2.1         # estimate: 1/5.7 Orbiter scale, b ~ 4.2 m (vehicle-data README)
FUSELAGE_RADIUS_M = 0.45     # estimate: ~0.9 m wide (1/5.7 of the Orbiter's ~5.2 m fuselage)
BOOSTER_LENGTH_M = 9.0       # public: HS9 booster ~9 m long (abplive.in, hex01 facts)
BOOSTER_RADIUS_M = 0.5       # public: S9 diameter 1.0 m
PROPELLANT_DENSITY = 1770.0  # [kg/m^3] HTPB composite, as in the Castor 4A header (1.770 kg/L)
NOZZLE_EXIT_AREA_M2 = 0.2509  # source header of the HS9 synthetic curve
BOOSTER_INERT_KG = 2000.0    # estimate: ~11 t booster (press) - 9 t propellant

# Stations [m] (x negative behind the nose tip).
X_WB_AFT = -WB_LENGTH_M                   # aft end of the winged body = top of the interstage
X_BOOSTER_AFT = X_WB_AFT - BOOSTER_LENGTH_M  # nozzle exit plane, -15.5 m


# ---------------------------------------------------------------------------
# Primitives: each returns (m, c, Jc) with Jc about the component's centroid.
def diag(a, b, c):
    return [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, c]]


def solid_cylinder_x(m, r, x0, x1, y=0.0, z=0.0):
    """Uniform solid cylinder along x from x0 to x1."""
    length = abs(x1 - x0)
    return m, [0.5 * (x0 + x1), y, z], diag(m * length**2 / 12, m * r**2 / 4, m * r**2 / 4)


def hollow_cylinder_x(m, r_out, r_in, x0, x1):
    """Uniform thick tube (the grain: burns from the port outward)."""
    length = abs(x1 - x0)
    radial = m * (r_out**2 + r_in**2) / 4
    return m, [0.5 * (x0 + x1), 0.0, 0.0], diag(m * length**2 / 12, radial, radial)


def thin_shell_x(m, r, x0, x1):
    """Thin cylindrical shell along x (case, interstage, skirt)."""
    length = abs(x1 - x0)
    return m, [0.5 * (x0 + x1), 0.0, 0.0], diag(m * length**2 / 12, m * r**2 / 2, m * r**2 / 2)


def solid_cone_x(m, r, x_apex, x_base):
    """Uniform solid cone, apex forward; centroid 3/4 of the height from the apex."""
    h = x_apex - x_base
    xc = x_apex - 0.75 * h
    return m, [xc, 0.0, 0.0], diag(3 * m * h**2 / 80, 3 * m * r**2 / 20, 3 * m * r**2 / 20)


def disk_x(m, r, x):
    """Thin uniform disk normal to x (closures)."""
    return m, [x, 0.0, 0.0], diag(0.0, m * r**2 / 4, m * r**2 / 4)


def point(m, p):
    return m, list(p), diag(0.0, 0.0, 0.0)


def frustum_shell_x(m, x0, r0, x1, r1):
    """Thin conical shell of uniform areal density between (x0, r0) and (x1, r1).
    The areal weight is proportional to r(x); every integrand is a polynomial of
    degree <= 3 in x, so 3-point Gauss-Legendre quadrature is exact."""
    nodes = [(-math.sqrt(0.6), 5 / 9), (0.0, 8 / 9), (math.sqrt(0.6), 5 / 9)]
    half, mid = 0.5 * (x1 - x0), 0.5 * (x1 + x0)
    w0 = w1 = w2 = wr2 = 0.0
    for s, w in nodes:
        x = mid + half * s
        r = r0 + (r1 - r0) * (x - x0) / (x1 - x0)
        w0 += w * r
        w1 += w * r * x
        w2 += w * r * x * x
        wr2 += w * r * r * r
    xc = w1 / w0
    jxx = m * (w2 / w0 - xc * xc)
    jrr = m * 0.5 * wr2 / w0  # a ring of radius r: integral y^2 dm = r^2/2 dm
    return m, [xc, 0.0, 0.0], diag(jxx, jrr, jrr)


def lamina(m, vertices):
    """Flat plate of uniform areal density, a convex polygon in 3-D (vertices in
    order). Fan triangulation; for a triangle of area A with vertices a, b, c:
        integral p p^T dA = A/12 (a a^T + b b^T + c c^T + s s^T),  s = a + b + c."""
    def sub(u, v):
        return [u[i] - v[i] for i in range(3)]

    def cross(u, v):
        return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]

    area = 0.0
    first = [0.0] * 3
    second = [[0.0] * 3 for _ in range(3)]
    a = vertices[0]
    for k in range(1, len(vertices) - 1):
        b, c = vertices[k], vertices[k + 1]
        n = cross(sub(b, a), sub(c, a))
        A = 0.5 * math.sqrt(sum(v * v for v in n))
        s = [a[i] + b[i] + c[i] for i in range(3)]
        area += A
        for i in range(3):
            first[i] += A * s[i] / 3
            for j in range(3):
                second[i][j] += A / 12 * (a[i] * a[j] + b[i] * b[j] + c[i] * c[j] + s[i] * s[j])
    rho = m / area
    cen = [first[i] / area for i in range(3)]
    jc = [[rho * second[i][j] - m * cen[i] * cen[j] for j in range(3)] for i in range(3)]
    return m, cen, jc


def mirror_y(vertices):
    return [[v[0], -v[1], v[2]] for v in vertices]


# ---------------------------------------------------------------------------
# Assembly.
def combine(components):
    """Mass, CM and inertia tensor about the CM of a list of (m, c, Jc)."""
    M = sum(m for m, _, _ in components)
    cm = [sum(m * c[i] for m, c, _ in components) / M for i in range(3)]
    J = [[0.0] * 3 for _ in range(3)]
    for m, c, jc in components:
        for i in range(3):
            for j in range(3):
                J[i][j] += jc[i][j] + m * c[i] * c[j]
    for i in range(3):
        for j in range(3):
            J[i][j] -= M * cm[i] * cm[j]
    tr = J[0][0] + J[1][1] + J[2][2]
    I = [[(tr if i == j else 0.0) - J[i][j] for j in range(3)] for i in range(3)]
    return M, cm, I, J


def moments(I):
    """(Ixx, Iyy, Izz, Ixy, Ixz, Iyz) with the products as integrals (+J)."""
    return I[0][0], I[1][1], I[2][2], -I[0][1], -I[0][2], -I[1][2]


# ---- winged body (constant) -----------------------------------------------
R_F = FUSELAGE_RADIUS_M
X_NOSE_BASE = -1.6     # estimate: nose cone 1.6 m long (Orbiter-like nose, ~25 % of the length)
X_FUSE_AFT = -6.2      # estimate: fuselage base; the body flap reaches the 6.5 m overall length
Z_WING = 0.25          # estimate: low wing, plane 0.25 m below the centreline (Orbiter-like)
Y_WING_ROOT = R_F      # exposed wing starts at the fuselage side
# Half-wing planform (double delta, 1/5.7 Orbiter-like; stations as fractions
# of the body length: strake start 0.36 L, break 0.59 L, trailing edge 0.89 L).
HALF_WING = [
    [-0.36 * WB_LENGTH_M, Y_WING_ROOT, Z_WING],          # strake leading edge at the root
    [-0.59 * WB_LENGTH_M, 0.75, Z_WING],                 # strake / wing leading-edge break
    [-0.59 * WB_LENGTH_M - (WB_HALF_SPAN_M - 0.75), WB_HALF_SPAN_M, Z_WING],  # tip LE (45 deg sweep)
    [-0.89 * WB_LENGTH_M, WB_HALF_SPAN_M, Z_WING],       # tip trailing edge
    [-0.89 * WB_LENGTH_M, Y_WING_ROOT, Z_WING],          # root trailing edge
]
Y_FIN = 0.40           # estimate: twin fins on the upper fuselage shoulders
FIN = [                # one fin in the x-z plane (vertical, not canted)
    [-4.9, Y_FIN, -0.40], [-5.7, Y_FIN, -1.30], [-6.1, Y_FIN, -1.30], [-6.2, Y_FIN, -0.40],
]
BODY_FLAP = [[-6.0, -0.40, 0.35], [-6.0, 0.40, 0.35], [-6.5, 0.40, 0.35], [-6.5, -0.40, 0.35]]

WINGED_BODY = [
    ("nose cone and forward fuselage (solid cone)", solid_cone_x(130.0, R_F, 0.0, X_NOSE_BASE)),
    ("nose cap thermal protection (point)", point(40.0, [-0.25, 0.0, 0.0])),
    ("fuselage skin, frames and TPS (shell)", thin_shell_x(540.0, R_F, X_NOSE_BASE, X_FUSE_AFT)),
    ("internal structure and equipment (solid cylinder)", solid_cylinder_x(150.0, 0.35, X_NOSE_BASE, X_FUSE_AFT)),
    ("starboard wing with elevon (plate)", lamina(200.0, HALF_WING)),
    ("port wing with elevon (plate)", lamina(200.0, mirror_y(HALF_WING))),
    ("starboard fin with rudder (plate)", lamina(45.0, FIN)),
    ("port fin with rudder (plate)", lamina(45.0, mirror_y(FIN))),
    ("body flap (plate)", lamina(40.0, BODY_FLAP)),
    # Avionics and batteries are placed (an estimate, as everything here) so that the
    # entry CG lies at ~0.646 L, 2.5 cm ahead of the aero moment reference point
    # (0.65 L, config/wbrv/aero): with the CG further forward the Shuttle-derived
    # tables cannot trim alpha 25-30 deg at Mach 2-5 within the body-flap and
    # elevon travel (found in the mission integration, sim/mission/mission_system.cpp).
    ("avionics bay (point)", point(80.0, [-4.2, 0.0, 0.0])),
    ("batteries and RCS (point)", point(120.0, [-5.3, 0.0, 0.10])),
    ("aft bulkhead and base heat shield (disk)", disk_x(100.0, R_F, X_FUSE_AFT)),
    ("control-surface actuators (point)", point(60.0, [-5.9, 0.0, 0.10])),
]

# ---- booster ------------------------------------------------------------------
X_IS_TOP, X_IS_AFT = X_WB_AFT, X_WB_AFT - 0.6        # interstage adapter 0.6 m
X_CASE_FWD, X_CASE_AFT = X_IS_AFT, -14.9               # motor case 7.8 m
X_GRAIN_FWD, X_GRAIN_AFT = -7.25, -14.85               # grain 7.6 m between the closures
R_GRAIN_OUT = 0.48                                     # 20 mm case wall + insulation
R_INSULATION = 0.49
R_THROAT = 0.10                                        # estimate (expansion ratio ~8)
R_EXIT = math.sqrt(NOZZLE_EXIT_AREA_M2 / math.pi)      # 0.2826 m from Ae
GRAIN_LENGTH = X_GRAIN_FWD - X_GRAIN_AFT

BOOSTER_FIN = [        # one of four cruciform fins, in the x-y plane (starboard)
    [-14.4, BOOSTER_RADIUS_M, 0.0], [-14.9, 1.3, 0.0], [-15.4, 1.3, 0.0], [-15.4, BOOSTER_RADIUS_M, 0.0],
]


def rotate_x(vertices, quarter_turns):
    """Rotates plate vertices about the x axis by multiples of 90 degrees."""
    out = []
    for x, y, z in vertices:
        for _ in range(quarter_turns):
            y, z = -z, y
        out.append([x, y, z])
    return out


BOOSTER_INERT_FIXED = [  # inert hardware that stays with the booster to burn-out
    ("interstage adapter (shell)", thin_shell_x(110.0, BOOSTER_RADIUS_M, X_IS_TOP, X_IS_AFT)),
    ("separation system and booster avionics (shell)", thin_shell_x(140.0, BOOSTER_RADIUS_M, X_IS_TOP, X_IS_AFT)),
    ("forward closure and igniter hardware (disk)", disk_x(90.0, BOOSTER_RADIUS_M, -7.2)),
    ("motor case, cylindrical (shell)", thin_shell_x(735.0, BOOSTER_RADIUS_M, X_CASE_FWD, X_CASE_AFT)),
    ("aft closure (disk)", disk_x(130.0, BOOSTER_RADIUS_M, X_CASE_AFT)),
    ("nozzle with flex seal and throat insert (conical shell)",
     frustum_shell_x(220.0, X_CASE_AFT, R_THROAT, X_BOOSTER_AFT, R_EXIT)),
    ("aft skirt (shell)", thin_shell_x(120.0, BOOSTER_RADIUS_M, -14.6, X_BOOSTER_AFT)),
    ("SITVC injectant system (shell)", thin_shell_x(250.0, BOOSTER_RADIUS_M, -13.8, -14.6)),
] + [
    (f"booster fin {k + 1} of 4 (plate)", lamina(40.0, rotate_x(BOOSTER_FIN, k))) for k in range(4)
]


def booster_variable(propellant_kg, consumable_kg):
    """Grain (burning from the port outward) and the consumable insulation."""
    out = []
    if propellant_kg > 0.0:
        # m_p = rho pi (R_o^2 - r_port^2) L  ->  port radius
        r_port_sq = R_GRAIN_OUT**2 - propellant_kg / (PROPELLANT_DENSITY * math.pi * GRAIN_LENGTH)
        if r_port_sq < 0.0:
            sys.exit(f"grain does not fit: {propellant_kg} kg needs a negative port radius")
        out.append(("propellant grain (tube)", hollow_cylinder_x(
            propellant_kg, R_GRAIN_OUT, math.sqrt(r_port_sq), X_GRAIN_FWD, X_GRAIN_AFT)))
    if consumable_kg > 0.0:
        out.append(("consumable insulation and liner (shell)",
                    thin_shell_x(consumable_kg, R_INSULATION, X_GRAIN_FWD, X_GRAIN_AFT)))
    return out


# ---------------------------------------------------------------------------
TABLE_STEP_S = 2.5          # [s] base spacing of the stack table
MAX_CG_ERROR_M = 0.002      # [m] linear-interpolation error allowed in x_cg (2 mm)
MAX_INERTIA_ERROR = 5e-4    # [-] relative error allowed in Ixx, Iyy, Izz (0.05 %)


def self_test():
    """Primitive formulas against independent textbook results."""
    # Thin rectangular plate a x b in the x-y plane: Izz = m (a^2 + b^2) / 12.
    m, c, jc = lamina(12.0, [[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0]])
    _, _, I, _ = combine([(m, c, jc)])
    assert abs(I[2][2] - 12.0 * (4 + 1) / 12) < 1e-12 and abs(I[0][0] - 12.0 / 12) < 1e-12
    # Right triangle legs a (x), b (y) about its centroid: Ixy = -m a b / 36 (integral x y dm = -mab/36).
    m, c, jc = lamina(36.0, [[0, 0, 0], [3, 0, 0], [0, 2, 0]])
    assert abs(jc[0][1] - (-36.0 * 3 * 2 / 36)) < 1e-12
    # A frustum with r0 = r1 is a cylindrical shell.
    a = frustum_shell_x(5.0, 0.0, 0.3, -2.0, 0.3)
    b = thin_shell_x(5.0, 0.3, 0.0, -2.0)
    assert all(abs(a[2][i][i] - b[2][i][i]) < 1e-12 for i in range(3))
    # A frustum down to r1 = 0 is a cone surface: centroid 1/3 of the height from the base.
    a = frustum_shell_x(1.0, 0.0, 0.0, -3.0, 1.0)
    assert abs(a[1][0] - (-2.0)) < 1e-12
    # Solid cylinder Iyy about its centre = m (3 r^2 + L^2) / 12.
    _, _, I, _ = combine([solid_cylinder_x(2.0, 0.5, 0.0, -4.0)])
    assert abs(I[1][1] - 2.0 * (3 * 0.25 + 16) / 12) < 1e-12


def principal_check(I, label):
    """Positive definite and triangle inequality, by the characteristic polynomial."""
    # Eigenvalues of the symmetric 3x3 (trigonometric method).
    p1 = I[0][1] ** 2 + I[0][2] ** 2 + I[1][2] ** 2
    q = (I[0][0] + I[1][1] + I[2][2]) / 3
    p2 = sum((I[i][i] - q) ** 2 for i in range(3)) + 2 * p1
    p = math.sqrt(p2 / 6)
    B = [[(I[i][j] - (q if i == j else 0.0)) / p for j in range(3)] for i in range(3)]
    det_b = (B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1])
             - B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0])
             + B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0]))
    phi = math.acos(max(-1.0, min(1.0, det_b / 2))) / 3
    e1 = q + 2 * p * math.cos(phi)
    e3 = q + 2 * p * math.cos(phi + 2 * math.pi / 3)
    e2 = 3 * q - e1 - e3
    if not (e3 > 0 and e1 <= e2 + e3):
        sys.exit(f"{label}: principal moments {e1}, {e2}, {e3} are not physical")
    return sorted([e1, e2, e3])


def read_motor(path):
    rows, columns = [], None
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            fields = line.split(",")
            if columns is None:
                columns = fields
                continue
            rows.append(dict(zip(columns, map(float, fields))))
    return rows


def fmt_row(t, M, cm, I):
    def f(value, decimals):
        text = f"{value:.{decimals}f}"
        return text[1:] if text.startswith("-") and float(text) == 0.0 else text  # no "-0.000"

    ixx, iyy, izz, ixy, ixz, iyz = moments(I)
    return ",".join([f(t, 2), f(M, 6), f(cm[0], 6), f(cm[1], 6), f(cm[2], 6)]
                    + [f(v, 3) for v in (ixx, iyy, izz, ixy, ixz, iyz)])


COLUMNS = "time_s,mass_kg,x_cg_m,y_cg_m,z_cg_m,Ixx_kg_m2,Iyy_kg_m2,Izz_kg_m2,Ixy_kg_m2,Ixz_kg_m2,Iyz_kg_m2"
CONVENTION = ("# axes: body x forward, y starboard, z down; origin at the winged body's nose tip (x_cg < 0 behind it);"
              " inertia about the CM; products Ixy = integral x y dm (DAVE-ML sign: tensor holds -Ixy)")


def main():
    self_test()
    wb_mass = sum(m for _, (m, _, _) in WINGED_BODY)
    if abs(wb_mass - WB_MASS_KG) > 1e-9:
        sys.exit(f"winged body components sum to {wb_mass} kg, not {WB_MASS_KG}")
    motor = read_motor(MOTOR_TABLE)
    m_c0 = motor[0]["consumable_mass_kg"]
    inert_fixed = sum(m for _, (m, _, _) in BOOSTER_INERT_FIXED)
    if abs(inert_fixed + m_c0 - BOOSTER_INERT_KG) > 1e-9:
        sys.exit(f"booster inert {inert_fixed} + consumables {m_c0} kg != {BOOSTER_INERT_KG} kg")

    # Winged body alone.
    M, cm, I, _ = combine([c for _, c in WINGED_BODY])
    principal_check(I, "winged body")
    wb_line = fmt_row(0.0, M, cm, I)
    wb_summary = (M, cm, I)

    # Stack at every motor breakpoint (fine grid, for the interpolation check)
    # and at the tabulated times.
    def stack_at(row):
        comps = ([c for _, c in WINGED_BODY] + [c for _, c in BOOSTER_INERT_FIXED]
                 + [c for _, c in booster_variable(row["propellant_mass_kg"], row["consumable_mass_kg"])])
        return combine(comps)

    # The exact build-up on the 0.5 s motor grid; the table keeps every
    # TABLE_STEP_S and, where linear interpolation between kept rows misses the
    # build-up by more than MAX_CG_ERROR_M or MAX_INERTIA_ERROR (the burn-out
    # tail-off, where the mass flow falls fast), the worst motor row is added
    # until none does.
    exact = [(row["burn_time_s"],) + stack_at(row)[:3] for row in motor]
    step = round(TABLE_STEP_S / (exact[1][0] - exact[0][0]))
    kept = sorted(set(range(0, len(exact), step)) | {len(exact) - 1})

    def interpolation_errors(kept):
        """(max |dx_cg|, max |dI/I| over diagonal terms, index of the worst row)."""
        worst, worst_score, max_dx, max_di = None, 0.0, 0.0, 0.0
        for a, b in zip(kept[:-1], kept[1:]):
            for i in range(a + 1, b):
                w = (exact[i][0] - exact[a][0]) / (exact[b][0] - exact[a][0])
                dx = abs((1 - w) * exact[a][2][0] + w * exact[b][2][0] - exact[i][2][0])
                di = max(abs(((1 - w) * exact[a][3][k][k] + w * exact[b][3][k][k]) / exact[i][3][k][k] - 1)
                         for k in range(3))
                max_dx, max_di = max(max_dx, dx), max(max_di, di)
                score = max(dx / MAX_CG_ERROR_M, di / MAX_INERTIA_ERROR)
                if score > 1.0 and score > worst_score:
                    worst, worst_score = i, score
        return max_dx, max_di, worst

    while True:
        max_dx, max_di, worst = interpolation_errors(kept)
        if worst is None:
            break
        kept = sorted(set(kept) | {worst})
    table_times = [exact[i][0] for i in kept]
    # Mass between rows: linear in the table, the motor's integral in the state.
    max_dm = max(abs((1 - (exact[i][0] - exact[a][0]) / (exact[b][0] - exact[a][0])) * exact[a][1]
                     + (exact[i][0] - exact[a][0]) / (exact[b][0] - exact[a][0]) * exact[b][1] - exact[i][1])
                 for a, b in zip(kept[:-1], kept[1:]) for i in range(a, b + 1))
    stack_rows = []
    for i in kept:
        t, M, cm, I = exact[i]
        principal_check(I, f"stack at t = {t} s")
        stack_rows.append((t, M, cm, I))

    first, last = stack_rows[0], stack_rows[-1]
    lines = [
        "# WBRV stack (winged body on the HS9-class booster) mass properties against burn time (ESTIMATES, not ISRO data)",
        "# derived by config/wbrv/mass/derive_mass.py from config/wbrv/booster/hs9_motor.csv"
        " (itself from ../shared/vehicle-data/booster/hs9_representative_synthetic_thrust_time.csv); see README.md",
        CONVENTION,
        "# units: time_s [s] since ignition (= lift-off); mass_kg [kg]; *_cg_m [m]; I* [kg m^2]",
        "# build-up: winged body 1750 kg (constant) + booster inert 1955 kg + consumables (45 kg at ignition)"
        " + propellant 9000 kg as a tube grain burning from the port outward (masses from hs9_motor.csv)",
        f"# lift-off: m = {first[1]:.1f} kg, x_cg = {first[2][0]:.3f} m; burn-out: m = {last[1]:.1f} kg,"
        f" x_cg = {last[2][0]:.3f} m",
        f"# rows every {TABLE_STEP_S} s plus motor breakpoints added in the tail-off until linear interpolation"
        f" of these {len(table_times)} rows matches the build-up on the 0.5 s motor grid to"
        f" |dx_cg| <= {max_dx * 1000:.2f} mm, |dI/I| <= {max_di * 100:.3f} % (diagonal terms),"
        f" |dm| <= {max_dm:.2f} kg (rows equal the motor table's masses exactly)",
        COLUMNS,
    ] + [fmt_row(*r) for r in stack_rows]
    STACK_OUT.write_text("\n".join(lines) + "\n", encoding="utf-8")

    M, cm, I = wb_summary
    lines = [
        "# WBRV winged body alone (after separation) mass properties, constant (ESTIMATES, not ISRO data)",
        "# derived by config/wbrv/mass/derive_mass.py (component build-up); see README.md",
        CONVENTION,
        "# units: time_s [s] (one row: constant in time); mass_kg [kg]; *_cg_m [m]; I* [kg m^2]",
        f"# x_cg = {cm[0]:.3f} m = {-cm[0] / WB_LENGTH_M * 100:.1f} % of the 6.5 m length from the nose",
        COLUMNS,
        wb_line,
    ]
    WINGED_OUT.write_text("\n".join(lines) + "\n", encoding="utf-8")

    print(f"wrote {STACK_OUT} ({len(stack_rows)} rows) and {WINGED_OUT}")
    print(f"winged body: x_cg {cm[0]:.4f} z_cg {cm[2]:.4f}  moments {[round(v, 1) for v in moments(I)]}")
    print(f"stack lift-off {fmt_row(*first)}")
    print(f"stack burn-out {fmt_row(*last)}")
    print(f"interpolation: dx_cg {max_dx * 1000:.3f} mm, dI/I {max_di * 100:.4f} %, dm {max_dm:.3f} kg")
    if "--components" in sys.argv:
        for name, (m, c, jc) in WINGED_BODY + BOOSTER_INERT_FIXED + booster_variable(9000.0, m_c0):
            print(f"  {name:60s} m={m:8.1f}  c=({c[0]:7.3f},{c[1]:6.3f},{c[2]:6.3f})")


if __name__ == "__main__":
    main()
