#!/usr/bin/python3
"""Derives NESC check case 17 (two-stage rocket to orbit) for rlvsim.

Reads, from the NESC data in ../shared/validation/nesc (or the folder given as
the first argument):
  All_models/two-stage_package/twostage_aero.dml     aero tables
  All_models/two-stage_package/twostage_prop.dml     thrust, Isp, g0
  All_models/two-stage_package/twostage_inertia.dml  mass, CG, inertia, MRC
  All_models/two-stage_package/README.html           the 96.79 s coast
  initial_conditions_csv/Initial_Conditions_sheet_Atmos.csv  column "17"
and writes, beside this script, the coefficient tables (CL_alpha.csv,
CD_total_alpha.csv, CY_beta.csv, Cm_alpha.csv, Cn_beta.csv), the two stages'
mass properties (stage1_mass_properties.csv, stage2_mass_properties.csv) and
the config ../atmos_17.json. Standard library only; SI units and radians out.

Usage: /usr/bin/python3 derive_atmos_17.py [NESC_DIR]
"""

import csv
import json
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
NESC = sys.argv[1] if len(sys.argv) > 1 else os.path.normpath(
    os.path.join(HERE, "..", "..", "..", "..", "shared", "validation", "nesc"))
PKG = os.path.join(NESC, "All_models", "two-stage_package")
NS = {"d": "http://daveml.org/2010/DAVEML"}

FT = 0.3048  # m, exact
DEG = math.pi / 180.0


def dml(name):
    return ET.parse(os.path.join(PKG, name)).getroot()


def numbers(text):
    return [float(x) for x in re.split(r"[,\s]+", re.sub(r"<!--.*?-->", "", text, flags=re.S).strip()) if x]


def constant(root, var_id):
    for v in root.iterfind("d:variableDef", NS):
        if v.get("varID") == var_id:
            return float(v.get("initialValue"))
    raise KeyError(var_id)


def fmt(x):
    return repr(float(x))


# ---- aero: twostage_aero.dml ------------------------------------------------
aero = dml("twostage_aero.dml")
breakpoints = {b.get("bpID"): numbers(b.find("d:bpVals", NS).text) for b in aero.iterfind("d:breakpointDef", NS)}
# DML independent variable -> rlvsim axis name (radians).
AXIS = {"alpha": "alpha_rad", "beta": "beta_rad", "alphaT": "total_alpha_rad"}
# DML dependent variable -> rlvsim coefficient.
COEFF = {"totalCoefficientOfLift": "CL", "totalCoefficientOfDrag": "CD",
         "aeroBodyForceCoefficient_Y": "CY", "aeroBodyMomentCoefficient_Pitch": "Cm",
         "aeroBodyMomentCoefficient_Yaw": "Cn"}
tables = {}
for f in aero.iterfind("d:function", NS):
    ind = f.find("d:independentVarRef", NS)
    dep = f.find("d:dependentVarRef", NS).get("varID")
    gt = f.find("d:functionDefn/d:griddedTableDef", NS)
    bp = gt.find("d:breakpointRefs/d:bpRef", NS).get("bpID")
    values = numbers(gt.find("d:dataTable", NS).text)
    if ind.get("extrapolate") != "neither":
        raise SystemExit(f"{f.get('name')}: extrapolate={ind.get('extrapolate')} (expected neither = clamp)")
    x_deg = breakpoints[bp]
    assert len(x_deg) == len(values), f.get("name")
    name = COEFF[dep]
    axis = AXIS[ind.get("varID")]
    fname = f"{name}_{axis[:-4]}.csv"
    with open(os.path.join(HERE, fname), "w", newline="") as out:
        out.write(f"# NESC check case 17 aero: {name} against {axis[:-4].replace('_', ' ')}, from "
                  f"twostage_aero.dml (Rev A, 2014-03-27) function {f.get('name')}, gtID "
                  f"{gt.get('gtID')}, breakpoints {bp} (deg, converted to rad); extrapolate=\"neither\" "
                  f"(config edge: clamp). Derived by derive_atmos_17.py; see README.md\n")
        out.write(f"{axis},{name}\n")
        for x, y in zip(x_deg, values):
            out.write(f"{fmt(x * DEG)},{fmt(y)}\n")
    tables[name] = "atmos_17/" + fname
cbar = constant(aero, "cbar")
bspan = constant(aero, "bspan")
sref = constant(aero, "sref")
# Rolling moment: initialValue 0 ("hardwired to 0"): no table, rlvsim's default 0.
assert constant(aero, "aeroBodyMomentCoefficient_Roll") == 0.0

