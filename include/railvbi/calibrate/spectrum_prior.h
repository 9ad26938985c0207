#ifndef RAILVBI_CALIBRATE_SPECTRUM_PRIOR_H_
#define RAILVBI_CALIBRATE_SPECTRUM_PRIOR_H_

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>
#include <optional>

#include "railvbi/track/track_spectrum.h"

namespace railvbi {

// Which prior the calibrator's reported profile (R_m, R_std_m) is the posterior under: the track
// spectrum's shape with its level estimated from the data, or the roughness prior the parameters
// were calibrated under (whose stds are several times the errors: docs/calibration.md).
enum class ReportedProfilePrior { kSpectrum, kRoughness };

// The shape of the track spectrum the reported profile's prior follows: the German form
// S(Omega) = Av Oc^2 / ((Omega^2 + Or^2)(Omega^2 + Oc^2)) (one-sided, m^2/(rad/m)), with its
// corners; the level Av is left to the data (SpectrumPosterior).
struct SpectrumShape {
  double Or_radpm = GermanSpectrum(TrackSpectrumKind::kGermanLow).Or_radpm;
  double Oc_radpm = GermanSpectrum(TrackSpectrumKind::kGermanLow).Oc_radpm;
};

// The prior's rows on a profile's values v at knots of spacing h: one row per interior knot, the
// operator (D + Or)(D + Oc) v by central differences (the German spectrum is white noise through
// its inverse), scaled so that a profile of that spectrum with Av = 1 m^2 rad/m gives rows of
// unit variance: (D + Or)(D + Oc) R = sqrt(pi Av) Oc w with w of unit intensity, averaged over
// one spacing. (knots - 2) x knots, three entries per row.
Eigen::SparseMatrix<double> SpectrumPriorRows(int num_knots, double spacing_m,
                                              const SpectrumShape& shape);

// The level Av of the prior |G x|^2 / Av on a linear-Gaussian problem in x where the data's
// marginal likelihood is largest (empirical Bayes). With H = M + G^T G / Av the posterior
// information (M the data's, everything but this prior; it must hold what pins G's null space),
// m its mean and u = log Av:
//   value(u) = -2 log p(data | Av) = -h^T H^-1 h + log det H + rows(G) u + const,
//   its slope in u:                  rows(G) - e^-u spread(u),  spread = |G m|^2 + tr(G H^-1 G^T),
// so the level is a fixed point of u <- log(spread(u) / rows) (the EM update, whose steps
// shrink only linearly). The search: from Av_guess, the EM step, then the secant method on
// log(spread / rows) - u, safeguarded by bisection within `log_range` either side of Av_guess, to
// kSpectrumLevelTolerance in log Av; when it ends at an edge (of the range, or of where H can be
// factorized) the value scanned over the range every kLevelScanStep, a second search from the
// scan's lowest point and the lower value of the two ends. It is local otherwise: of two interior
// minima, the one the guess leads to. `evaluate(u)` gives the
// spread and the value at level e^u (the value up to a constant of the caller's choosing;
// nothing when H cannot be factorized there); the search's last evaluation is at the level it
// returns, so a caller may keep what that evaluation computed. Nothing when no level could be
// evaluated or no search converged in kMaxLevelEvaluations of its own.
constexpr double kSpectrumLevelTolerance = 1e-4;  // in log Av: 0.01% in Av
constexpr int kMaxLevelEvaluations = 100;         // bisection alone needs 18 over 24 in log Av
constexpr double kLevelScanStep = 2.0;            // in log Av: 13 levels over the default range
struct SpectrumLevelPoint {
  double spread = 0.0;
  double value = 0.0;
};
struct SpectrumLevel {
  double Av = 0.0;
  // The likelihood still rose at the search's edge: the range's, or where H stopped being
  // factorizable.
  bool at_bound = false;
  int evaluations = 0;
};
std::optional<SpectrumLevel> FindSpectrumLevel(
    const std::function<std::optional<SpectrumLevelPoint>(double)>& evaluate, double rows,
    double Av_guess, double log_range = 12.0);

// The posterior of the problem above at the level FindSpectrumLevel chooses, for the data's
// information M and right-hand side h (H m = h) given dense: each evaluation a Cholesky
// factorization of H and tr(G H^-1 G^T) by PosteriorVariances. The covariance H^-1 is not formed
// but applied through H's Cholesky factor: the knots x knots inverse costs six factorizations,
// where its users need a diagonal and a few columns.
struct SpectrumPosterior {
  double Av = 0.0;                     // the chosen level
  bool at_bound = false;               // the likelihood still rose at the search's edge
  Eigen::VectorXd mean;                // H^-1 h
  Eigen::LLT<Eigen::MatrixXd> factor;  // H = L L^T; the covariance is factor.solve(...)
  int evaluations = 0;
};
std::optional<SpectrumPosterior> PosteriorWithEstimatedLevel(const Eigen::MatrixXd& M,
                                                             const Eigen::VectorXd& h,
                                                             const Eigen::SparseMatrix<double>& G,
                                                             double Av_guess,
                                                             double log_range = 12.0);

// The posterior variances of A x, diag(A H^-1 A^T): the squared column norms of L^-1 A^T,
// solved only below each row's first nonzero (for a banded A, a third of a full solve's work).
Eigen::VectorXd PosteriorVariances(const SpectrumPosterior& posterior,
                                   const Eigen::SparseMatrix<double>& A);

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_SPECTRUM_PRIOR_H_
