#ifndef RAILVBI_EVALUATE_COMPARISON_FIGURES_H_
#define RAILVBI_EVALUATE_COMPARISON_FIGURES_H_

#include <vector>

#include "railvbi/evaluate/plot.h"
#include "railvbi/evaluate/profile_metrics.h"
#include "railvbi/simulate/crossing.h"

namespace railvbi {

// The figures that say how good the estimates are (in mm and m), each method drawn in its own
// MethodStyle, labelled by its display name.

// The truth and the estimates over x, the evaluated range shaded.
Figure ProfileComparisonFigure(const ProfileSeries& truth,
                               const std::vector<NamedProfile>& estimates, double x0_m,
                               double x1_m);

// The errors (estimate - truth) over x, the evaluated range shaded. A first panel has every
// method. A second one zooms in on the accurate methods, when there are any: sorted by max
// |error| over the evaluated range, those below the widest step (by ratio) between neighbours,
// if their largest is at most a third of the largest of all (the baselines' millimetres beside
// the calibrator's hundredths). Its y window is symmetric about 0 and fitted to their errors
// over the evaluated range, its x window the first panel's. With it, a third panel: the most
// accurate estimate that has stds (R_std_m), its error less its line over the range with its 95%
// interval, and how often that holds it. Signed errors in mm on linear axes
// are what a track engineer holds against tolerances in mm and reads offsets and trends from;
// a log |error| panel would show every method on one scale, but it dips to zero at each sign
// change and hides the sign.
Figure ProfileErrorFigure(const ProfileSeries& truth, const std::vector<NamedProfile>& estimates,
                          double x0_m, double x1_m);

// The PSDs over the evaluated range against wavelength on a log axis, long wavelengths on the
// left (so that a spectrum falls to the right, as it does over frequency), from
// shortest_wavelength_m / 2 to 1.5 x D2's 70 m, with the EN 13848 D1 (3-25 m) and D2
// (25-70 m) bands shaded in two tints. Welch with two half-overlapping segments of 2/3 of the
// range: a bridge's range is short (48 m on the default job), and this resolves wavelengths up
// to 2/3 of it (32 m: all of D1, the start of D2) where the default eight segments would stop
// at 2/9 of it (11 m); the truth goes through the same window as the estimates, so its PSD
// is compared like with like. The y window covers the truth's PSD at wavelengths from
// shortest_wavelength_m (the band-limit of the track spectra) up, a decade below and half a
// decade above: neither a baseline's drift nor the truth's roll-off below the band-limit
// stretches it.
Figure ProfilePsdFigure(const ProfileSeries& truth, const std::vector<NamedProfile>& estimates,
                        double x0_m, double x1_m, double grid_spacing_m,
                        double shortest_wavelength_m);

// The measured car-body accelerations over time.
Figure MeasurementsFigure(const Crossing& measured);

}  // namespace railvbi

#endif  // RAILVBI_EVALUATE_COMPARISON_FIGURES_H_
