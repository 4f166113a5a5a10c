// Bounding boxes marked "gs" come from Ghostscript 10.00.0 (gs -q -dNODISPLAY), from
//   [1 0 0 1 0 0] setmatrix false setstrokeadjust <path and parameters> strokepath pathbbox
// (under a CTM: gsave <ctm> concat <path> strokepath [1 0 0 1 0 0] setmatrix pathbbox).
// Areas are worked out by hand from the geometry.
#include "graphics/stroke.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "graphics/arc.h"
#include "graphics/flatten.h"
#include "graphics/measure.h"

namespace sinew::graphics {
namespace {

constexpr double kTolerance = 0.01;

Path polyline(std::initializer_list<Point> points, bool closed = false) {
  Path path;
  bool first = true;
  for (Point p : points) {
    if (first) path.moveTo(p);
    else path.lineTo(p);
    first = false;
  }
  if (closed) path.close();
  return path;
}

StrokeStyle style(double width, LineCap cap, LineJoin join = LineJoin::Miter) {
  StrokeStyle s;
  s.lineWidth = width;
  s.cap = cap;
  s.join = join;
  return s;
}

double area(const Path& outline) { return filledArea(outline, FillRule::NonZero, kTolerance); }

struct Box {
  double x0, y0, x1, y1;
};

void expectBounds(const Path& outline, Box expected, double slack) {
  Point min, max;
  ASSERT_TRUE(outline.bounds(min, max));
  EXPECT_NEAR(min.x, expected.x0, slack);
  EXPECT_NEAR(min.y, expected.y0, slack);
  EXPECT_NEAR(max.x, expected.x1, slack);
  EXPECT_NEAR(max.y, expected.y1, slack);
}

// Every piece of an outline must be oriented the same way for the nonzero union to be right.
void expectPositivePieces(const Path& outline) {
  std::vector<Point> piece;
  auto check = [&] {
    double twice = 0;
    for (size_t i = 0; i < piece.size(); ++i) twice += cross(piece[i], piece[(i + 1) % piece.size()]);
    EXPECT_GT(twice, 0);
    piece.clear();
  };
  forEachSegment(outline, [&](Verb v, const Point* p) {
    if (v == Verb::Move || v == Verb::Line) piece.push_back(p[0]);
    if (v == Verb::Close) check();
    ASSERT_NE(v, Verb::Cubic);
  });
  EXPECT_TRUE(piece.empty());
}

TEST(Stroke, CapsOfAStraightLine) {
  Path line = polyline({{0, 0}, {100, 0}});
  Path butt = strokeOutline(line, style(10, LineCap::Butt), {}, kTolerance);
  Path round = strokeOutline(line, style(10, LineCap::Round), {}, kTolerance);
  Path square = strokeOutline(line, style(10, LineCap::Square), {}, kTolerance);
  EXPECT_NEAR(area(butt), 1000, 0.01);
  EXPECT_NEAR(area(round), 1000 + M_PI * 25, 0.3);
  EXPECT_NEAR(area(square), 1100, 0.01);
  expectBounds(butt, {0, -5, 100, 5}, 1e-9);      // gs [0.0 -5.0 100.0 5.0]
  expectBounds(round, {-5, -5, 105, 5}, 0.01);    // gs [-5.0 -5.0 105.0 5.0]
  expectBounds(square, {-5, -5, 105, 5}, 1e-9);   // gs [-5.0 -5.0 105.0 5.0]
  expectPositivePieces(round);
}

TEST(Stroke, JoinsAtARightAngle) {
  Path corner = polyline({{0, 0}, {100, 0}, {100, 100}});
  Path miter = strokeOutline(corner, style(10, LineCap::Butt, LineJoin::Miter), {}, kTolerance);
  Path bevel = strokeOutline(corner, style(10, LineCap::Butt, LineJoin::Bevel), {}, kTolerance);
  Path round = strokeOutline(corner, style(10, LineCap::Butt, LineJoin::Round), {}, kTolerance);
  // Two 100 x 10 bars overlapping in a 5 x 5 square, plus the outer corner piece.
  EXPECT_NEAR(area(miter), 2000, 0.05);
  EXPECT_NEAR(area(bevel), 1975 + 12.5, 0.05);
  EXPECT_NEAR(area(round), 1975 + 25 * M_PI / 4, 0.1);
  expectBounds(miter, {0, -5, 105, 100}, 1e-9);  // gs [0.0 -5.0 105.0 100.0]
}

TEST(Stroke, MiterLimitTurnsSharpMitersIntoBevels) {
  Path sharp = polyline({{0, 0}, {100, 0}, {0, 20}});
  StrokeStyle s = style(10, LineCap::Butt, LineJoin::Miter);
  // gs, miter limit 10: [-0.98046875 -5.0 100.980469 24.9023438]
  expectBounds(strokeOutline(sharp, s, {}, kTolerance), {-0.98046875, -5.0, 100.980469, 24.9023438}, 0.01);
  s.miterLimit = 100;
  // gs, miter limit 100: [-0.98046875 -5.0 150.492188 24.9023438]
  expectBounds(strokeOutline(sharp, s, {}, kTolerance), {-0.98046875, -5.0, 150.492188, 24.9023438}, 0.01);
}

TEST(Stroke, ClosedSubpathsHaveJoinsAndNoCaps) {
  Path square = polyline({{0, 0}, {50, 0}, {50, 50}, {0, 50}}, true);
  Path closed = strokeOutline(square, style(10, LineCap::Square), {}, kTolerance);
  EXPECT_NEAR(area(closed), 60 * 60 - 40 * 40, 0.05);
  expectBounds(closed, {-5, -5, 55, 55}, 1e-9);  // gs [-5.0 -5.0 55.0 55.0]
  // The same square drawn back to its start without closepath: butt ends leave out one corner.
  Path open = polyline({{0, 0}, {50, 0}, {50, 50}, {0, 50}, {0, 0}});
  Path opened = strokeOutline(open, style(10, LineCap::Butt), {}, kTolerance);
  EXPECT_NEAR(area(opened), 2000 - 25, 0.05);
  expectBounds(opened, {-5, -5, 55, 55}, 1e-9);  // gs [-5.0 -5.0 55.0 55.0]
}

TEST(Stroke, DegenerateSubpaths) {
  Path point = polyline({{10, 10}, {10, 10}});
  Path dot = strokeOutline(point, style(10, LineCap::Round), {}, kTolerance);
  EXPECT_NEAR(area(dot), 25 * M_PI, 0.3);  // inscribed polygon, chords within 0.01
  expectBounds(dot, {5, 5, 15, 15}, 0.01);  // gs [5.0 5.0 15.0 15.0]
  // gs 10 paints nothing for square and butt caps here, as the PLRM says.
  EXPECT_TRUE(strokeOutline(point, style(10, LineCap::Square), {}, kTolerance).empty());
  EXPECT_TRUE(strokeOutline(point, style(10, LineCap::Butt), {}, kTolerance).empty());
  // 10 10 moveto closepath: a dot too (gs [5.0 5.0 15.0 15.0]); a lone moveto: nothing.
  Path closedPoint;
  closedPoint.moveTo({10, 10});
  closedPoint.close();
  expectBounds(strokeOutline(closedPoint, style(10, LineCap::Round), {}, kTolerance), {5, 5, 15, 15}, 0.01);
  Path lone;
  lone.moveTo({10, 10});
  EXPECT_TRUE(strokeOutline(lone, style(10, LineCap::Round), {}, kTolerance).empty());
}

TEST(Stroke, NonUniformScaleAndSkew) {
  // [3 0 0 1 0 0] concat 0 0 moveto 10 10 lineto 4 setlinewidth 2 setlinecap
  // gs [-8.484375 -2.828125 38.484375 12.828125]
  Matrix stretch = Matrix::scaling(3, 1);
  Path diagonal = polyline({{0, 0}, {30, 10}});  // device space
  Path square = strokeOutline(diagonal, style(4, LineCap::Square), stretch, kTolerance);
  expectBounds(square, {-8.484375, -2.828125, 38.484375, 12.828125}, 0.01);
  // In user space the stroke is (sqrt(200) + 4) x 4; the CTM scales areas by 3.
  EXPECT_NEAR(area(square), 3 * (std::sqrt(200.0) + 4) * 4, 0.05);
  // [1 0 1 1 0 0] concat 0 0 moveto 0 10 lineto 4 setlinewidth: gs [-2.0 0.0 12.0 10.0]
  Matrix skew{1, 0, 1, 1, 0, 0};
  Path vertical = polyline({{0, 0}, {10, 10}});
  Path skewed = strokeOutline(vertical, style(4, LineCap::Butt), skew, kTolerance);
  expectBounds(skewed, {-2, 0, 12, 10}, 1e-9);
  EXPECT_NEAR(area(skewed), 40, 0.01);
  // A round dot becomes an ellipse of semi-axes 6 and 2.
  Path point = polyline({{30, 30}, {30, 30}});
  Path ellipse = strokeOutline(point, style(4, LineCap::Round), stretch, kTolerance);
  EXPECT_NEAR(area(ellipse), M_PI * 6 * 2, 0.15);
  expectBounds(ellipse, {24, 28, 36, 32}, kTolerance);
}

TEST(Stroke, MirroringCtmKeepsPiecesPositive) {
  Matrix flip{1, 0, 0, -1, 0, 842};  // Ghostscript's default page matrix
  Path corner = polyline({{0, 800}, {100, 800}, {100, 700}});
  Path outline = strokeOutline(corner, style(10, LineCap::Round, LineJoin::Round), flip, kTolerance);
  expectPositivePieces(outline);
  EXPECT_NEAR(area(outline), 2000 - 25 + 25 * M_PI / 4 + 25 * M_PI, 0.3);
}

TEST(Stroke, CurvesAreStrokedWithinTolerance) {
  // A full circle of radius 50 stroked 10 wide: an annulus.
  Path circle;
  appendArc(circle, {}, {0, 0}, 50, 0, 360, ArcDirection::CounterClockwise);
  circle.close();
  Path ring = strokeOutline(circle, style(10, LineCap::Butt), {}, kTolerance);
  EXPECT_NEAR(area(ring), M_PI * (55 * 55 - 45 * 45), 0.5);
  expectBounds(ring, {-55, -55, 55, 55}, 0.02);
  // A curve much tighter than the line is wide still covers its swept area: a quarter circle of
  // radius 5 stroked 40 wide: the normals sweep from radius -15 to radius 25 about the centre.
  Path tight;
  appendArc(tight, {}, {0, 0}, 5, 0, 90, ArcDirection::CounterClockwise);
  Path swept = strokeOutline(tight, style(40, LineCap::Butt), {}, kTolerance);
  expectBounds(swept, {-15, -15, 25, 25}, 0.01);
  // The quarter annulus from radius 0 to 25, plus the quarter disc of radius 15 on the far side
  // of the centre that the inner ends sweep.
  EXPECT_NEAR(area(swept), M_PI / 4 * (25 * 25 + 15 * 15), 0.5);
  expectPositivePieces(swept);
}

int windingAt(const Path& outline, Point p) {
  std::vector<std::vector<Point>> contours;
  flattenToContours(outline, kTolerance, contours);
  int winding = 0;
  for (const auto& contour : contours)
    for (size_t i = 0; i < contour.size(); ++i) {
      Point a = contour[i], b = contour[(i + 1) % contour.size()];
      if ((a.y <= p.y) == (b.y <= p.y)) continue;
      if (a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x) > p.x) winding += b.y > a.y ? 1 : -1;
    }
  return winding;
}

TEST(Stroke, DashEndsOnCurvesAreSquareToTheCurve) {
  // A circle of radius 50, 20 wide, dashed one eighth on, one eighth off: four sectors of 45
  // degrees of the annulus between radii 40 and 60.
  Path circle;
  appendArc(circle, {}, {0, 0}, 50, 0, 360, ArcDirection::CounterClockwise);
  circle.close();
  StrokeStyle s = style(20, LineCap::Butt);
  double eighth = 2 * M_PI * 50 / 8;
  s.dashArray = {eighth, eighth};
  Path dashed = strokeOutline(circle, s, {}, kTolerance);
  EXPECT_NEAR(area(dashed), M_PI * (60 * 60 - 40 * 40) / 2, 0.5);
  // The first dash ends on the 45-degree radius, at both edges of the stroke: a butt end square
  // to the chord instead of the curve would be off by 0.2 at the edges.
  auto at = [](double radius, double degrees) {
    return Point{radius * std::cos(degrees * M_PI / 180), radius * std::sin(degrees * M_PI / 180)};
  };
  for (double radius : {40.2, 59.8}) {
    EXPECT_NE(windingAt(dashed, at(radius, 44.9)), 0) << radius;
    EXPECT_EQ(windingAt(dashed, at(radius, 45.1)), 0) << radius;
  }
}

TEST(Stroke, LoopsAndCuspsAreCoveredWithoutHoles) {
  // Every point of the centre line must be painted, whatever the curve and the width.
  const Point curves[][4] = {{{0, 0}, {100, 100}, {0, 100}, {100, 0}},      // a loop
                             {{0, 0}, {100, 50}, {0, 50}, {100, 0}},        // near a cusp
                             {{0, 0}, {100, 0}, {-100, 0}, {0, 0}},         // folds back on itself
                             {{0, 0}, {0, 0}, {50, 80}, {100, 0}}};         // coincident control
  for (const auto& c : curves) {
    Path path;
    path.moveTo(c[0]);
    path.cubicTo(c[1], c[2], c[3]);
    for (double width : {0.5, 10.0, 200.0}) {
      for (LineCap cap : {LineCap::Butt, LineCap::Round}) {
        Path outline = strokeOutline(path, style(width, cap, LineJoin::Miter), {}, 0.25);
        expectPositivePieces(outline);
        // Parameters between the flattening's (which may put a vertex, where pieces only touch,
        // exactly on the cusp).
        for (int i = 0; i < 64; ++i) {
          double t = (i + 0.37) / 64, u = 1 - t;
          Point p = c[0] * (u * u * u) + c[1] * (3 * u * u * t) + c[2] * (3 * u * t * t) + c[3] * (t * t * t);
          ASSERT_NE(windingAt(outline, p), 0)
              << "curve " << (&c - curves) << " width " << width << " t " << t;
        }
      }
    }
  }
}

TEST(Stroke, DashesInUserSpace) {
  Path line = polyline({{0, 0}, {100, 0}});
  StrokeStyle s = style(10, LineCap::Butt);
  s.dashArray = {30, 20};
  s.dashOffset = 45;
  EXPECT_NEAR(area(strokeOutline(line, s, {}, kTolerance)), 600, 0.01);
  // Under a 2x scale the pattern is measured in user units: 50 user units long, dashes at 5..35.
  Path scaled = polyline({{0, 0}, {100, 0}});
  EXPECT_NEAR(area(strokeOutline(scaled, s, Matrix::scaling(2, 2), kTolerance)), 30 * 10 * 4, 0.05);
  // Zero-length dashes with round caps are dots (gs [-5.0 -5.0 105.0 5.0] for [0 20]).
  s.cap = LineCap::Round;
  s.dashArray = {0, 20};
  s.dashOffset = 0;
  Path dots = strokeOutline(line, s, {}, kTolerance);
  EXPECT_NEAR(area(dots), 6 * 25 * M_PI, 1.5);
  expectBounds(dots, {-5, -5, 105, 5}, 0.01);
  // With square caps they are squares turned along the path; gs gives corners at +-7.07031.
  s.cap = LineCap::Square;
  Path diagonal = polyline({{0, 0}, {100, 100}});
  s.dashArray = {0, 50};
  Path squares = strokeOutline(diagonal, s, {}, kTolerance);
  EXPECT_NEAR(area(squares), 3 * 100, 0.05);
  expectBounds(squares, {-7.07031, -7.07031, 77.7734, 77.7734}, 0.01);
}

// Painted area against Ghostscript 10.00.0 rendering with anti-aliasing at 8x (576 dpi):
//   << /PageSize [200 200] >> setpagedevice false setstrokeadjust [2 0.5 0.3 1 20 30] concat
//   newpath 10 10 moveto 60 10 lineto 60 40 20 60 10 90 curveto 40 100 lineto
//   8 setlinewidth 1 setlinecap 0 setlinejoin [12 6 0 6] 3 setdash stroke showpage
// run with gs -sDEVICE=pgmraw -r576 -dGraphicsAlphaBits=4, the coverage summed over all pixels
// and divided by 64: 2590.37 dashed, 2731.57 without the setdash. The same setup filling a plain
// 50 x 8 butt line gives 744.13 for an exact 740: gs's coverage runs high by about 0.02 units
// per unit of outline perimeter, so the exact area must be a little below gs's figure.
void expectJustBelow(double exact, double ghostscriptCoverage) {
  EXPECT_LT(exact, ghostscriptCoverage);
  EXPECT_GT(exact, ghostscriptCoverage * 0.99);
}

TEST(Stroke, MatchesGhostscriptCoverageUnderASkewedCtm) {
  Matrix ctm{2, 0.5, 0.3, 1, 20, 30};
  Path path;
  path.moveTo(ctm.apply({10, 10}));
  path.lineTo(ctm.apply({60, 10}));
  path.cubicTo(ctm.apply({60, 40}), ctm.apply({20, 60}), ctm.apply({10, 90}));
  path.lineTo(ctm.apply({40, 100}));
  StrokeStyle s = style(8, LineCap::Round, LineJoin::Miter);
  expectJustBelow(area(strokeOutline(path, s, ctm, kTolerance)), 2731.57);
  s.dashArray = {12, 6, 0, 6};
  s.dashOffset = 3;
  expectJustBelow(area(strokeOutline(path, s, ctm, kTolerance)), 2590.37);
}

TEST(Stroke, ZeroWidthIsOneDevicePixel) {
  Path line = polyline({{0, 0}, {100, 0}});
  Path hairline = strokeOutline(line, style(0, LineCap::Butt), Matrix::scaling(10, 10), kTolerance);
  EXPECT_NEAR(area(hairline), 100, 0.01);
  expectBounds(hairline, {0, -0.5, 100, 0.5}, 1e-9);
}

TEST(Stroke, StrokeAdjustSnapsToPixels) {
  StrokeStyle s = style(1, LineCap::Butt);
  s.strokeAdjust = true;
  expectBounds(strokeOutline(polyline({{10.2, 20.1}, {50.3, 20.1}}), s, {}, kTolerance), {10.5, 20, 50.5, 21},
               1e-9);
  s.lineWidth = 1.7;  // rounds to 2 pixels, centred on a pixel edge
  expectBounds(strokeOutline(polyline({{10.2, 20.4}, {50.3, 20.4}}), s, {}, kTolerance), {10, 19, 50, 21},
               1e-9);
}

TEST(Stroke, SingularCtmGivesNothing) {
  Path line = polyline({{0, 0}, {100, 0}});
  EXPECT_TRUE(strokeOutline(line, style(10, LineCap::Round), Matrix::scaling(0, 1), kTolerance).empty());
}

TEST(Stroke, BadInputNeitherCrashesNorHangs) {
  double nan = std::numeric_limits<double>::quiet_NaN();
  double inf = std::numeric_limits<double>::infinity();
  Path bad = polyline({{0, 0}, {nan, 5}, {1e300, -1e300}, {inf, 0}, {10, 10}});
  bad.cubicTo({1e300, 0}, {-1e300, 1e300}, {5, 5});
  for (LineJoin join : {LineJoin::Miter, LineJoin::Round, LineJoin::Bevel}) {
    Path outline = strokeOutline(bad, style(3, LineCap::Round, join), {}, kTolerance);
    for (Point p : outline.points()) {
      EXPECT_TRUE(std::isfinite(p.x));
      EXPECT_TRUE(std::isfinite(p.y));
    }
  }
  EXPECT_TRUE(strokeOutline(polyline({{0, 0}, {1, 1}}), style(nan, LineCap::Round), {}, kTolerance).empty());
  // A tiny pattern on a huge path stops at the dash budget.
  StrokeStyle dashed = style(1, LineCap::Butt);
  dashed.dashArray = {1e-6};
  Path huge = strokeOutline(polyline({{0, 0}, {1e9, 0}}), dashed, {}, kTolerance);
  EXPECT_LE(huge.verbs().size(), 5 * kMaxDashesPerStroke);
  EXPECT_FALSE(huge.empty());
  // An all-zero pattern (an error for the operator layer) strokes solid.
  dashed.dashArray = {0, 0};
  EXPECT_NEAR(area(strokeOutline(polyline({{0, 0}, {100, 0}}), dashed, {}, kTolerance)), 100, 0.01);
}

TEST(Stroke, MaxScaleIsTheLargestSingularValue) {
  EXPECT_DOUBLE_EQ(maxScale(Matrix::scaling(3, -2)), 3);
  EXPECT_NEAR(maxScale(Matrix::rotation(30)), 1, 1e-12);
  EXPECT_NEAR(maxScale({1, 0, 1, 1, 0, 0}), (1 + std::sqrt(5.0)) / 2, 1e-12);
}

}  // namespace
}  // namespace sinew::graphics

