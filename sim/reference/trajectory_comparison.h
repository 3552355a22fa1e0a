#pragma once
// Compares a run (typically the 6-DOF WBRV mission) with a reference
// trajectory of the same mission (typically the point-mass, 3-DOF one), both
// rlvsim trajectory files (io/hdf5_writer.h). The result and its text,
// Markdown and JSON forms are in io/comparison_report.h.
//
// Signals: required in both files, /trajectory/time [s], altitude [m],
// velocity_ned [m/s, 3 columns, Earth-relative; speed = its norm],
// flight_path_angle [rad] and downrange [m], and the /events table. mach [-],
// crossrange [m] and dynamic_pressure [Pa] are compared when both files have
// them. Nothing else is read, so a 3-DOF file without omega_body or
// deflection_* compares. A missing or misshapen required signal throws
// ComparisonInputError naming the role ("run" or "reference"), the file and
// the signal.
//
// Phases: each file's flight splits at its first "apogee" event (the whole
// file is ascent when it has none); RUN's descent splits again at its first
// "aero_handover" event (q rises through 2 kPa, sim/mission/mission_phases.h).
//  - Ascent (rows with t <= apogee): aligned by time. The reference's ascent
//    rows are interpolated linearly at RUN's output times, so only times up to
//    the earlier of the two apogees are compared: an ascent point is never
//    matched with the other file's descent.
//  - Exo-atmospheric descent (RUN's rows from apogee to aero handover):
//    aligned by time since apogee. In this near-vacuum arc neither altitude
//    nor energy can order the points: both are stationary at apogee, and drag
//    changes the specific energy by only ~30 m/s there (measured on the WBRV
//    runs), so an energy difference of a few hundred metres between two runs
//    would shift the matched points by 20 s. The arc is set by the apogee
//    state, which time since apogee compares like with like.
//  - Aerodynamic descent (RUN's rows after aero handover; after apogee if RUN
//    has no such event): aligned by specific energy E = h + |v_ned|^2 / (2 g0)
//    [m], g0 = 9.80665 m/s^2. Altitude cannot serve: the WBRV glide's phugoid
//    climbs back 7 km (the mission records a second "apogee" there). Without
//    thrust, drag makes E decrease monotonically (measured on the typical-wind
//    and calm runs: it never increases after apogee), at ~500-800 m/s once q
//    exceeds 2 kPa, so E is a well-conditioned abscissa. Against a gust
//    raising E, the reference's descent is reduced to its strictly decreasing
//    envelope: a row is kept only if its E is below that of every row kept
//    before it (rows dropped are counted). The reference's signals, and its
//    time, are interpolated linearly in E at each RUN row whose E lies inside
//    the envelope's range.
//    At equal E, a RUN that is dh higher is slower by d(v^2)/2 = -g0 dh: the
//    altitude and speed deviations are two views of one energy split.
//  - Both descent phases also report "time": RUN's time minus the matched
//    reference time (in the exo-atmospheric arc that is the apogee time
//    difference).
//  - The flight-path angle is compared only where both speeds are at least
//    1 m/s: on the pad and at lift-off the direction of v_ned is undefined
//    (the files hold 4 to 53 deg there). Each deviation counts its points.
//  - Event times: the first occurrence of each event name present in both
//    files, skipping the actuator limit events ("actuator_*": many, counted);
//    names present in only one file are listed.
//  - Final point: the last row of each file (touch down): time, downrange and
//    altitude.
//
// Limits: linear interpolation, so the deviations carry an interpolation
// error of order (grid step)^2 * |second derivative| / 8 of the reference
// (about 0.1 s output here); no extrapolation beyond the reference's span.

#include <stdexcept>

#include "io/comparison_report.h"
#include "io/hdf5_reader.h"

namespace rlvsim {

/// Bad input to the comparison: a missing signal, a wrong shape, too few rows.
class ComparisonInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// [m/s^2] standard gravity g0, for the specific energy of the descent alignment.
inline constexpr double kComparisonStandardGravity = 9.80665;

/// Compares run with reference (see the header comment). Deviations are RUN
/// minus REFERENCE. Throws ComparisonInputError on bad input.
TrajectoryComparison compare_trajectories(const TrajectoryReader& run, const TrajectoryReader& reference);

}  // namespace rlvsim
