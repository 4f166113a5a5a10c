#include "skeletal/skeleton.h"

#include <gtest/gtest.h>

namespace sinew::skeletal {
namespace {

TEST(Skeleton, StraightLineMapsArcLengthAndOffset) {
  Path path;
  path.moveTo({10, 20});
  path.lineTo({110, 20});
  auto skeletons = Skeleton::fromPath(path, {});
  ASSERT_EQ(skeletons.size(), 1u);
  EXPECT_DOUBLE_EQ(skeletons[0].length(), 100);
  Point p = skeletons[0].map(25, 3);
  EXPECT_DOUBLE_EQ(p.x, 35);
  EXPECT_DOUBLE_EQ(p.y, 23);
}

}  // namespace
}  // namespace sinew::skeletal
