#ifndef RAILVBI_IO_CROSSING_CSV_H_
#define RAILVBI_IO_CROSSING_CSV_H_

#include <map>
#include <string>

#include "railvbi/simulate/crossing.h"

namespace railvbi {

// The measurements' columns under their contract names (t_s, x_front_m, v_mps, a_mps2,
// yc_dd_mps2, theta_dd_radps2, wheel_f_dd_mps2, wheel_r_dd_mps2, stroke_f_m, stroke_r_m), each
// mapped to the name a file uses for it ("" = look for the contract's own stem).
std::map<std::string, std::string> ContractColumnNames();

// Reads a measurements file (docs/file-formats.md, docs/measured-data.md) into a Crossing, in SI.
// Each channel is the column `names` maps it to, or else the one whose name is the contract
// name's stem (yc_dd, theta_dd, t, x_front, v, a, ...) followed by a unit suffix; the suffix
// gives the unit, converted on reading: accelerations _mps2, _mmps2, _g (9.80665 m/s^2);
// pitch accelerations _radps2, _mradps2, _degps2; time _s, _ms; positions and strokes _m, _mm,
// _km; speed _mps, _kmh. Required: t (increasing), yc_dd, theta_dd, and x_front or v. What is
// missing is derived: x_front_m by integrating v_mps from `start_x_m`, v_mps by differentiating
// x_front_m, a_mps2 by differentiating v_mps (see speed_window_s below). The axle-box and stroke channels are read when all
// four are present. With `gaps_allowed`, any field but the time stamp may be NaN (written "nan"
// or left empty): the car-body channels keep it (a lost sample), every other channel is
// bridged by linear interpolation in time before anything is derived from it. Throws
// InputError naming the file for anything missing or inconsistent: an unknown unit suffix, two
// columns for one channel, a mapped name that is not in the file, NaN where not allowed.
// With `speed_window_s` > 0 a file that gives x_front but not v (an odometer) has its speed,
// its acceleration when not given, and its position from local quadratic least-squares fits of
// the position over that window of time (FitLocalQuadratics; a coarse odometer's steps
// smoothed); 0: central differences of the raw positions.
Crossing ReadCrossingCsv(const std::string& path, double start_x_m = 0.0,
                         const std::map<std::string, std::string>& names = {},
                         bool gaps_allowed = false, double speed_window_s = 0.0);

}  // namespace railvbi

#endif  // RAILVBI_IO_CROSSING_CSV_H_
