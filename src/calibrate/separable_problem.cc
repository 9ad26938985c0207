#include "railvbi/calibrate/separable_problem.h"

#include <glog/logging.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <iterator>
#include <map>
#include <thread>
#include <utility>

#include "railvbi/core/thread_count.h"

namespace railvbi {
namespace {

constexpr int kTheta = -1, kConstant = -2;

}  // namespace

SeparableProblem::SeparableProblem(ceres::Problem* problem, double* theta, int num_threads)
    : problem_(problem),
      theta_(theta),
      num_threads_(ThreadCount(num_threads)) {
  std::vector<double*> all;
  problem->GetParameterBlocks(&all);
  std::map<const double*, int>& offset = inner_offset_;
  for (double* block : all) {
    if (block == theta || problem->IsParameterBlockConstant(block)) continue;
    CHECK(!problem->HasManifold(block)) << "variable projection: the inner blocks are linear";
    inner_.push_back(block);
    offset[block] = num_inner_;
    num_inner_ += problem->ParameterBlockSize(block);
  }
  num_theta_ =
      problem->IsParameterBlockConstant(theta) ? 0 : problem->ParameterBlockTangentSize(theta);

  std::vector<ceres::ResidualBlockId> ids;
  problem->GetResidualBlocks(&ids);
  std::vector<std::vector<int>> block_columns(ids.size());  // sorted global z columns
  for (size_t i = 0; i < ids.size(); ++i) {
    Block b;
    b.cost = problem->GetCostFunctionForResidualBlock(ids[i]);
    b.loss = problem->GetLossFunctionForResidualBlock(ids[i]);
    if (b.loss != nullptr) linear_in_z_ = false;
    problem->GetParameterBlocksForResidualBlock(ids[i], &b.parameters);
    b.row = num_rows_;
    const int m = b.cost->num_residuals();
    num_rows_ += m;
    std::vector<int>& columns = block_columns[i];
    for (size_t p = 0; p < b.parameters.size(); ++p) {
      const auto found = offset.find(b.parameters[p]);
      if (found != offset.end()) {
        b.z_offset.push_back(found->second);
        for (int j = 0; j < b.cost->parameter_block_sizes()[p]; ++j)
          columns.push_back(found->second + j);
      } else {
        b.z_offset.push_back(b.parameters[p] == theta && num_theta_ > 0 ? kTheta : kConstant);
      }
    }
    std::sort(columns.begin(), columns.end());
    blocks_.push_back(std::move(b));
  }
  // J_z^T column by column (residual rows in order, z indices sorted within each).
  Eigen::Index nnz = 0;
  for (size_t i = 0; i < blocks_.size(); ++i)
    nnz += static_cast<Eigen::Index>(block_columns[i].size()) * blocks_[i].cost->num_residuals();
  jacobian_t_.resize(num_inner_, num_rows_);
  jacobian_t_.reserve(nnz);
  for (size_t i = 0; i < blocks_.size(); ++i) {
    for (int row = 0; row < blocks_[i].cost->num_residuals(); ++row) {
      jacobian_t_.startVec(blocks_[i].row + row);
      for (int column : block_columns[i])
        jacobian_t_.insertBack(column, blocks_[i].row + row) = 0.0;
    }
  }
  jacobian_t_.finalize();

  // Where each local Jacobian entry of a row lands in the pattern's value array.
  for (size_t i = 0; i < blocks_.size(); ++i) {
    Block& b = blocks_[i];
    const std::vector<int>& sorted = block_columns[i];
    std::vector<int> rank;  // local column (parameter order) -> rank among the sorted columns
    for (size_t p = 0; p < b.parameters.size(); ++p) {
      if (b.z_offset[p] < 0) continue;
      for (int j = 0; j < b.cost->parameter_block_sizes()[p]; ++j) {
        rank.push_back(static_cast<int>(
            std::lower_bound(sorted.begin(), sorted.end(), b.z_offset[p] + j) - sorted.begin()));
      }
    }
    for (int row = 0; row < b.cost->num_residuals(); ++row) {
      const int start = jacobian_t_.outerIndexPtr()[b.row + row];
      for (int r : rank) b.slots.push_back(start + r);
    }
  }
  // J_z^T J_z's lower triangle, column by column. Inner block u's column l holds u's own rows
  // from l on, then, in z order, the rows of every later block a residual block couples u with.
  const int num_blocks = static_cast<int>(inner_.size());
  std::vector<int> block_at(num_inner_, -1), block_size(num_blocks);
  for (int u = 0; u < num_blocks; ++u) {
    block_at[offset[inner_[u]]] = u;
    block_size[u] = problem->ParameterBlockSize(inner_[u]);
  }
  std::vector<std::vector<int>> after(num_blocks);  // coupled blocks later in z, sorted
  for (Block& b : blocks_) {
    for (size_t p = 0; p < b.parameters.size(); ++p) {
      for (size_t q = 0; q < b.parameters.size(); ++q) {
        if (b.z_offset[p] >= 0 && b.z_offset[q] > b.z_offset[p])
          after[block_at[b.z_offset[p]]].push_back(block_at[b.z_offset[q]]);
      }
    }
  }
  std::vector<std::vector<int>> prefix(num_blocks);  // rows of after[u][k] start below u's own
  for (int u = 0; u < num_blocks; ++u) {
    std::sort(after[u].begin(), after[u].end());
    after[u].erase(std::unique(after[u].begin(), after[u].end()), after[u].end());
    int rows = 0;
    for (int v : after[u]) prefix[u].push_back(std::exchange(rows, rows + block_size[v]));
  }
  normal_.resize(num_inner_, num_inner_);
  Eigen::Index normal_nnz = 0;
  for (int u = 0; u < num_blocks; ++u) {
    const int later = after[u].empty() ? 0 : prefix[u].back() + block_size[after[u].back()];
    normal_nnz += static_cast<Eigen::Index>(block_size[u]) * (block_size[u] + 1) / 2 +
                  static_cast<Eigen::Index>(block_size[u]) * later;
  }
  normal_.reserve(normal_nnz);
  for (int u = 0; u < num_blocks; ++u) {
    const int start = offset[inner_[u]];
    for (int l = 0; l < block_size[u]; ++l) {
      normal_.startVec(start + l);
      for (int i = l; i < block_size[u]; ++i) normal_.insertBack(start + i, start + l) = 0.0;
      for (int v : after[u]) {
        const int v_start = offset[inner_[v]];
        for (int i = 0; i < block_size[v]; ++i) normal_.insertBack(v_start + i, start + l) = 0.0;
      }
    }
  }
  normal_.finalize();
  // Touched here, not in the first Linearize().
  normal_shares_.assign(num_threads_ - 1, std::vector<double>(normal_.nonZeros(), 0.0));
  for (Block& b : blocks_) {
    int column = 0;
    for (size_t p = 0; p < b.parameters.size(); ++p) {
      b.local_column.push_back(b.z_offset[p] >= 0 ? column : -1);
      if (b.z_offset[p] >= 0) column += b.cost->parameter_block_sizes()[p];
    }
    for (size_t p = 0; p < b.parameters.size(); ++p) {
      for (size_t q = 0; q < b.parameters.size(); ++q) {
        if (b.z_offset[p] < 0 || b.z_offset[q] < b.z_offset[p]) continue;
        int row_prefix = 0;
        if (q != p) {
          const int u = block_at[b.z_offset[p]];
          const auto k =
              std::lower_bound(after[u].begin(), after[u].end(), block_at[b.z_offset[q]]);
          row_prefix = prefix[u][k - after[u].begin()];
        }
        b.normal_pairs.push_back({static_cast<int>(p), static_cast<int>(q), row_prefix});
      }
    }
  }
}

void SeparableProblem::AddGram(const Block& b, const Eigen::MatrixXd& G, double* values) const {
  const int* outer = normal_.outerIndexPtr();
  const auto& sizes = b.cost->parameter_block_sizes();
  for (const Block::NormalPair& pair : b.normal_pairs) {
    const int a = pair.column_block, c = pair.row_block;
    const int a_size = sizes[a], a_local = b.local_column[a], c_local = b.local_column[c];
    for (int l = 0; l < a_size; ++l) {
      const int start = outer[b.z_offset[a] + l];
      if (a == c) {
        for (int i = l; i < a_size; ++i) values[start + i - l] += G(a_local + i, a_local + l);
      } else {
        double* column = values + start + (a_size - l) + pair.prefix;
        for (int i = 0; i < sizes[c]; ++i) column[i] += G(c_local + i, a_local + l);
      }
    }
  }
}

int SeparableProblem::ZIndexOf(const double* value) const {
  auto after = inner_offset_.upper_bound(value);
  if (after == inner_offset_.begin()) return -1;
  const auto& [start, offset] = *std::prev(after);
  const int index = static_cast<int>(value - start);
  return index < problem_->ParameterBlockSize(const_cast<double*>(start)) ? offset + index : -1;
}

Eigen::VectorXd SeparableProblem::GetZ() const {
  Eigen::VectorXd z(num_inner_);
  int at = 0;
  for (double* block : inner_) {
    const int size = problem_->ParameterBlockSize(block);
    z.segment(at, size) = Eigen::Map<const Eigen::VectorXd>(block, size);
    at += size;
  }
  return z;
}

void SeparableProblem::SetZ(const Eigen::VectorXd& z) {
  int at = 0;
  for (double* block : inner_) {
    const int size = problem_->ParameterBlockSize(block);
    Eigen::Map<Eigen::VectorXd>(block, size) = z.segment(at, size);
    at += size;
  }
}

Eigen::VectorXd SeparableProblem::GetTheta() const {
  return Eigen::Map<const Eigen::VectorXd>(theta_, problem_->ParameterBlockSize(theta_));
}

void SeparableProblem::SetTheta(const Eigen::VectorXd& theta) {
  Eigen::Map<Eigen::VectorXd>(theta_, theta.size()) = theta;
}

Eigen::VectorXd SeparableProblem::ThetaPlus(const Eigen::VectorXd& theta,
                                            const Eigen::VectorXd& step) const {
  const ceres::Manifold* manifold = problem_->GetManifold(theta_);
  if (manifold == nullptr) return theta + step;
  Eigen::VectorXd moved(theta.size());
  manifold->Plus(theta.data(), step.data(), moved.data());
  return moved;
}

double SeparableProblem::Linearize(Eigen::VectorXd* r, Eigen::MatrixXd* J_theta,
                                   Derivatives derivatives) {
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const int ambient = problem_->ParameterBlockSize(theta_);
  RowMajor plus_jacobian = RowMajor::Identity(ambient, std::max(num_theta_, 1));
  if (const ceres::Manifold* manifold = problem_->GetManifold(theta_); manifold && num_theta_) {
    plus_jacobian.resize(ambient, num_theta_);
    manifold->PlusJacobian(theta_, plus_jacobian.data());
  }
  r->resize(num_rows_);
  J_theta->setZero(num_rows_, num_theta_);
  // Every entry of J_z^T is written below; the normal matrix is summed into.
  double* values = derivatives == Derivatives::kTheta ? nullptr : jacobian_t_.valuePtr();
  double* normal = nullptr;
  if (derivatives == Derivatives::kJacobianAndNormal) {
    normal = normal_.valuePtr();
    std::fill_n(normal, normal_.nonZeros(), 0.0);
    for (std::vector<double>& share : normal_shares_) std::fill(share.begin(), share.end(), 0.0);
  }

  std::atomic<bool> failed{false};
  const auto evaluate = [&](size_t first, size_t last, double* cost, double* normal_values) {
    RowMajor local;  // the block's weighted z Jacobian
    Eigen::MatrixXd gram;
    std::vector<double> residuals;
    std::vector<std::vector<double>> jacobians;
    std::vector<double*> jacobian_ptrs;
    for (size_t i = first; i < last; ++i) {
      const Block& b = blocks_[i];
      const int m = b.cost->num_residuals();
      const auto& sizes = b.cost->parameter_block_sizes();
      residuals.resize(m);
      jacobians.resize(b.parameters.size());
      jacobian_ptrs.resize(b.parameters.size());
      for (size_t p = 0; p < b.parameters.size(); ++p) {
        jacobians[p].resize(static_cast<size_t>(m) * sizes[p]);
        const bool wanted = b.z_offset[p] == kTheta || (b.z_offset[p] >= 0 && values != nullptr);
        jacobian_ptrs[p] = wanted ? jacobians[p].data() : nullptr;
      }
      if (!b.cost->Evaluate(b.parameters.data(), residuals.data(), jacobian_ptrs.data())) {
        failed = true;  // the point is unusable: its cost is infinite
        return;
      }
      const Eigen::Map<const Eigen::VectorXd> e(residuals.data(), m);
      double weight = 1.0;
      if (b.loss != nullptr) {
        double rho[3];
        b.loss->Evaluate(e.squaredNorm(), rho);
        *cost += 0.5 * rho[0];
        weight = std::sqrt(rho[1]);
      } else {
        *cost += 0.5 * e.squaredNorm();
      }
      r->segment(b.row, m) = weight * e;
      const int z_columns = static_cast<int>(b.slots.size()) / m;
      if (normal_values != nullptr) local.resize(m, z_columns);
      for (int row = 0; row < m; ++row) {
        int column = 0;
        for (size_t p = 0; p < b.parameters.size(); ++p) {
          const double* jp = jacobians[p].data() + static_cast<size_t>(row) * sizes[p];
          if (b.z_offset[p] >= 0 && values != nullptr) {
            for (int j = 0; j < sizes[p]; ++j, ++column) {
              values[b.slots[row * z_columns + column]] = weight * jp[j];
              if (normal_values != nullptr) local(row, column) = weight * jp[j];
            }
          } else if (b.z_offset[p] == kTheta) {
            for (int t = 0; t < num_theta_; ++t) {
              double sum = 0.0;
              for (int a = 0; a < ambient; ++a) sum += jp[a] * plus_jacobian(a, t);
              (*J_theta)(b.row + row, t) += weight * sum;
            }
          }
        }
      }
      if (normal_values != nullptr && z_columns > 0) {
        gram.noalias() = local.transpose() * local;
        AddGram(b, gram, normal_values);
      }
    }
  };
  // Each thread a contiguous range of blocks (their rows of r, J_theta and J_z^T are its own)
  // and its own share of the normal matrix: the first the matrix itself, the others summed in.
  std::vector<double> costs(num_threads_, 0.0);
  std::vector<std::thread> threads;
  const size_t chunk = (blocks_.size() + num_threads_ - 1) / num_threads_;
  for (int t = 0; t < num_threads_; ++t) {
    const size_t first = std::min(blocks_.size(), t * chunk);
    const size_t last = std::min(blocks_.size(), first + chunk);
    double* normal_values = normal == nullptr ? nullptr
                            : t == 0          ? normal
                                              : normal_shares_[t - 1].data();
    threads.emplace_back(evaluate, first, last, &costs[t], normal_values);
  }
  for (std::thread& t : threads) t.join();
  if (normal != nullptr) {
    for (const std::vector<double>& share : normal_shares_) {
      Eigen::Map<Eigen::VectorXd>(normal, normal_.nonZeros()) +=
          Eigen::Map<const Eigen::VectorXd>(share.data(), normal_.nonZeros());
    }
  }
  if (failed) return std::numeric_limits<double>::infinity();
  double cost = 0.0;
  for (double c : costs) cost += c;
  return cost;
}

}  // namespace railvbi
