#include "railvbi/pipeline/smoother_start.h"

#include <Eigen/QR>
#include <algorithm>
#include <utility>
#include <vector>

namespace railvbi {

SmootherStart StartFromFilter(const MethodEstimate& f, int num_dofs, double axle_spacing_m) {
  std::vector<std::pair<double, double>> points;
  for (Eigen::Index k = 0; k < f.x_front_m.size(); ++k) {
    points.emplace_back(f.x_front_m(k), f.R_f_m(k));
    points.emplace_back(f.x_front_m(k) - axle_spacing_m, f.R_r_m(k));
  }
  std::stable_sort(points.begin(), points.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> x, R;
  for (const auto& [xi, Ri] : points) {
    if (!x.empty() && xi <= x.back()) continue;
    x.push_back(xi);
    R.push_back(Ri);
  }
  SmootherStart start;
  start.q = f.states.leftCols(num_dofs);
  start.profile_x_m = Eigen::Map<Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  start.profile_R_m = Eigen::Map<Eigen::VectorXd>(R.data(), static_cast<Eigen::Index>(R.size()));
  return start;
}

SmootherStart ProjectStart(const SmootherStart& start, const ModalBasis& from,
                           const ModalBasis& to) {
  // Enough points to resolve the highest of `from`'s modes on every span.
  const int points = 8 * (from.num_modes() + to.num_modes());
  Eigen::MatrixXd phi_from(points, from.num_modes()), phi_to(points, to.num_modes());
  for (int i = 0; i < points; ++i) {
    const double x = (i + 0.5) * from.length_m() / points;
    phi_from.row(i) = from.Evaluate(x).phi.transpose();
    phi_to.row(i) = to.Evaluate(x).phi.transpose();
  }
  const Eigen::MatrixXd transfer = phi_to.colPivHouseholderQr().solve(phi_from);
  SmootherStart out = start;
  out.q.resize(start.q.rows(), 2 + to.num_modes());
  out.q.leftCols(2) = start.q.leftCols(2);
  out.q.rightCols(to.num_modes()) = start.q.rightCols(from.num_modes()) * transfer.transpose();
  return out;
}

}  // namespace railvbi
