#include "raster/render_to_file.h"

namespace sinew::raster {

RenderToFileResult renderToFile(const graphics::Page& page, const RenderOptions& options,
                                const std::string& path, const OutputFormat& format) {
  if (!canRender(page)) return {false, {}};
  ImageFileWriter writer(path, format, page.widthPixels, page.heightPixels, page.xResolution,
                         page.yResolution);
  RenderToFileResult result;
  if (!writer.error().empty()) {
    result.error = writer.error();
    return result;
  }
  const bool deep = format.bitsPerChannel > 8 || format.type == FileType::EXR;
  result.rendered =
      deep ? renderBands16(page, options,
                           [&](const Image16& band, int) { return writer.write(band).empty(); })
           : renderBands(page, options,
                         [&](const Image& band, int) { return writer.write(band).empty(); });
  // A failed write stops the rendering too; the writer's error says what happened.
  if (!writer.error().empty()) {
    result.rendered = true;
    result.error = writer.error();
    return result;
  }
  if (!result.rendered) return result;
  result.error = writer.finish();
  return result;
}

}  // namespace sinew::raster
