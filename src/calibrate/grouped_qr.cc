#include "railvbi/calibrate/grouped_qr.h"

#include <glog/logging.h>

#include <algorithm>
#include <functional>

#include "railvbi/core/parallel_for.h"

namespace railvbi {

void GroupedQR::Start(Eigen::Index cols, std::vector<Group> groups,
                      std::vector<std::unique_ptr<SweepQR>> sweeps, MatrixPool* pool) {
  cols_ = cols;
  groups_ = std::move(groups);
  CheckGroups();
  CHECK_EQ(sweeps.size(), groups_.size()) << "GroupedQR: a sweep per group";
  factors_.clear();
  factors_.resize(groups_.size());
  for (int g = 0; g < num_groups(); ++g) {
    CHECK_EQ(sweeps[g]->cols(), LocalColumns(g)) << "GroupedQR: group " << g << "'s sweep columns";
    factors_[g].sweep = std::move(sweeps[g]);
  }
  // The rows' offsets once the sweeps have all their rows (Factorize).
  group_row_.assign(groups_.size(), 0);
  rows_ = 0;
  StartStack(pool);
}

void GroupedQR::CheckGroups() const {
  CHECK(!groups_.empty()) << "GroupedQR: no group";
  for (int g = 0; g < num_groups(); ++g) {
    const std::vector<Eigen::Index>& columns = groups_[g].columns;
    CHECK(!columns.empty() && columns.front() >= 0 && columns.back() < cols_ &&
          std::adjacent_find(columns.begin(), columns.end(), std::greater_equal<>()) ==
              columns.end())
        << "GroupedQR: group " << g << "'s columns not increasing inside the matrix";
  }
  CHECK(num_groups() > 1 || LocalColumns(0) == cols_) << "GroupedQR: one group reads every column";
}

void GroupedQR::StartStack(MatrixPool* pool) {
  stacked_row_.assign(groups_.size(), {});
  if (num_groups() == 1) return;
  // Every group's triangle row r starts at its local column r; sorted by that column in the
  // whole matrix, a staircase.
  struct Triangle {
    Eigen::Index first;
    int group;
    Eigen::Index row;
  };
  std::vector<Triangle> stacked;
  for (int g = 0; g < num_groups(); ++g) {
    for (Eigen::Index r = 0; r < LocalColumns(g); ++r)
      stacked.push_back({groups_[g].columns[r], g, r});
  }
  std::stable_sort(stacked.begin(), stacked.end(),
                   [](const Triangle& a, const Triangle& b) { return a.first < b.first; });
  std::vector<Eigen::Index> first(stacked.size());
  for (int g = 0; g < num_groups(); ++g) stacked_row_[g].resize(LocalColumns(g));
  for (size_t i = 0; i < stacked.size(); ++i) {
    first[i] = stacked[i].first;
    stacked_row_[stacked[i].group][stacked[i].row] = static_cast<Eigen::Index>(i);
  }
  const Eigen::Index stacked_rows = static_cast<Eigen::Index>(stacked.size());
  stacked_.Start(cols_, first, pool->Take(stacked_rows, cols_));
}

bool GroupedQR::Factorize(int threads) {
  // The groups side by side, each on its share of the threads.
  const int G = num_groups();
  std::vector<char> factorized(G, 1);
  ParallelFor(G, threads, [&](int g) {
    Factor& factor = factors_[g];
    if (factor.sweep->Factorize()) {
      factor.ordered = factor.sweep->InColumnOrder();
    } else {
      factorized[g] = 0;
    }
  });
  if (std::find(factorized.begin(), factorized.end(), 0) != factorized.end()) return false;
  rows_ = 0;
  for (int g = 0; g < G; ++g) {
    group_row_[g] = rows_;
    rows_ += factors_[g].rows();
  }
  if (G == 1) return true;
  Eigen::MatrixXd& B = stacked_.ToFill();
  for (int g = 0; g < G; ++g) {
    const auto R = factors_[g].RBlock();
    const std::vector<Eigen::Index>& columns = groups_[g].columns;
    for (Eigen::Index r = 0; r < LocalColumns(g); ++r) {
      const Eigen::Index at = stacked_row_[g][r];
      for (Eigen::Index j = r; j < LocalColumns(g); ++j) B(at, columns[j]) = R(r, j);
    }
  }
  stacked_.Factorize(threads);
  return true;
}

void GroupedQR::Release(MatrixPool* pool) {
  pool->Return(stacked_.ReleaseStorage());
  factors_.clear();
  groups_.clear();
}

Eigen::Block<const Eigen::MatrixXd> GroupedQR::RBlock() const {
  return num_groups() == 1 ? factors_[0].RBlock() : stacked_.RBlock();
}

void GroupedQR::Factor::ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> x) const {
  sweep->ApplyQTranspose(x);
  ordered.ApplyQTranspose(x.topRows(sweep->cols()));
}

void GroupedQR::Factor::ApplyQ(Eigen::Ref<Eigen::MatrixXd> x) const {
  ordered.ApplyQ(x.topRows(sweep->cols()));
  sweep->ApplyQ(x);
}

void GroupedQR::ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> x) const {
  CHECK_EQ(x.rows(), rows_) << "GroupedQR::ApplyQTranspose: rows";
  for (int g = 0; g < num_groups(); ++g)
    factors_[g].ApplyQTranspose(x.middleRows(group_row_[g], factors_[g].rows()));
  if (num_groups() == 1) return;
  // [the stacked stage's rows; each group's rows below its triangle].
  Eigen::MatrixXd out(x.rows(), x.cols());
  Eigen::Index rest = stacked_.rows();
  for (int g = 0; g < num_groups(); ++g) {
    const Eigen::Index w = LocalColumns(g), below = factors_[g].rows() - w;
    for (Eigen::Index r = 0; r < w; ++r) out.row(stacked_row_[g][r]) = x.row(group_row_[g] + r);
    out.middleRows(rest, below) = x.middleRows(group_row_[g] + w, below);
    rest += below;
  }
  stacked_.ApplyQTranspose(out.topRows(stacked_.rows()));
  x = out;
}

void GroupedQR::ApplyQ(Eigen::Ref<Eigen::MatrixXd> x) const {
  CHECK_EQ(x.rows(), rows_) << "GroupedQR::ApplyQ: rows";
  if (num_groups() > 1) {
    Eigen::MatrixXd in = x;
    stacked_.ApplyQ(in.topRows(stacked_.rows()));
    Eigen::Index rest = stacked_.rows();
    for (int g = 0; g < num_groups(); ++g) {
      const Eigen::Index w = LocalColumns(g), below = factors_[g].rows() - w;
      for (Eigen::Index r = 0; r < w; ++r) x.row(group_row_[g] + r) = in.row(stacked_row_[g][r]);
      x.middleRows(group_row_[g] + w, below) = in.middleRows(rest, below);
      rest += below;
    }
  }
  for (int g = 0; g < num_groups(); ++g)
    factors_[g].ApplyQ(x.middleRows(group_row_[g], factors_[g].rows()));
}

}  // namespace railvbi
