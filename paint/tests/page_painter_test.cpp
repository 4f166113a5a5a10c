// The page painter's strokes: the outline is what the page gets, and the stroke itself rides on
// the item only when the device keeps strokes (vector output) and the colour is a plain one.
// Fills that paint a gradient band by band are marked as its bands.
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

// pdftops paints shadings as fills a colour step apart (axialSH, radialSH), then the extensions.
struct GradientCase {
  PagePainter painter{[](size_t) {}};
  DeviceGraphicsState state;
  GradientCase() { painter.resetPage(); }
  void fill(float red) {
    state.deviceColor = {red, 0, 0};
    painter.fillPath(state, rect(red * 100, 0, 1, 1), graphics::FillRule::NonZero);
  }
  std::vector<graphics::GradientBand> bands() const {
    std::vector<graphics::GradientBand> out;
    for (const auto& item : painter.page.items) out.push_back(std::get<graphics::FillItem>(item).gradientBand);
    return out;
  }
};
using graphics::GradientBand;

TEST(PagePainter, FillsAColourStepApartAreTheBandsOfAGradient) {
  GradientCase c;
  for (float red : {0.3f, 0.3f, 0.5f, 0.504f, 0.504f, 0.508f, 0.7f, 0.5f, 0.516f, 0.9f}) c.fill(red);
  // One colour twice is two shapes; then bands (a colour repeated within them too) up to a step
  // too big (0.7), which begins a new run, and so does the next (0.5): a gradient again.
  EXPECT_EQ(c.bands(), (std::vector{GradientBand::None, GradientBand::None, GradientBand::First,
                                    GradientBand::Next, GradientBand::Next, GradientBand::Next,
                                    GradientBand::None, GradientBand::First, GradientBand::Next,
                                    GradientBand::None}));
  // A fill near the first band's colour (pdftops' extension at the start) or the growing end's
  // is one of the bands.
  GradientCase extended;
  for (float red : {0.5f, 0.55f, 0.6f, 0.65f, 0.5f, 0.7f, 0.9f}) extended.fill(red);
  EXPECT_EQ(extended.bands(), (std::vector{GradientBand::First, GradientBand::Next, GradientBand::Next,
                                           GradientBand::Next, GradientBand::Next, GradientBand::Next,
                                           GradientBand::None}));
}

TEST(PagePainter, StrokesClipsAndShadingsEndAGradient) {
  GradientCase c;
  c.fill(0.5f);
  c.painter.fillStrokeOutline(c.state, rect(0, 0, 1, 1), rect(0, 0, 1, 1), c.state.ctm);
  c.fill(0.504f);  // after a stroke: a new run
  c.fill(0.508f);
  auto clip = std::make_shared<ClipChain>();
  clip->path = rect(0, 0, 50, 50);
  c.state.clip = clip;
  c.fill(0.512f);  // under another clip
  c.painter.fillPathWithColor(clip, rect(0, 0, 1, 1), graphics::FillRule::NonZero, {0.516f, 0, 0});
  c.fill(0.52f);  // after a shading's own band
  EXPECT_EQ(c.bands(), (std::vector{GradientBand::None, GradientBand::None, GradientBand::First,
                                    GradientBand::Next, GradientBand::None, GradientBand::None,
                                    GradientBand::None}));
}

}  // namespace
}  // namespace sinew::paint
