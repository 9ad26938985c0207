// MatrixPool hands back a returned matrix of the asked size (its memory, not a new one), a new
// one otherwise, and keeps no more than its capacity.

#include "railvbi/core/matrix_pool.h"

#include <gtest/gtest.h>

namespace railvbi {
namespace {

TEST(MatrixPool, ReusesAReturnedMatrixOfTheSameSize) {
  MatrixPool pool(2);
  Eigen::MatrixXd a = pool.Take(30, 40);
  EXPECT_EQ(a.rows(), 30);
  EXPECT_EQ(a.cols(), 40);
  const double* memory = a.data();
  pool.Return(std::move(a));
  const Eigen::MatrixXd other_shape = pool.Take(40, 30);  // a new matrix
  EXPECT_NE(other_shape.data(), memory);
  const Eigen::MatrixXd same_shape = pool.Take(30, 40);  // the returned one
  EXPECT_EQ(same_shape.data(), memory);
  const Eigen::MatrixXd again = pool.Take(30, 40);  // taken already: a new one
  EXPECT_NE(again.data(), memory);
}

TEST(MatrixPool, KeepsAtMostItsCapacity) {
  MatrixPool pool(1);
  Eigen::MatrixXd a = pool.Take(8, 8), b = pool.Take(8, 8);
  const double* kept = a.data();
  pool.Return(std::move(a));
  pool.Return(std::move(b));  // the pool is full: freed
  EXPECT_EQ(pool.num_spare(), 1u);
  const Eigen::MatrixXd taken = pool.Take(8, 8);
  EXPECT_EQ(taken.data(), kept);
  EXPECT_EQ(pool.num_spare(), 0u);
}

}  // namespace
}  // namespace railvbi
