// Speed lines (§6): from the trailing edge of a moving object, lines run back along the path
// that each edge point took through the configurations. Geometry only; painting the object and
// the lines (triangles, or a skeletal stroke along each trail) is the caller's.
#pragma once

#include <cstdint>
#include <vector>

#include "graphics/geometry.h"
#include "graphics/path.h"
#include "skeletal/flesh_mapper.h"

namespace sinew::skeletal {

struct SpeedLineOptions {
  double spacing = 4;  // between line bases, across the motion, user space
  double length = 1;   // fraction of the way back to the oldest configuration
  double width = 1;    // base width of a triangle
  double jitter = 0;   // 0..1: randomness of spacing and length
  uint32_t seed = 0;
};

struct SpeedLine {
  graphics::Point base;  // on the trailing edge, at the newest configuration
  graphics::Path trail;  // Catmull-Rom curve from the base back through the older positions
  // Base `width` across the trail's start, narrowing to a point at the trail's end along the
  // trail (with two configurations, a triangle).
  graphics::Path triangle;
  size_t part = 0;  // the index of the object part whose edge the line starts from
};

// `parts` are the pieces of the object (each a filled path, e.g. one per colour) in its own
// coordinates; `configurations` (at least two, oldest first) place it over time. Fewer than two
// configurations, or no motion, give no lines. Each line spends its trail's segments from
// `budget`; when it runs out (budget.spent()) the lines made so far are returned.
std::vector<SpeedLine> speedLines(const std::vector<graphics::Path>& parts,
                                  const std::vector<graphics::Matrix>& configurations,
                                  const SpeedLineOptions& options, Budget& budget);
inline std::vector<SpeedLine> speedLines(const graphics::Path& outline,
                                         const std::vector<graphics::Matrix>& configurations,
                                         const SpeedLineOptions& options) {
  Budget budget;
  return speedLines(std::vector<graphics::Path>{outline}, configurations, options, budget);
}

// A uniform Catmull-Rom curve through the points (end points duplicated), as cubics.
graphics::Path catmullRomPath(const std::vector<graphics::Point>& points);

}  // namespace sinew::skeletal
