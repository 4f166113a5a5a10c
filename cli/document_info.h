// What vector output says about the document: the title and creator from the first input file's
// DSC header (%%Title:, %%Creator:), and the creation time from SOURCE_DATE_EPOCH, which
// reproducible builds set (https://reproducible-builds.org/specs/source-date-epoch/).
#pragma once

#include <string>

#include "vector/vector_writer.h"

namespace sinew::cli {

// `path` is the first file on the command line ("-" or unreadable: no DSC values);
// `sourceDateEpoch` the variable's value or nullptr.
vector::DocumentInfo readDocumentInfo(const std::string& path, const char* sourceDateEpoch);

}  // namespace sinew::cli
