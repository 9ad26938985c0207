#include "railvbi/calibrate/theta_layout.h"

#include <gtest/gtest.h>

#include <vector>

namespace railvbi {
namespace {

TEST(ThetaLayout, WithoutPerCrossingParametersIsOneSharedBlock) {
  const ThetaLayout layout(3, {});
  EXPECT_EQ(layout.size(), kNumModelParameters);
  EXPECT_EQ(layout.Index(kBodyMassMc, 2), kBodyMassMc);
  const std::vector<CalibratedParameter> free = layout.Free({kModulusE, kSpringK});
  ASSERT_EQ(free.size(), 2u);  // in index order, not in the order asked
  EXPECT_EQ(free[0].Name(), "k");
  EXPECT_EQ(free[1].Name(), "E");
}

TEST(ThetaLayout, PerCrossingEntriesFollowTheSharedOnes) {
  const ThetaLayout layout(2, {kBodyMassMc});
  EXPECT_EQ(layout.size(), 3 * kNumModelParameters);
  EXPECT_TRUE(layout.per_crossing(kBodyMassMc));
  EXPECT_FALSE(layout.per_crossing(kSpringK));
  EXPECT_EQ(layout.Index(kSpringK, 1), kSpringK);
  EXPECT_EQ(layout.Index(kBodyMassMc, 0), kNumModelParameters + kBodyMassMc);
  EXPECT_EQ(layout.Index(kBodyMassMc, 1), 2 * kNumModelParameters + kBodyMassMc);

  std::vector<double> theta(layout.size());
  for (int i = 0; i < layout.size(); ++i) theta[i] = 0.01 * i;
  const ParameterVector second = layout.Effective(theta.data(), 1);
  EXPECT_DOUBLE_EQ(second(kSpringK), theta[kSpringK]);
  EXPECT_DOUBLE_EQ(second(kBodyMassMc), theta[2 * kNumModelParameters + kBodyMassMc]);

  const std::vector<CalibratedParameter> free = layout.Free({kSpringK, kBodyMassMc, kModulusE});
  std::vector<std::string> names;
  for (const CalibratedParameter& p : free) names.push_back(p.Name());
  EXPECT_EQ(names, (std::vector<std::string>{"k", "E", "mc[1]", "mc[2]"}));
  EXPECT_EQ(layout.Index(free[0]), kSpringK);
  EXPECT_EQ(layout.Index(free[3]), 2 * kNumModelParameters + kBodyMassMc);
  // Index order: what a SubsetManifold's tangent space follows.
  for (size_t i = 1; i < free.size(); ++i) {
    EXPECT_LT(layout.Index(free[i - 1]), layout.Index(free[i]));
  }
}

}  // namespace
}  // namespace railvbi
