#ifndef RAILVBI_TRACK_TRACK_SPECTRUM_H_
#define RAILVBI_TRACK_TRACK_SPECTRUM_H_

#include <string>

namespace railvbi {

// The one-sided vertical track irregularity spectra of MODEL.md 11. Config names in
// parentheses.
enum class TrackSpectrumKind {
  kChineseHsr,  // (chinese_hsr) Chinese ballastless high-speed track, TB/T 3352-2014
  kGermanLow,   // (german_low) German high-speed spectrum, low disturbance
  kGermanHigh,  // (german_high) German high-speed spectrum, high disturbance
  kFra1,        // (fra_1) US FRA class 1 ... class 6
  kFra2,
  kFra3,
  kFra4,
  kFra5,
  kFra6,
};

// The kind named `name` (one of chinese_hsr, german_low, german_high, fra_1 .. fra_6).
// Throws InputError listing the valid names when `name` is none of them.
TrackSpectrumKind ParseTrackSpectrumKind(const std::string& name);

// The config name of `kind`; ParseTrackSpectrumKind(TrackSpectrumName(k)) == k.
const char* TrackSpectrumName(TrackSpectrumKind kind);

// "chinese_hsr | german_low | ... | fra_6", for messages.
std::string ValidTrackSpectrumNames();

// The German high-speed spectrum's constants, S(Omega) = Av Oc^2 / ((Omega^2 + Or^2)(Omega^2 +
// Oc^2)) in m^2/(rad/m): its two corner wavenumbers and the level of `kind` (german_low or
// german_high; CHECKs that it is one of them).
struct GermanSpectrumConstants {
  double Or_radpm = 0.0, Oc_radpm = 0.0, Av_m2radpm = 0.0;
};
GermanSpectrumConstants GermanSpectrum(TrackSpectrumKind kind);

struct WavelengthBand {
  double min_wavelength_m = 0.0;
  double max_wavelength_m = 0.0;
};

// The wavelength range over which `kind` is defined by its source, used as the default band
// of a spectrum profile:
//   chinese_hsr    2-200 m   (TB/T 3352-2014: 0.005-0.5 cycles/m)
//   german_*       1-300 m   (no range travels with the formula; 1 m is the usual short end
//                             in vehicle-dynamics practice and 300 m is close to the
//                             formula's long-wave corner 2 pi / Or = 305 m, beyond which it is
//                             flat and no longer describes measured track)
//   fra_1 .. 6     1.5-300 m (FRA)
WavelengthBand ValidWavelengthBand(TrackSpectrumKind kind);

// The one-sided PSD S_f(f) of the vertical irregularity in m^2/(cycle/m) at spatial frequency
// f_cpm > 0 (cycles/m), so that the variance of the band [f1, f2] is the integral of S_f df.
// The sources' own units are converted here:
//   chinese_hsr: S(f) = A / f^n in mm^2/(1/m), f in cycles/m: S_f = 1e-6 S(f).
//   german_*, fra_*: S(Omega) in m^2/(rad/m), Omega = 2 pi f in rad/m: S_f = 2 pi S(2 pi f)
//   (FRA Av is given in cm^2 rad/m: x 1e-4 for m^2 rad/m).
// The formulas are evaluated as written outside ValidWavelengthBand() too (the Chinese end
// segments extended), so a band beyond the valid range is an extrapolation.
double PsdPerCyclePerMetre(TrackSpectrumKind kind, double f_cpm);

// The variance (m^2) of the irregularity within the wavelength band
// [min_wavelength_m, max_wavelength_m], i.e. the integral of S_f over
// [1 / max_wavelength_m, 1 / min_wavelength_m]. Computed in closed form: every spectrum is a
// power law per segment (Chinese) or a rational function of Omega (German, FRA) whose
// antiderivative is elementary (see track_spectrum.cc). Requires
// 0 < min_wavelength_m <= max_wavelength_m.
double BandVariance(TrackSpectrumKind kind, double min_wavelength_m, double max_wavelength_m);

}  // namespace railvbi

#endif  // RAILVBI_TRACK_TRACK_SPECTRUM_H_
