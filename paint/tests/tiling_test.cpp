// Tiling: which cells a painted area meets, where each cell's tile lands (the phase set by the
// pattern matrix), clipping by the painted path, the cell limit, and the page painter's
// accounting.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "graphics/path_ops.h"
#include "paint/tiling.h"

namespace sinew::paint {
namespace {

Path rect(double x, double y, double w, double h) {
  Path p;
  graphics::appendRect(p, Matrix(), x, y, w, h);
  return p;
}

// A 10 x 10 cell whose tile is a 5 x 5 square at the cell's origin, placed by `matrix`.
TilePattern squares(const Matrix& matrix) {
  TilePattern p;
  p.bbox[2] = p.bbox[3] = 10;
  p.xStep = p.yStep = 10;
  p.matrix = matrix;
  TileItem item;
  item.path = rect(0, 0, 5, 5).transformed(matrix);
  item.color = {1, 0, 0};
  p.setTile({item});
  return p;
}

struct Recorded {
  Point lo, hi;
  Color color;
  std::shared_ptr<const ClipChain> clip;
};

class Recorder final : public PaintCapture {
 public:
  std::vector<Recorded> fills;
  void fill(const Path& path, graphics::FillRule, Color color, const std::shared_ptr<const ClipChain>& clip) override {
    Recorded r{{}, {}, color, clip};
    path.bounds(r.lo, r.hi);
    fills.push_back(r);
  }
};

TEST(Tiling, CellRangeCoversEveryTouchingCell) {
  int64_t first, last;
  ASSERT_TRUE(tileCellRange(0, 30, 0, 10, 10, first, last));
  EXPECT_EQ(first, -1);
  EXPECT_EQ(last, 3);
  ASSERT_TRUE(tileCellRange(0, 30, 0, 10, -10, first, last));  // a negative step walks back
  EXPECT_EQ(first, -3);
  EXPECT_EQ(last, 1);
  EXPECT_THROW(tileCellRange(0, 1e300, 0, 10, 1e-300, first, last), PaintLimitExceeded);
}

TEST(Tiling, TilesFollowThePatternMatrixPhase) {
  PagePainter painter([](size_t) {});
  painter.device.widthPixels = painter.device.heightPixels = 100;
  painter.resetPage();
  Recorder recorder;
  painter.capture = &recorder;
  TilePattern pattern = squares(Matrix::translation(3, 4));
  DeviceGraphicsState state;
  state.color.family = ColorSpaceFamily::Pattern;
  paintTiled(painter, pattern, state, rect(20, 20, 30, 20), graphics::FillRule::NonZero);
  ASSERT_FALSE(recorder.fills.empty());
  std::set<std::pair<double, double>> origins;
  for (const Recorded& r : recorder.fills) {
    EXPECT_DOUBLE_EQ(std::fmod(r.lo.x - 3, 10), 0) << r.lo.x;
    EXPECT_DOUBLE_EQ(std::fmod(r.lo.y - 4, 10), 0) << r.lo.y;
    EXPECT_EQ(r.color, (Color{1, 0, 0}));
    ASSERT_NE(r.clip, nullptr);  // clipped by the painted path
    EXPECT_EQ(r.clip->parent, nullptr);
    origins.insert({r.lo.x, r.lo.y});
  }
  // Cells with origins from x = 13 to 43 and y = 14 to 34 reach the painted box [20, 50] x [20, 40].
  EXPECT_TRUE(origins.count({13, 14}));
  EXPECT_TRUE(origins.count({43, 34}));
  EXPECT_FALSE(origins.count({53, 44}));
  EXPECT_EQ(origins.size(), 4u * 3u);
  EXPECT_EQ(origins.size(), recorder.fills.size());
}

TEST(Tiling, UncolouredPatternsPaintInTheTint) {
  PagePainter painter([](size_t) {});
  painter.device.widthPixels = painter.device.heightPixels = 50;
  painter.resetPage();
  TilePattern pattern = squares(Matrix());
  pattern.paintType = 2;
  DeviceGraphicsState state;
  state.color.family = ColorSpaceFamily::Pattern;
  state.deviceColor = {0, 0, 1};
  paintTiled(painter, pattern, state, rect(0, 0, 20, 20), graphics::FillRule::NonZero);
  ASSERT_FALSE(painter.page.items.empty());
  for (const auto& item : painter.page.items)
    EXPECT_EQ(std::get<graphics::FillItem>(item).color, (Color{0, 0, 1}));
}

TEST(Tiling, TilesReachingOutsideTheBBoxAreClippedToTheCell) {
  TilePattern pattern = squares(Matrix());
  EXPECT_TRUE(pattern.tileInsideBBox);
  TileItem wide;
  wide.path = rect(0, 0, 15, 5);
  pattern.setTile({wide});
  EXPECT_FALSE(pattern.tileInsideBBox);
  PagePainter painter([](size_t) {});
  painter.device.widthPixels = painter.device.heightPixels = 50;
  painter.resetPage();
  Recorder recorder;
  painter.capture = &recorder;
  DeviceGraphicsState state;
  paintTiled(painter, pattern, state, rect(0, 0, 20, 20), graphics::FillRule::NonZero);
  ASSERT_FALSE(recorder.fills.empty());
  for (const Recorded& r : recorder.fills) {
    ASSERT_NE(r.clip, nullptr);
    ASSERT_NE(r.clip->parent, nullptr);  // the cell box, on top of the painted path
    Point lo, hi;
    r.clip->path.bounds(lo, hi);
    EXPECT_DOUBLE_EQ(hi.x - lo.x, 10);
  }
}

TEST(Tiling, TooManyCellsIsALimit) {
  PagePainter painter([](size_t) {});
  painter.device.widthPixels = painter.device.heightPixels = 10000;
  painter.resetPage();
  TilePattern pattern = squares(Matrix::scaling(0.001, 0.001));
  DeviceGraphicsState state;
  EXPECT_THROW(paintTiled(painter, pattern, state, rect(0, 0, 10000, 10000), graphics::FillRule::NonZero),
               PaintLimitExceeded);
}

TEST(PagePainter, CountsTheDisplayListAgainstTheBudget) {
  size_t asked = 0;
  PagePainter painter([&](size_t bytes) {
    asked = bytes;
    if (bytes > 2000) throw std::runtime_error("over budget");
  });
  painter.resetPage();
  DeviceGraphicsState state;
  painter.fillPath(state, rect(0, 0, 10, 10), graphics::FillRule::NonZero);
  EXPECT_EQ(painter.page.items.size(), 1u);
  EXPECT_EQ(asked, painter.displayListBytes());
  Path big;
  for (int i = 0; i < 100; ++i) graphics::appendRect(big, Matrix(), i, 0, 1, 1);
  EXPECT_THROW(painter.fillPath(state, big, graphics::FillRule::NonZero), std::runtime_error);
  EXPECT_EQ(painter.page.items.size(), 1u);  // nothing appended past the budget
}

TEST(PagePainter, SharesClipNodesAcrossFills) {
  PagePainter painter([](size_t) {});
  painter.resetPage();
  auto clip = std::make_shared<ClipChain>();
  clip->path = rect(0, 0, 5, 5);
  auto inner = std::make_shared<ClipChain>();
  inner->parent = clip;
  inner->path = rect(1, 1, 2, 2);
  painter.fillPathWithColor(inner, rect(0, 0, 10, 10), graphics::FillRule::NonZero, {});
  painter.fillPathWithColor(clip, rect(0, 0, 10, 10), graphics::FillRule::NonZero, {});
  ASSERT_EQ(painter.page.items.size(), 2u);
  auto first = std::get<graphics::FillItem>(painter.page.items[0]).clip;
  auto second = std::get<graphics::FillItem>(painter.page.items[1]).clip;
  EXPECT_EQ(painter.page.clips[first].parent, second);  // the outer clip interned once
}

}  // namespace
}  // namespace sinew::paint
