// Skeletal strokes: one application of a 50,000-vertex flesh along a cubic path (a single
// stroke, stretched to the whole path), and what it costs on a page: rendering the stroke
// (apply + fill) against filling the same output paths given directly.
#include <benchmark/benchmark.h>

#include <cmath>

#include "graphics/display_list.h"
#include "raster/render.h"
#include "skeletal/apply_stroke.h"

namespace {

using sinew::graphics::FillItem;
using sinew::graphics::Page;
using sinew::graphics::Path;
using sinew::graphics::Point;
using namespace sinew::skeletal;

constexpr int kFleshVertices = 50'000;
constexpr int kWidth = 1920, kHeight = 1080;

// A closed band 1000 long and about 20 thick whose two long sides are wavy polylines of
// kFleshVertices / 2 points each.
StrokeDefinition wavyBand() {
  Path flesh;
  const int half = kFleshVertices / 2;
  for (int i = 0; i < half; ++i) {
    double x = 1000.0 * i / (half - 1);
    Point p{x, 8 + 2 * std::sin(x * 0.7)};
    if (i == 0) flesh.moveTo(p); else flesh.lineTo(p);
  }
  for (int i = half - 1; i >= 0; --i) {
    double x = 1000.0 * i / (half - 1);
    flesh.lineTo({x, -8 - 2 * std::cos(x * 0.5)});
  }
  flesh.close();
  StrokeDefinition definition;
  definition.picture.push_back(FleshItem{flesh, FillRule::NonZero, {0.2f, 0.3f, 0.6f}});
  definition.backbone0 = {0, 0};
  definition.backbone1 = {1000, 0};
  definition.thickness = 20;
  return definition;
}

// A cubic across the page; user space is device space (72 dpi, identity CTM).
Application cubicApplication() {
  Application application;
  application.path.moveTo({100, 540});
  application.path.cubicTo({600, 1060}, {1300, 20}, {1820, 540});
  application.width = WidthSpec::constant(60);
  return application;
}

const StrokeLibrary& library() {
  static const StrokeLibrary instance = [] {
    StrokeLibrary l;
    l.define("band", wavyBand());
    return l;
  }();
  return instance;
}

std::vector<FleshItem> applyOnce(size_t* segments = nullptr) {
  Budget budget;
  std::vector<FleshItem> out;
  if (applyStroke(library(), "band", cubicApplication(), budget, out) != StrokeError::None) {
    out.clear();
  }
  if (segments) *segments = budget.segments;
  return out;
}

Page pageOf(const std::vector<FleshItem>& items) {
  Page page;
  page.widthPixels = kWidth;
  page.heightPixels = kHeight;
  for (const FleshItem& item : items) page.items.push_back(FillItem{item.path, item.rule, item.color, 0});
  return page;
}

void BM_ApplyStroke(benchmark::State& state) {
  size_t segments = 0;
  for (auto _ : state) {
    auto items = applyOnce(&segments);
    benchmark::DoNotOptimize(items.data());
  }
  state.SetItemsProcessed(state.iterations() * kFleshVertices);  // flesh vertices mapped
  state.counters["out_segments"] = static_cast<double>(segments);
  if (applyOnce().empty()) state.SkipWithError("applyStroke failed");
}

// The whole skeletal stroke on a page: apply, then fill the output.
void BM_SkeletalStrokeRendered(benchmark::State& state) {
  sinew::raster::RenderOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto image = sinew::raster::renderPage(pageOf(applyOnce()), options);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.SetItemsProcessed(state.iterations() * kFleshVertices);
}

// The same output paths, computed once beforehand and only filled.
void BM_OutputPathsFilled(benchmark::State& state) {
  const Page page = pageOf(applyOnce());
  sinew::raster::RenderOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto image = sinew::raster::renderPage(page, options);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.SetItemsProcessed(state.iterations() * kFleshVertices);
}

}  // namespace

BENCHMARK(BM_ApplyStroke)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_SkeletalStrokeRendered)->ArgName("threads")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_OutputPathsFilled)->ArgName("threads")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
