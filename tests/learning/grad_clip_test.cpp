#include "learning/nn/grad_clip.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace ssl::learning {
namespace {

TEST(ClipByGlobalNorm, ScalesOnlyAboveTheLimit) {
  std::vector<float> g = {30.0f, 40.0f};  // norm 50
  EXPECT_DOUBLE_EQ(clip_by_global_norm<float>(g, 40.0), 50.0);
  EXPECT_FLOAT_EQ(g[0], 24.0f);
  EXPECT_FLOAT_EQ(g[1], 32.0f);
  std::vector<float> small = {3.0f, 4.0f};
  EXPECT_DOUBLE_EQ(clip_by_global_norm<float>(small, 40.0), 5.0);
  EXPECT_FLOAT_EQ(small[0], 3.0f);
}

TEST(ClipByGlobalNorm, ReportsANonFiniteNormWithoutScaling) {
  std::vector<float> g = {1.0f, std::numeric_limits<float>::quiet_NaN()};
  EXPECT_TRUE(std::isnan(clip_by_global_norm<float>(g, 40.0)));
  EXPECT_FLOAT_EQ(g[0], 1.0f);
}

}  // namespace
}  // namespace ssl::learning
