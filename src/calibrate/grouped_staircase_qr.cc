#include "railvbi/calibrate/grouped_staircase_qr.h"

#include <glog/logging.h>

#include <algorithm>

#include "railvbi/core/parallel_for.h"

namespace railvbi {

void GroupedStaircaseQR::Start(Eigen::Index cols, Eigen::Index shared, std::vector<Group> groups,
                               MatrixPool* pool) {
  CHECK(!groups.empty()) << "GroupedStaircaseQR: no group";
  cols_ = cols;
  shared_ = shared;
  groups_ = std::move(groups);
  const int G = num_groups();
  CHECK(G > 1 || LocalColumns(0) == cols) << "GroupedStaircaseQR: one group owns every column";
  stages_.resize(G);
  group_row_.assign(G, 0);
  rows_ = 0;
  for (int g = 0; g < G; ++g) {
    const Group& group = groups_[g];
    CHECK(group.own_columns >= 0 && group.own_column >= shared &&
          group.own_column + group.own_columns <= cols)
        << "GroupedStaircaseQR: group " << g << "'s own columns outside the matrix";
    group_row_[g] = rows_;
    const Eigen::Index rows = static_cast<Eigen::Index>(group.first_column.size());
    rows_ += rows;
    stages_[g].Start(LocalColumns(g), group.first_column, pool->Take(rows, LocalColumns(g)));
  }
  stacked_row_.assign(G, {});
  if (G == 1) return;
  // The stacked stage: every group's triangle row r starts at local column r, which is the
  // shared column r or the group's own column; sorted by that start, a staircase.
  struct Triangle {
    Eigen::Index first;
    int group;
    Eigen::Index row;
  };
  std::vector<Triangle> stacked;
  for (int g = 0; g < G; ++g) {
    for (Eigen::Index r = 0; r < LocalColumns(g); ++r)
      stacked.push_back({r < shared ? r : groups_[g].own_column + (r - shared), g, r});
  }
  std::stable_sort(stacked.begin(), stacked.end(),
                   [](const Triangle& a, const Triangle& b) { return a.first < b.first; });
  std::vector<Eigen::Index> first(stacked.size());
  for (int g = 0; g < G; ++g) stacked_row_[g].resize(LocalColumns(g));
  for (size_t i = 0; i < stacked.size(); ++i) {
    first[i] = stacked[i].first;
    stacked_row_[stacked[i].group][stacked[i].row] = static_cast<Eigen::Index>(i);
  }
  const Eigen::Index stacked_rows = static_cast<Eigen::Index>(stacked.size());
  stacked_.Start(cols, first, pool->Take(stacked_rows, cols));
}

void GroupedStaircaseQR::Factorize(int threads) {
  // The groups side by side, each on its share of the threads.
  const int per_group = std::max(1, threads / num_groups());
  ParallelFor(num_groups(), threads, [&](int g) { stages_[g].Factorize(per_group); });
  if (num_groups() == 1) return;
  Eigen::MatrixXd& B = stacked_.ToFill();
  for (int g = 0; g < num_groups(); ++g) {
    const auto R = stages_[g].RBlock();
    const Eigen::Index w = LocalColumns(g), own = groups_[g].own_column;
    for (Eigen::Index r = 0; r < w; ++r) {
      const Eigen::Index at = StackedRow(g, r);
      if (r < shared_) {
        B.row(at).segment(r, shared_ - r) = R.row(r).segment(r, shared_ - r);
        B.row(at).segment(own, w - shared_) = R.row(r).tail(w - shared_);
      } else {
        B.row(at).segment(own + (r - shared_), w - r) = R.row(r).tail(w - r);
      }
    }
  }
  stacked_.Factorize(threads);
}

void GroupedStaircaseQR::Release(MatrixPool* pool) {
  for (StaircaseQR& stage : stages_) pool->Return(stage.ReleaseStorage());
  pool->Return(stacked_.ReleaseStorage());
  stages_.clear();
  groups_.clear();
}

void GroupedStaircaseQR::ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> x) const {
  CHECK_EQ(x.rows(), rows_) << "GroupedStaircaseQR::ApplyQTranspose: rows";
  for (int g = 0; g < num_groups(); ++g)
    stages_[g].ApplyQTranspose(x.middleRows(group_row_[g], stages_[g].rows()));
  if (num_groups() == 1) return;
  // [the stacked stage's rows; each group's rows below its triangle].
  Eigen::MatrixXd out(x.rows(), x.cols());
  Eigen::Index rest = stacked_.rows();
  for (int g = 0; g < num_groups(); ++g) {
    const Eigen::Index w = LocalColumns(g), below = stages_[g].rows() - w;
    for (Eigen::Index r = 0; r < w; ++r) out.row(StackedRow(g, r)) = x.row(group_row_[g] + r);
    out.middleRows(rest, below) = x.middleRows(group_row_[g] + w, below);
    rest += below;
  }
  stacked_.ApplyQTranspose(out.topRows(stacked_.rows()));
  x = out;
}

void GroupedStaircaseQR::ApplyQ(Eigen::Ref<Eigen::MatrixXd> x) const {
  CHECK_EQ(x.rows(), rows_) << "GroupedStaircaseQR::ApplyQ: rows";
  if (num_groups() > 1) {
    Eigen::MatrixXd in = x;
    stacked_.ApplyQ(in.topRows(stacked_.rows()));
    Eigen::Index rest = stacked_.rows();
    for (int g = 0; g < num_groups(); ++g) {
      const Eigen::Index w = LocalColumns(g), below = stages_[g].rows() - w;
      for (Eigen::Index r = 0; r < w; ++r) x.row(group_row_[g] + r) = in.row(StackedRow(g, r));
      x.middleRows(group_row_[g] + w, below) = in.middleRows(rest, below);
      rest += below;
    }
  }
  for (int g = 0; g < num_groups(); ++g)
    stages_[g].ApplyQ(x.middleRows(group_row_[g], stages_[g].rows()));
}

}  // namespace railvbi
