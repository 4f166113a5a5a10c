// The page painter's strokes: the outline is what the page gets, and the stroke itself rides on
// the item only when the device keeps strokes (vector output) and the colour is a plain one.
#include <gtest/gtest.h>

#include "graphics/path_ops.h"
#include "paint/page_painter.h"

namespace sinew::paint {
namespace {

Path rect(double x, double y, double w, double h) {
  Path p;
  graphics::appendRect(p, Matrix(), x, y, w, h);
  return p;
}

struct StrokeCase {
  PagePainter painter{[](size_t) {}};
  DeviceGraphicsState state;
  Path line, outline = rect(0, 0, 10, 2);

  StrokeCase() {
    painter.resetPage();
    state.ctm = {2, 0, 0, -2, 0, 100};
    state.stroke.lineWidth = 1;
    state.deviceColor = {0, 0, 1};
    line.moveTo({0, 1});
    line.lineTo({10, 1});
  }
  const graphics::FillItem& only() const { return std::get<graphics::FillItem>(painter.page.items.at(0)); }
};

TEST(PagePainter, StrokesKeepTheirOriginOnlyWhenTheDeviceKeepsStrokes) {
  StrokeCase raster;
  raster.painter.fillStrokeOutline(raster.state, raster.outline, raster.line, raster.state.ctm);
  ASSERT_EQ(raster.painter.page.items.size(), 1u);
  EXPECT_EQ(raster.only().stroke, nullptr);

  StrokeCase vector;
  vector.painter.device.keepsStrokes = true;
  vector.painter.fillStrokeOutline(vector.state, vector.outline, vector.line, vector.state.ctm);
  ASSERT_EQ(vector.painter.page.items.size(), 1u);
  const graphics::FillItem& item = vector.only();
  EXPECT_EQ(item.path.points(), vector.outline.points());  // the rasterizer still fills the outline
  ASSERT_NE(item.stroke, nullptr);
  EXPECT_EQ(item.stroke->devicePath.points(), vector.line.points());
  EXPECT_EQ(item.stroke->ctm, vector.state.ctm);
  EXPECT_EQ(item.stroke->style.lineWidth, 1);
  EXPECT_GT(vector.painter.displayListBytes(), raster.painter.displayListBytes());
}

TEST(PagePainter, StrokesWhileCapturingAreOutlinesOnly) {
  struct Discard final : PaintCapture {
    int fills = 0;
    void fill(const Path&, graphics::FillRule, Color, const std::shared_ptr<const ClipChain>&) override { ++fills; }
  } capture;
  StrokeCase c;
  c.painter.device.keepsStrokes = true;
  c.painter.capture = &capture;
  c.painter.fillStrokeOutline(c.state, c.outline, c.line, c.state.ctm);
  EXPECT_EQ(capture.fills, 1);
  EXPECT_TRUE(c.painter.page.items.empty());
}

}  // namespace
}  // namespace sinew::paint
