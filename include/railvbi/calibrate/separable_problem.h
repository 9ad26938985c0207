#ifndef RAILVBI_CALIBRATE_SEPARABLE_PROBLEM_H_
#define RAILVBI_CALIBRATE_SEPARABLE_PROBLEM_H_

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <map>
#include <vector>

namespace railvbi {

// A ceres::Problem seen as r(z, theta) for variable projection: z is every non-constant
// parameter block but theta (stacked in the problem's block order), theta one block in its
// tangent space (the free parameters of a SubsetManifold). Linearize() evaluates the residual
// blocks directly into fixed sparsity patterns of J_z^T and of J_z^T J_z (no per-call structure
// building, which made ceres::Problem::Evaluate cost seconds on three crossings).
class SeparableProblem {
 public:
  using SparseMatrix = Eigen::SparseMatrix<double>;

  // Linearize() evaluates the residual blocks on `num_threads` threads (<= 0: the hardware's).
  SeparableProblem(ceres::Problem* problem, double* theta, int num_threads = 0);

  int num_threads() const { return num_threads_; }

  int num_inner() const { return num_inner_; }
  int num_theta() const { return num_theta_; }
  // No robust loss: the residuals are linear in z.
  bool linear_in_z() const { return linear_in_z_; }

  // The index in z of a scalar inside an inner block; -1 when it is not in one.
  int ZIndexOf(const double* value) const;

  Eigen::VectorXd GetZ() const;
  void SetZ(const Eigen::VectorXd& z);
  Eigen::VectorXd GetTheta() const;
  void SetTheta(const Eigen::VectorXd& theta);
  // theta moved by a step in the tangent space.
  Eigen::VectorXd ThetaPlus(const Eigen::VectorXd& theta, const Eigen::VectorXd& step) const;

  enum class Derivatives {
    kTheta,              // J_theta only (the z derivatives are not evaluated)
    kJacobianAndNormal,  // and J_z^T and J_z^T J_z
  };
  // The residuals and J_theta (dense, tangent) at the blocks' current values, and as asked J_z
  // transposed (column i: row i of J_z) and the lower triangle of J_z^T J_z, each into its
  // fixed pattern here (jacobian_t(), normal()); returns the cost. The normal matrix is summed
  // residual block by residual block (each block's small dense Gram matrix): CHOLMOD
  // factorizes it twice as fast as it forms and factorizes J_z^T J_z from J_z^T itself. A
  // robust loss is applied as iteratively reweighted least squares: residual and Jacobian rows
  // scaled by sqrt(rho'(|r|^2)). Infinite when a residual block cannot be evaluated (the caller
  // treats the point as unusable).
  double Linearize(Eigen::VectorXd* r, Eigen::MatrixXd* J_theta, Derivatives derivatives);
  // As last evaluated; their patterns (values zero) before.
  const SparseMatrix& jacobian_t() const { return jacobian_t_; }
  const SparseMatrix& normal() const { return normal_; }

 private:
  struct Block {  // one residual block
    const ceres::CostFunction* cost;
    const ceres::LossFunction* loss;
    std::vector<double*> parameters;
    std::vector<int> z_offset;  // per parameter block: offset in z, -1 theta, -2 constant
    int row;                    // first residual row
    // Per residual row: the positions in J_z^T's value array of the block's z entries, in the
    // order of the concatenated local Jacobian columns.
    std::vector<int> slots;
    // The block's z parameter blocks' first columns in its local Jacobian (-1 for the others).
    std::vector<int> local_column;
    // The pairs of its z parameter blocks that meet in the normal matrix's lower triangle.
    struct NormalPair {
      int column_block, row_block;  // indices into `parameters`, column_block's z offset lower
      int prefix;                   // where row_block's rows start below column_block's own
    };
    std::vector<NormalPair> normal_pairs;
  };
  // Adds the block's Gram matrix G (its local z columns) into the normal matrix's `values`.
  void AddGram(const Block& b, const Eigen::MatrixXd& G, double* values) const;

  ceres::Problem* problem_;
  double* theta_;
  std::vector<double*> inner_;
  std::map<const double*, int> inner_offset_;  // block start -> offset in z
  std::vector<Block> blocks_;
  int num_inner_ = 0, num_theta_ = 0, num_rows_ = 0;
  bool linear_in_z_ = true;
  SparseMatrix jacobian_t_;  // J_z^T
  SparseMatrix normal_;      // J_z^T J_z's lower triangle
  int num_threads_;
  // The other threads' shares of the normal matrix, summed into it after (kept between calls:
  // fresh memory costs page faults that cost as much as the sums).
  std::vector<std::vector<double>> normal_shares_;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_SEPARABLE_PROBLEM_H_
