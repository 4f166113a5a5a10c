#include "graphics/path.h"

#include <algorithm>

namespace sinew::graphics {

void Path::moveTo(Point p) {
  // Consecutive movetos collapse, as in PostScript: only the last one starts a subpath.
  if (!verbs_.empty() && verbs_.back() == Verb::Move) {
    points_.back() = p;
  } else {
    verbs_.push_back(Verb::Move);
    points_.push_back(p);
  }
  current_ = start_ = p;
}

void Path::lineTo(Point p) {
  verbs_.push_back(Verb::Line);
  points_.push_back(p);
  current_ = p;
}

void Path::cubicTo(Point c1, Point c2, Point end) {
  verbs_.push_back(Verb::Cubic);
  points_.push_back(c1);
  points_.push_back(c2);
  points_.push_back(end);
  current_ = end;
}

void Path::close() {
  if (verbs_.empty() || verbs_.back() == Verb::Close) return;
  verbs_.push_back(Verb::Close);
  current_ = start_;
}

void Path::append(const Path& other) {
  // A moveto of ours followed by other's leading moveto collapses, as consecutive movetos do.
  if (!verbs_.empty() && verbs_.back() == Verb::Move && !other.verbs_.empty() &&
      other.verbs_.front() == Verb::Move) {
    verbs_.pop_back();
    points_.pop_back();
  }
  verbs_.insert(verbs_.end(), other.verbs_.begin(), other.verbs_.end());
  points_.insert(points_.end(), other.points_.begin(), other.points_.end());
  if (!other.empty()) {
    current_ = other.current_;
    start_ = other.start_;
  }
}

Path Path::transformed(const Matrix& m) const {
  Path out = *this;
  for (Point& p : out.points_) p = m.apply(p);
  out.current_ = m.apply(current_);
  out.start_ = m.apply(start_);
  return out;
}

bool Path::bounds(Point& min, Point& max) const {
  if (points_.empty()) return false;
  min = max = points_.front();
  for (Point p : points_) {
    min.x = std::min(min.x, p.x);
    min.y = std::min(min.y, p.y);
    max.x = std::max(max.x, p.x);
    max.y = std::max(max.y, p.y);
  }
  return true;
}

}  // namespace sinew::graphics