namespace sinew::graphics {
namespace {

// A fixed-seed generator, so the test is the same on every run and platform.
class Lcg {
 public:
  double next() {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state_ >> 11) / static_cast<double>(1ull << 53);
  }
  double coordinate() {
    double r = next();
    if (r < 0.02) return std::numeric_limits<double>::quiet_NaN();
    if (r < 0.04) return std::numeric_limits<double>::infinity();
    if (r < 0.06) return 1e300;
    if (r < 0.10) return 0;
    return (next() - 0.5) * 400;
  }

 private:
  uint64_t state_ = 12345;
};

TEST(Stroke, RandomInputIsSafeAndDeterministic) {
  Lcg random;
  for (int round = 0; round < 200; ++round) {
    StrokeStyle s;
    s.lineWidth = random.next() < 0.1 ? 0 : random.next() * 30;
    s.cap = static_cast<LineCap>(static_cast<int>(random.next() * 3));
    s.join = static_cast<LineJoin>(static_cast<int>(random.next() * 3));
    s.miterLimit = 1 + random.next() * 20;
    // Dashes no finer than 1 and only on paths of ordinary size: a dashed path of length 1e300
    // just runs into the dash budget (see BadInputNeitherCrashesNorHangs), slowly.
    bool dashed = random.next() < 0.4;
    if (dashed) s.dashArray = {1 + random.next() * 20, random.next() * 20};
    s.dashOffset = random.next() * 50;
    s.strokeAdjust = random.next() < 0.3;
    auto coordinate = [&] { return dashed ? (random.next() - 0.5) * 400 : random.coordinate(); };
    Path path;
    int elements = 1 + static_cast<int>(random.next() * 8);
    for (int i = 0; i < elements; ++i) {
      double kind = random.next();
      Point p{coordinate(), coordinate()};
      if (kind < 0.2) path.moveTo(p);
      else if (kind < 0.6) path.lineTo(p);
      else if (kind < 0.9) path.cubicTo({coordinate(), coordinate()}, {coordinate(), coordinate()}, p);
      else path.close();
    }
    Matrix ctm{1 + random.next(), random.next() - 0.5, random.next() - 0.5, 1 + random.next(), 0, 0};
    Path outline = strokeOutline(path, s, ctm, 0.25);
    for (Point p : outline.points()) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << round;
    Path again = strokeOutline(path, s, ctm, 0.25);
    ASSERT_EQ(again.points(), outline.points()) << round;
    ASSERT_EQ(again.verbs(), outline.verbs()) << round;
  }
}

}  // namespace
}  // namespace sinew::graphics
