#ifndef RAILVBI_CORE_MATRIX_POOL_H_
#define RAILVBI_CORE_MATRIX_POOL_H_

#include <Eigen/Core>
#include <mutex>
#include <vector>

namespace railvbi {

// Large matrices kept for reuse instead of freed: fresh memory costs a page fault per 4 KB
// touched (about 12 us each on a virtual machine), which for the calibrator's inner matrices
// (tens to hundreds of MB, allocated for every solve) outweighed the work done in them.
// Thread-safe; holds at most `capacity` matrices.
class MatrixPool {
 public:
  explicit MatrixPool(size_t capacity) : capacity_(capacity) {}

  // A rows x cols matrix, its entries unset: a returned one of that size if there is one.
  Eigen::MatrixXd Take(Eigen::Index rows, Eigen::Index cols) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto it = spare_.begin(); it != spare_.end(); ++it) {
        if (it->rows() == rows && it->cols() == cols) {
          Eigen::MatrixXd m = std::move(*it);
          spare_.erase(it);
          return m;
        }
      }
    }
    return Eigen::MatrixXd(rows, cols);
  }

  // Keeps `m` for a later Take (or frees it when the pool is full).
  void Return(Eigen::MatrixXd&& m) {
    if (m.size() == 0) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (spare_.size() < capacity_) spare_.push_back(std::move(m));
  }

  // How many matrices it holds.
  size_t num_spare() {
    std::lock_guard<std::mutex> lock(mutex_);
    return spare_.size();
  }

 private:
  const size_t capacity_;
  std::mutex mutex_;
  std::vector<Eigen::MatrixXd> spare_;
};

}  // namespace railvbi

#endif  // RAILVBI_CORE_MATRIX_POOL_H_
