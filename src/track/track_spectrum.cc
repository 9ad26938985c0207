#include "railvbi/track/track_spectrum.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "railvbi/core/constants.h"
#include "railvbi/core/input_error.h"

namespace railvbi {
namespace {

struct NamedKind {
  TrackSpectrumKind kind;
  const char* name;
};

constexpr NamedKind kNamedKinds[] = {
    {TrackSpectrumKind::kChineseHsr, "chinese_hsr"},
    {TrackSpectrumKind::kGermanLow, "german_low"},
    {TrackSpectrumKind::kGermanHigh, "german_high"},
    {TrackSpectrumKind::kFra1, "fra_1"},
    {TrackSpectrumKind::kFra2, "fra_2"},
    {TrackSpectrumKind::kFra3, "fra_3"},
    {TrackSpectrumKind::kFra4, "fra_4"},
    {TrackSpectrumKind::kFra5, "fra_5"},
    {TrackSpectrumKind::kFra6, "fra_6"},
};

// Chinese ballastless HSR track, vertical (TB/T 3352-2014): S(f) = A / f^n, S in mm^2/(1/m),
// f in cycles/m, per segment [f_lo, f_hi).
struct PowerLawSegment {
  double f_lo_cpm;
  double f_hi_cpm;
  double a;
  double n;
};
constexpr PowerLawSegment kChineseSegments[] = {
    {0.005, 0.0187, 1.0544e-5, 3.3891},
    {0.0187, 0.0474, 3.5588e-3, 1.9271},
    {0.0474, 0.1533, 1.9784e-2, 1.3643},
    {0.1533, 0.5, 3.9488e-4, 3.4516},
};
constexpr int kNumChineseSegments = sizeof(kChineseSegments) / sizeof(kChineseSegments[0]);
constexpr double kMm2ToM2 = 1e-6;
constexpr double kCm2ToM2 = 1e-4;

// German high-speed, vertical: S(Omega) = Av Oc^2 / ((Omega^2 + Or^2)(Omega^2 + Oc^2)),
// m^2/(rad/m), Omega in rad/m.
constexpr double kGermanOc_radpm = 0.8246;
constexpr double kGermanOr_radpm = 0.0206;
constexpr double kGermanLowAv_m2radpm = 4.032e-7;
constexpr double kGermanHighAv_m2radpm = 1.080e-6;

// US FRA, vertical: S(Omega) = 0.25 Av Oc^2 / (Omega^2 (Omega^2 + Oc^2)), Av in cm^2 rad/m.
constexpr double kFraOc_radpm = 0.8245;
constexpr double kFraAv_cm2radpm[] = {1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339};

bool IsGerman(TrackSpectrumKind kind) {
  return kind == TrackSpectrumKind::kGermanLow || kind == TrackSpectrumKind::kGermanHigh;
}

double GermanAv_m2radpm(TrackSpectrumKind kind) {
  return kind == TrackSpectrumKind::kGermanLow ? kGermanLowAv_m2radpm : kGermanHighAv_m2radpm;
}

}  // namespace

GermanSpectrumConstants GermanSpectrum(TrackSpectrumKind kind) {
  CHECK(IsGerman(kind)) << "not a German spectrum: " << static_cast<int>(kind);
  return {kGermanOr_radpm, kGermanOc_radpm, GermanAv_m2radpm(kind)};
}

namespace {

// Av of an FRA class in m^2 rad/m.
double FraAv_m2radpm(TrackSpectrumKind kind) {
  const int index = static_cast<int>(kind) - static_cast<int>(TrackSpectrumKind::kFra1);
  CHECK(index >= 0 && index < 6) << "not an FRA spectrum: " << static_cast<int>(kind);
  return kFraAv_cm2radpm[index] * kCm2ToM2;
}

// The Chinese segment that holds f; the end segments extend beyond the valid range.
const PowerLawSegment& ChineseSegmentAt(double f_cpm) {
  for (int i = 0; i < kNumChineseSegments - 1; ++i) {
    if (f_cpm < kChineseSegments[i].f_hi_cpm) return kChineseSegments[i];
  }
  return kChineseSegments[kNumChineseSegments - 1];
}

// Antiderivative of A f^-n (n != 1: A f^(1-n) / (1-n); n == 1: A ln f).
double PowerLawAntiderivative(double a, double n, double f) {
  if (n == 1.0) return a * std::log(f);
  return a * std::pow(f, 1.0 - n) / (1.0 - n);
}

// Integral of the Chinese S(f) (mm^2) over [f1, f2], segment by segment.
double ChineseIntegral_mm2(double f1, double f2) {
  double sum = 0.0;
  for (int i = 0; i < kNumChineseSegments; ++i) {
    const PowerLawSegment& s = kChineseSegments[i];
    // The end segments extend to 0 and infinity.
    const double lo = i == 0 ? 0.0 : s.f_lo_cpm;
    const double hi = i == kNumChineseSegments - 1 ? HUGE_VAL : s.f_hi_cpm;
    const double a = std::max(f1, lo);
    const double b = std::min(f2, hi);
    if (a >= b) continue;
    sum += PowerLawAntiderivative(s.a, s.n, b) - PowerLawAntiderivative(s.a, s.n, a);
  }
  return sum;
}

// Antiderivative in Omega of the German S(Omega). Partial fractions:
//   Oc^2 / ((W^2 + Or^2)(W^2 + Oc^2)) = Oc^2 / (Oc^2 - Or^2) [1/(W^2 + Or^2) - 1/(W^2 + Oc^2)]
//   => Av Oc^2 / (Oc^2 - Or^2) [atan(W / Or) / Or - atan(W / Oc) / Oc].
double GermanAntiderivative(double av, double omega) {
  const double oc = kGermanOc_radpm;
  const double orr = kGermanOr_radpm;
  return av * oc * oc / (oc * oc - orr * orr) *
         (std::atan(omega / orr) / orr - std::atan(omega / oc) / oc);
}

// Antiderivative in Omega of the FRA S(Omega):
//   0.25 Av Oc^2 / (W^2 (W^2 + Oc^2)) = 0.25 Av [1/W^2 - 1/(W^2 + Oc^2)]
//   => 0.25 Av [-1/W - atan(W / Oc) / Oc].
double FraAntiderivative(double av, double omega) {
  const double oc = kFraOc_radpm;
  return 0.25 * av * (-1.0 / omega - std::atan(omega / oc) / oc);
}

}  // namespace

TrackSpectrumKind ParseTrackSpectrumKind(const std::string& name) {
  for (const NamedKind& entry : kNamedKinds) {
    if (name == entry.name) return entry.kind;
  }
  throw InputError("track.spectrum: unknown spectrum; expected one of " +
                   ValidTrackSpectrumNames() + ", found '" + name + "'");
}

const char* TrackSpectrumName(TrackSpectrumKind kind) {
  for (const NamedKind& entry : kNamedKinds) {
    if (entry.kind == kind) return entry.name;
  }
  LOG(FATAL) << "unhandled TrackSpectrumKind " << static_cast<int>(kind);
  return "";
}

std::string ValidTrackSpectrumNames() {
  std::string names;
  for (const NamedKind& entry : kNamedKinds) {
    if (!names.empty()) names += " | ";
    names += entry.name;
  }
  return names;
}

WavelengthBand ValidWavelengthBand(TrackSpectrumKind kind) {
  if (kind == TrackSpectrumKind::kChineseHsr) return {2.0, 200.0};
  if (IsGerman(kind)) return {1.0, 300.0};
  return {1.5, 300.0};
}

double PsdPerCyclePerMetre(TrackSpectrumKind kind, double f_cpm) {
  CHECK_GT(f_cpm, 0.0) << "spatial frequency must be > 0";
  if (kind == TrackSpectrumKind::kChineseHsr) {
    const PowerLawSegment& s = ChineseSegmentAt(f_cpm);
    return kMm2ToM2 * s.a / std::pow(f_cpm, s.n);
  }
  const double omega = 2.0 * kPi * f_cpm;
  const double w2 = omega * omega;
  double s_omega = 0.0;  // m^2/(rad/m)
  if (IsGerman(kind)) {
    const double oc2 = kGermanOc_radpm * kGermanOc_radpm;
    const double or2 = kGermanOr_radpm * kGermanOr_radpm;
    s_omega = GermanAv_m2radpm(kind) * oc2 / ((w2 + or2) * (w2 + oc2));
  } else {
    const double oc2 = kFraOc_radpm * kFraOc_radpm;
    s_omega = 0.25 * FraAv_m2radpm(kind) * oc2 / (w2 * (w2 + oc2));
  }
  return 2.0 * kPi * s_omega;
}

double BandVariance(TrackSpectrumKind kind, double min_wavelength_m, double max_wavelength_m) {
  CHECK_GT(min_wavelength_m, 0.0);
  CHECK_LE(min_wavelength_m, max_wavelength_m);
  const double f1 = 1.0 / max_wavelength_m;
  const double f2 = 1.0 / min_wavelength_m;
  if (kind == TrackSpectrumKind::kChineseHsr) return kMm2ToM2 * ChineseIntegral_mm2(f1, f2);
  // S_f df = 2 pi S(2 pi f) df = S(Omega) dOmega: integrate in Omega.
  const double w1 = 2.0 * kPi * f1;
  const double w2 = 2.0 * kPi * f2;
  if (IsGerman(kind)) {
    const double av = GermanAv_m2radpm(kind);
    return GermanAntiderivative(av, w2) - GermanAntiderivative(av, w1);
  }
  const double av = FraAv_m2radpm(kind);
  return FraAntiderivative(av, w2) - FraAntiderivative(av, w1);
}

}  // namespace railvbi
