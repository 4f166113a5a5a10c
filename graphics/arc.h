// PostScript arcs (arc, arcn, arct, arcto) appended to a device-space path as cubic Béziers.
// The geometry is computed in user space and every point is mapped through the CTM as it is
// appended, as Ghostscript does, so an arc under a non-uniform CTM becomes an ellipse.
#pragma once

#include <optional>

#include "graphics/path.h"

namespace sinew::graphics {

// sin and cos of an angle in degrees, exact at multiples of 90.
void sinCosDegrees(double degrees, double& sine, double& cosine);

enum class ArcDirection : uint8_t { CounterClockwise, Clockwise };

// x y r angle1 angle2 arc -   and   x y r angle1 angle2 arcn -
// Appends a lineto to the arc's start (a moveto if the path has no current point), then the arc
// as cubics split at multiples of 90 degrees of absolute angle, as Ghostscript splits them.
// For arc an angle2 below angle1 is raised by multiples of 360 until it is >= angle1 (arcn: the
// reverse); equal angles give one degenerate curve, as in Ghostscript. A negative radius turns
// both angles by 180 degrees. Returns false, appending nothing, for non-finite operands (the
// operator layer reports undefinedresult). A huge sweep is reduced by whole turns so that no arc
// has more than 1<<16 pieces.
bool appendArc(Path& path, const Matrix& ctm, Point center, double radius, double angle1, double angle2,
               ArcDirection direction);

// The tangent points arct/arcto report, in user space.
struct ArcTangents {
  Point t1, t2;
};

// x1 y1 x2 y2 r arct -   and   x1 y1 x2 y2 r arcto xt1 yt1 xt2 yt2
// `current` is the current point in user space. Appends a lineto to the first tangent point and
// the arc (a single cubic) to the second. Collinear points append only a lineto to p1, and both
// tangent points are p1. Returns nullopt, appending nothing, when current == p1 or p1 == p2 or an
// operand is not finite (undefinedresult in Ghostscript).
std::optional<ArcTangents> appendArcTo(Path& path, const Matrix& ctm, Point current, Point p1, Point p2,
                                       double radius);

}  // namespace sinew::graphics