# ---- propulsion: twostage_prop.dml ------------------------------------------
prop = dml("twostage_prop.dml")
thrust = [constant(prop, "stg1maxThrust"), constant(prop, "stg2maxThrust")]
isp = [constant(prop, "stg1isp"), constant(prop, "stg2isp")]
# g0 of massDot = thrust / (isp * 9.8066): the <cn> of the MathML divide.
mdot_def = [v for v in prop.iterfind("d:variableDef", NS) if v.get("varID") == "mdot"][0]
cns = [float(c.text) for c in mdot_def.iter("{http://www.w3.org/1998/Math/MathML}cn")]
g0 = [c for c in cns if c > 1.0][0]

# ---- mass properties: twostage_inertia.dml -----------------------------------
inertia = dml("twostage_inertia.dml")
c = lambda k: constant(inertia, k)
# (ignition, burnout) rows of each configuration: stage 1 = full two-stage stack,
# stage 2 = the second stage alone after staging. XCG is "+aft from the nose";
# rlvsim's body x is forward from the nose, so x_cg_m = -XCG. Izz = Iyy (XIZZ),
# products 0.
configs = [
    ("stage1", [("stg1igniteMass", "vrsStg1igniteXCG", "stg1igniteIxx", "stg1igniteIyy"),
                ("stg1burnoutMass", "vrsStg1burnoutXCG", "stg1burnoutIxx", "stg1burnoutIyy")], "fullVehXref"),
    ("stage2", [("stg2igniteMass", "vrsStg2igniteXCG", "stg2igniteIxx", "stg2igniteIyy"),
                ("stg2burnoutMass", "vrsStg2burnoutXCG", "stg2burnoutIxx", "stg2burnoutIyy")], "stg2Xref"),
]
mrc = []
for k, (name, rows, xref) in enumerate(configs):
    propellant = c(rows[0][0]) - c(rows[1][0])
    burn_time = propellant / (thrust[k] / (isp[k] * g0))
    fname = f"{name}_mass_properties.csv"
    with open(os.path.join(HERE, fname), "w", newline="") as out:
        out.write(f"# NESC check case 17 mass properties, {name} at the bottom "
                  f"({'two-stage stack' if k == 0 else 'second stage alone'}), from twostage_inertia.dml "
                  f"(initial version, 2012-08-09) variableDefs {', '.join(r for row in rows for r in row)}\n")
        out.write("# linear in the fuel fraction there = linear in the mass here (key mass); body x forward "
                  "from the nose (x_cg_m = -XCG, XCG +aft); Izz = Iyy (XIZZ); products 0\n")
        out.write(f"# time_s: time since this stage's ignition at mdot = T/(Isp g0) = {fmt(thrust[k])}/"
                  f"({fmt(isp[k])} * {fmt(g0)}) (twostage_prop.dml); burn time {burn_time:.6f} s\n")
        out.write("time_s,mass_kg,x_cg_m,y_cg_m,z_cg_m,Ixx_kg_m2,Iyy_kg_m2,Izz_kg_m2,Ixy_kg_m2,Ixz_kg_m2,Iyz_kg_m2\n")
        for j, (m, x, ixx, iyy) in enumerate(rows):
            out.write(",".join(fmt(v) for v in (
                0.0 if j == 0 else burn_time, c(m), -c(x), 0.0, 0.0, c(ixx), c(iyy), c(iyy), 0.0, 0.0, 0.0)) + "\n")
    mrc.append(-c(xref))

# ---- the coast: README.html ---------------------------------------------------
readme = open(os.path.join(PKG, "README.html"), encoding="utf-8").read()
m = re.search(r"allowed to coast for\s+([0-9.]+)\s+seconds", readme)
coast_s = float(m.group(1))
# The reference tools sim_04 and sim_05 have no atmosphere above the lower US 1976
# (their rows at t = 88, 144, 200 s show zero density and speed of sound); the
# README's "Atmosphere model" section names the altitude: "above 86 km".
m = re.search(r"atmospheric data above\s+([0-9.]+)\s*km", readme)
vacuum_above_m = float(m.group(1)) * 1000.0

# ---- initial conditions: spreadsheet column "17" -----------------------------
with open(os.path.join(NESC, "initial_conditions_csv", "Initial_Conditions_sheet_Atmos.csv"), newline="") as f:
    rows = list(csv.reader(f))
