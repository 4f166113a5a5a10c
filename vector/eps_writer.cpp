#include "vector/eps_writer.h"

#include <cmath>

#include "vector/content_stream.h"
#include "vector/drawable.h"
#include "vector/encoding.h"
#include "vector/number_format.h"
#include "vector/painted_bounds.h"

namespace sinew::vector {

namespace {

// The image procedures read their samples from the file right after their own name and then
// discard the rest of the ASCII85 data, "~>" included, so the interpreter never sees it even when
// the image needed fewer bytes than the filter had buffered.
constexpr const char* kProlog =
    "%%BeginProlog\n"
    "/SinewDict 16 dict def\n"
    "SinewDict begin\n"
    "/m /moveto load def\n"
    "/l /lineto load def\n"
    "/c /curveto load def\n"
    "/h /closepath load def\n"
    "/f /fill load def\n"
    "% dict Im -   samples follow as ASCII85\n"
    "/Im { currentfile /ASCII85Decode filter exch dup /DataSource 3 index put image flushfile } bind def\n"
    "% dict Mk -   mask bits follow as ASCII85\n"
    "/Mk { currentfile /ASCII85Decode filter exch dup /DataSource 3 index put imagemask flushfile } bind def\n"
    "end\n"
    "%%EndProlog\n";

// Every shape in the file but the strokes is a fill of its exact outline, drawn by sinew with
// the exact area it covers. Ghostscript widens each fill (its "fill adjustment", half a pixel by
// default, the PostScript any-part-of-pixel rule), and keeps doing so when it antialiases, where
// the coverage already counts every part of a pixel: thin outlines then read back too thick
// (escher's black borders: 29 dB from sinew's raster instead of 42). So where that Ghostscript
// extension exists and Ghostscript antialiases, ask for no widening. Without antialiasing the
// widening stays, since it is what keeps thin lines from breaking up. Inside the page's save, so
// it does not outlive the file when the file is imported.
constexpr const char* kExactFillsWhenAntialiased =
    "/.setfilladjust2 where { pop currentpagedevice /GraphicsAlphaBits 2 copy known\n"
    "  { get 1 gt { 0 0 .setfilladjust2 } if } { pop pop } ifelse } if\n";

// The box of the painted marks in points, as eps2write writes it: the whole box rounded outwards
// to integers, and the exact one. A page that paints nothing gets an empty box at the origin.
std::string header(const DrawableItems& drawable) {
  std::string out = "%!PS-Adobe-3.0 EPSF-3.0\n";
  Box points{0, 0, 0, 0};
  if (const std::optional<Box> painted = paintedBounds(drawable)) {
    const graphics::Matrix toPoints = deviceToPoints(drawable.page());
    graphics::Point lo, hi;
    graphics::mappedBounds({painted->minX, painted->minY}, {painted->maxX, painted->maxY},
                           [&](graphics::Point p) { return toPoints.apply(p); }, lo, hi);
    points = {lo.x, lo.y, hi.x, hi.y};
  }
  out += "%%BoundingBox: " + formatNumber(std::floor(points.minX), 0) + ' ' + formatNumber(std::floor(points.minY), 0) +
         ' ' + formatNumber(std::ceil(points.maxX), 0) + ' ' + formatNumber(std::ceil(points.maxY), 0) + '\n';
  out += "%%HiResBoundingBox: " + formatNumber(points.minX, 4) + ' ' + formatNumber(points.minY, 4) + ' ' +
         formatNumber(points.maxX, 4) + ' ' + formatNumber(points.maxY, 4) + '\n';
  out += "%%Creator: sinew\n%%LanguageLevel: 2\n%%Pages: 1\n%%EndComments\n";
  return out;
}

void appendImage(ContentStreamBuilder& content, const graphics::ImageItem& image) {
  // After the concat one unit is one sample, so the image matrix is the identity.
  content.beginImage(image, image.imageToDevice);
  std::string& out = content.out();
  const std::string size = " /Width " + std::to_string(image.width) + " /Height " + std::to_string(image.height);
  if (image.isMask) {
    out += "<< /ImageType 1" + size + " /BitsPerComponent 1 /Decode [1 0] /ImageMatrix [1 0 0 1 0 0]";
    out += image.interpolate ? " /Interpolate true >> Mk\n" : " >> Mk\n";
    appendAscii85(out, packMaskBits(image));
  } else {
    const bool gray = image.components == 1;
    out += gray ? "/DeviceGray setcolorspace\n" : "/DeviceRGB setcolorspace\n";
    out += "<< /ImageType 1" + size + " /BitsPerComponent 8 /Decode ";
    out += gray ? "[0 1]" : "[0 1 0 1 0 1]";
    out += " /ImageMatrix [1 0 0 1 0 0]";
    out += image.interpolate ? " /Interpolate true >> Im\n" : " >> Im\n";
    appendAscii85(out, sampleBytes(image));
  }
  content.endImage();
}

}  // namespace

std::string epsDocument(const graphics::Page& page) {
  const DrawableItems drawable(page);
  std::string out = header(drawable);
  out += kProlog;
  out += "%%Page: 1 1\nSinewDict begin\nsave\n";
  out += kExactFillsWhenAntialiased;
  ContentStreamBuilder content(drawable, kPostScriptOperators);
  for (const graphics::DisplayItem& item : page.items) {
    if (const auto* fill = std::get_if<graphics::FillItem>(&item)) {
      if (drawable.isDrawable(*fill)) content.paint(*fill);
      continue;
    }
    const auto& image = std::get<graphics::ImageItem>(item);
    if (drawable.isDrawable(image)) appendImage(content, image);
  }
  out += content.finish();
  // showpage so the file also prints on its own; importers redefine it, and Ghostscript adds
  // none of its own when the file has one.
  out += "restore\nend\nshowpage\n%%Trailer\n%%EOF\n";
  return out;
}

}  // namespace sinew::vector
