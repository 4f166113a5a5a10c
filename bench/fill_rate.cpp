// Fill rate of the rasterizer: many small antialiased paths on a 1920x1080 page through
// raster::renderPage, on one thread and on all cores. Reports items/s and covered pixels/s
// (the sum of the shapes' exact areas), to set against the memory bandwidth limit: at about
// 40 GB/s per core, reading and writing 4-byte RGBA pixels bounds a blend at ~5 Gpixel/s.
// Rates are per second of process CPU time (all threads), so a loaded machine, where wall time
// includes waiting for a core, still gives comparable numbers; the Time column is wall time.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>

#include "graphics/display_list.h"
#include "raster/render.h"

namespace {

using sinew::graphics::Color;
using sinew::graphics::FillItem;
using sinew::graphics::Page;
using sinew::graphics::Path;
using sinew::graphics::Point;

constexpr int kWidth = 1920, kHeight = 1080;

// A small deterministic generator so every run draws the same page.
struct Lcg {
  uint64_t state = 0x9E3779B97F4A7C15ull;
  double next() {  // [0, 1)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  }
};

Path triangle(Point centre, double radius, double turn) {
  Path path;
  for (int k = 0; k < 3; ++k) {
    double a = turn + k * 2.0 * M_PI / 3.0;
    Point p{centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)};
    if (k == 0) path.moveTo(p); else path.lineTo(p);
  }
  path.close();
  return path;
}

// A circle as four cubics (the usual kappa = 0.5523 approximation).
Path circle(Point c, double r) {
  const double k = 0.5522847498 * r;
  Path path;
  path.moveTo({c.x + r, c.y});
  path.cubicTo({c.x + r, c.y + k}, {c.x + k, c.y + r}, {c.x, c.y + r});
  path.cubicTo({c.x - k, c.y + r}, {c.x - r, c.y + k}, {c.x - r, c.y});
  path.cubicTo({c.x - r, c.y - k}, {c.x - k, c.y - r}, {c.x, c.y - r});
  path.cubicTo({c.x + k, c.y - r}, {c.x + r, c.y - k}, {c.x + r, c.y});
  path.close();
  return path;
}

// `count` shapes, half triangles, half circles, of radius 4..20 px; returns the covered area.
double buildPage(Page& page, int count, bool circles, bool triangles) {
  page.widthPixels = kWidth;
  page.heightPixels = kHeight;
  Lcg random;
  double area = 0;
  for (int i = 0; i < count; ++i) {
    Point centre{random.next() * kWidth, random.next() * kHeight};
    double radius = 4 + 16 * random.next();
    Color color{static_cast<float>(random.next()), static_cast<float>(random.next()),
                static_cast<float>(random.next())};
    bool useCircle = circles && (!triangles || i % 2 == 1);
    if (useCircle) {
      page.items.push_back(FillItem{circle(centre, radius), {}, color, 0});
      area += M_PI * radius * radius;
    } else {
      page.items.push_back(FillItem{triangle(centre, radius, random.next() * M_PI), {}, color, 0});
      area += 3.0 * std::sqrt(3.0) / 4.0 * radius * radius;
    }
  }
  return area;
}

// Args: shape count, threads (0 = all cores), shapes (0 mixed, 1 triangles, 2 circles).
void BM_SmallPaths(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const int shapes = static_cast<int>(state.range(2));
  Page page;
  const double area = buildPage(page, count, shapes != 1, shapes != 2);
  sinew::raster::RenderOptions options;
  options.threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    auto image = sinew::raster::renderPage(page, options);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.SetItemsProcessed(state.iterations() * count);
  state.counters["covered_px/s"] =
      benchmark::Counter(area * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["page_px/s"] =
      benchmark::Counter(double(kWidth) * kHeight * state.iterations(), benchmark::Counter::kIsRate);
}

// An empty page: the cost of allocating and clearing the canvas, the floor under every render.
void BM_EmptyPage(benchmark::State& state) {
  Page page;
  page.widthPixels = kWidth;
  page.heightPixels = kHeight;
  sinew::raster::RenderOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto image = sinew::raster::renderPage(page, options);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.SetBytesProcessed(state.iterations() * int64_t(kWidth) * kHeight * 4);
}

}  // namespace

BENCHMARK(BM_EmptyPage)->ArgName("threads")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK(BM_SmallPaths)
    ->ArgNames({"items", "threads", "shapes"})
    ->Args({20000, 1, 0})
    ->Args({20000, 0, 0})
    ->Args({20000, 1, 1})
    ->Args({20000, 1, 2})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
