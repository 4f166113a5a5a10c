#include "graphics/path_ops.h"

#include <gtest/gtest.h>

namespace sinew::graphics {
namespace {

std::string describe(const Path& path) {
  std::string out;
  forEachSegment(path, [&](Verb v, const Point* p) {
    auto point = [&](Point q) { out += " " + std::to_string(int(q.x)) + "," + std::to_string(int(q.y)); };
    switch (v) {
      case Verb::Move: out += " m"; point(p[0]); break;
      case Verb::Line: out += " l"; point(p[0]); break;
      case Verb::Cubic: out += " c"; point(p[0]); point(p[1]); point(p[2]); break;
      case Verb::Close: out += " h"; break;
    }
  });
  return out;
}

// Expectations from Ghostscript 10.00.0: the PostScript in each comment, then reversepath and a
// pathforall that prints every element.
TEST(ReversePath, ReversesSubpathsAndTheirOrder) {
  // 0 0 moveto 10 0 lineto 10 10 lineto closepath 20 20 moveto 30 20 lineto
  // 30 30 40 40 50 30 curveto 60 60 moveto
  Path path;
  path.moveTo({0, 0});
  path.lineTo({10, 0});
  path.lineTo({10, 10});
  path.close();
  path.moveTo({20, 20});
  path.lineTo({30, 20});
  path.cubicTo({30, 30}, {40, 40}, {50, 30});
  path.moveTo({60, 60});
  EXPECT_EQ(describe(reversePath(path)), " m 50,30 c 40,40 30,30 30,20 l 20,20 m 10,10 l 10,0 l 0,0 h");
}

TEST(ReversePath, ClosedSubpathWithExplicitReturn) {
  // 0 0 moveto 10 0 lineto 10 10 lineto 0 0 lineto closepath
  Path path;
  path.moveTo({0, 0});
  path.lineTo({10, 0});
  path.lineTo({10, 10});
  path.lineTo({0, 0});
  path.close();
  Path reversed = reversePath(path);
  EXPECT_EQ(describe(reversed), " m 0,0 l 10,10 l 10,0 l 0,0 h");
  EXPECT_EQ(reversed.currentPoint(), (Point{0, 0}));
}

TEST(ReversePath, SegmentAfterClosepathAndLoneMoveto) {
  // 0 0 moveto 10 0 lineto closepath 5 5 lineto -> m 5 5 l 0 0 m 10 0 l 0 0 h, currentpoint 10 0
  Path path;
  path.moveTo({0, 0});
  path.lineTo({10, 0});
  path.close();
  path.lineTo({5, 5});
  Path reversed = reversePath(path);
  EXPECT_EQ(describe(reversed), " m 5,5 l 0,0 m 10,0 l 0,0 h");
  EXPECT_EQ(reversed.currentPoint(), (Point{10, 0}));
  // 5 5 moveto reversepath -> m 5 5
  Path lone;
  lone.moveTo({5, 5});
  EXPECT_EQ(describe(reversePath(lone)), " m 5,5");
  EXPECT_TRUE(reversePath(Path{}).empty());
}

TEST(ReversePath, TwiceIsTheOriginalForOneOpenSubpath) {
  Path path;
  path.moveTo({1, 2});
  path.cubicTo({3, 4}, {5, 6}, {7, 8});
  path.lineTo({9, 1});
  EXPECT_EQ(describe(reversePath(reversePath(path))), describe(path));
}

TEST(AppendRect, FollowsRectfillOrderThroughTheCtm) {
  Path path;
  appendRect(path, Matrix::translation(100, 200), 1, 2, 30, 40);
  EXPECT_EQ(describe(path), " m 101,202 l 131,202 l 131,242 l 101,242 h");
  Path negative;
  appendRect(negative, {}, 10, 10, -5, -5);
  EXPECT_EQ(describe(negative), " m 10,10 l 5,10 l 5,5 l 10,5 h");
}

}  // namespace
}  // namespace sinew::graphics