col = rows[0].index("17")
ic = {}
section = ""
for r in rows:
    if r[0]:
        section = r[0]
    if len(r) > col and r[1].strip():
        ic[(section, r[1].strip())] = r[col]
geo = "ECEF Geodetic coordinates"
sec = [k for k in ic if k[0].startswith("ECEF Geodetic")][0][0]
lat = float(ic[(sec, "Latitude")]) * DEG
lon = float(ic[(sec, "Longitude")]) * DEG
alt = float(ic[(sec, "Altitude MSL")]) * FT
v_ned = [float(ic[(sec, k)]) * FT for k in ("Vnorth", "Veast", "Vdown")]
euler = [float(ic[(sec, k)]) * DEG for k in ("Euler roll angle", "Euler pitch angle", "Euler yaw angle")]
rates_sec = [k for k in ic if k[0].startswith("Rates w.r.t. local")][0][0]
omega_ecef = [float(ic[(rates_sec, k)]) * DEG for k in ("Roll rate", "Pitch rate", "Yaw rate")]
duration = float([v for (s_, k), v in ic.items() if k == "Duration"][0])

config = {
    "name": "NESC case 17: two-stage rocket to orbit",
    "description": "Atmos_17: unguided two-stage rocket launched eastward from the equator at 55.22 deg pitch; "
                   "stage 1 burns to depletion, coasts 96.79 s, is dropped; stage 2 burns to depletion",
    "provenance": "NASA/TM-2015-218675 (NESC 6-DOF check cases); vehicle from All_models/two-stage_package "
                  "(twostage_aero.dml, twostage_prop.dml, twostage_inertia.dml, README.html), initial conditions "
                  "from initial_conditions_csv (column 17), constants as the tools used them "
                  "(../shared/validation/nesc/README.md); written by validation/nesc/atmos_17/derive_atmos_17.py, "
                  "see validation/nesc/atmos_17/README.md",
    "earth": {"equatorial_radius_m": 6378137.0, "inverse_flattening": 298.257223563,
              "rotation_rate_rad_s": 7.292115e-05, "mu_m3_s2": 398600441800000.0, "j2": 0.00108262982},
    "gravity": {"model": "j2"},
    "atmosphere": {"model": "us1976", "vacuum_above_m": vacuum_above_m},
    "wind": {"model": "none"},
    "vehicle": {
        "aero": {
            "model": "tabulated",
            "provenance": "twostage_aero.dml: sref, bspan, cbar and the function tables",
            "reference_area_m2": sref, "reference_span_m": bspan, "reference_chord_m": cbar,
            "edge": "clamp",
            "tables": tables,
        },
        "staged_propulsion": {
            "provenance": "twostage_prop.dml (thrust, Isp, 9.8066 in massDot), twostage_inertia.dml "
                          "(mass properties, MRC), README.html (coast 96.79 s)",
            "isp_reference_gravity_m_s2": g0,
            "inertia_rate_moment_factor": 0.5,
            "stages": [
                {"name": "stage1", "thrust_N": thrust[0], "isp_s": isp[0], "ignition_delay_s": 0.0,
                 "mrc_body_m": [mrc[0], 0.0, 0.0],
                 "mass_properties": {"file": "atmos_17/stage1_mass_properties.csv", "key": "mass"}},
                {"name": "stage2", "thrust_N": thrust[1], "isp_s": isp[1], "ignition_delay_s": coast_s,
                 "mrc_body_m": [mrc[1], 0.0, 0.0],
                 "mass_properties": {"file": "atmos_17/stage2_mass_properties.csv", "key": "mass"}},
            ],
        },
    },
    "initial": {"latitude_rad": lat, "longitude_rad": lon, "altitude_m": alt, "velocity_ned_m_s": v_ned,
                "euler_ned_rad": euler, "omega_body_rad_s": omega_ecef, "omega_relative_to": "ecef"},
    "solver": {"integrator": "bdf", "rtol": 1e-10},
    "output": {"interval_s": 0.1},
    "stop": {"time_s": duration},
}
with open(os.path.join(HERE, "..", "atmos_17.json"), "w") as out:
    json.dump(config, out, indent=2)
    out.write("\n")
print("wrote", ", ".join(sorted(tables.values())), "atmos_17/stage1_mass_properties.csv,",
      "atmos_17/stage2_mass_properties.csv and validation/nesc/atmos_17.json")
