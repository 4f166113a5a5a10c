// Small hand-built pages for the writer tests, all at 72 dpi so one device pixel is one point
// and one pixel of a reader's 72 dpi rendering.
#pragma once

#include "graphics/display_list.h"

namespace sinew::vector::testing {

inline constexpr graphics::Color kRed{1, 0, 0}, kGreen{0, 1, 0}, kBlue{0, 0, 1};
inline constexpr graphics::Color kMagenta{1, 0, 1}, kOrange{1, 0.5f, 0};

graphics::Path rectangle(double x0, double y0, double x1, double y1);
// A circle of four cubic Béziers.
graphics::Path circle(graphics::Point centre, double radius);
// A five-pointed star drawn as one self-intersecting pentagram: its centre is inside twice.
graphics::Path pentagram(graphics::Point centre, double radius);

graphics::Page blankPage(int width = 100, int height = 80, double resolution = 72);
void addFill(graphics::Page& page, graphics::Path path, graphics::Color color,
             graphics::FillRule rule = graphics::FillRule::NonZero, graphics::ClipId clip = 0);

// Red (10,10)-(40,30), blue (50,40)-(90,70).
graphics::Page rectanglesPage();
// A green circle at (50,40), radius 30.
graphics::Page curvePage();
// Two pentagrams at (25,40) and (75,40), radius 22: left nonzero, right even-odd.
graphics::Page starsPage();
// Clip A = (10,10)-(50,70); clip B inside A = (30,0)-(100,80).
// Red (0,0)-(100,40) under B, green (0,40)-(100,80) under A, blue (70,10)-(90,30) unclipped,
// then an orange ring clip (even-odd squares (60,45)-(95,78) and (70,55)-(85,68)) filled orange.
graphics::Page clippedPage();
// A 4x2 RGB image scaled by 10 at (20,30), a 2x2 gray image
// (0, 80 / 160, 255) rotated 90 degrees into (70,10)-(90,30): sample (u,v) at (90 - 10v, 10 + 10u).
graphics::Page imagesPage();
graphics::Color imageCellColor(int column, int row);  // the RGB image's cells
// A 4x4 magenta imagemask, painting where (column + row) is even, scaled by 10 at (30,20).
graphics::Page maskPage();
// Strokes under the CTM [2 0 0 -2 0 80] (user units of 2 pixels, y up): blue (5,5)-(40,5) 3 wide
// with round caps, bevel joins and the dash [2 1] 0.5, the same line at y = 30 as a hairline,
// and one under a CTM without inverse. Each fill is a rectangle standing for its outline.
graphics::Page strokesPage();

}  // namespace sinew::vector::testing
