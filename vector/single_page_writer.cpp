#include "vector/single_page_writer.h"

#include <exception>

#include "vector/drawable.h"

namespace sinew::vector {

ErrorMessage SinglePageWriter::open(const std::string& path) {
  hasPage_ = false;
  return file_.open(path);
}

ErrorMessage SinglePageWriter::addPage(const graphics::Page& page) {
  const std::string name = formatName();
  if (!file_.isOpen()) return name + " writer: no open output file";
  if (hasPage_) {
    file_.abandon();
    return name + " writer: an " + name + " file holds one page; put %d in the output name for one file per page";
  }
  if (!pageSizePoints(page)) {
    file_.abandon();
    return name + " writer: the page has no area or an invalid resolution";
  }
  try {
    file_.write(document(page));
  } catch (const std::exception& e) {
    file_.abandon();
    return name + " writer: " + e.what();
  }
  hasPage_ = true;
  return std::nullopt;
}

ErrorMessage SinglePageWriter::finish() {
  const std::string name = formatName();
  if (!file_.isOpen()) return name + " writer: no open output file";
  if (!hasPage_) {
    file_.abandon();
    return name + " writer: no page to write";
  }
  return file_.commit();
}

}  // namespace sinew::vector
