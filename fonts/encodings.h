// The standard encoding vectors: code (0..255) -> glyph name, ".notdef" where nothing is encoded.
// Tables follow Ghostscript 10 (Resource/Init/gs_*_e.ps), which follows the PLRM, so
// ISOLatin1Encoding keeps quoteright/quoteleft at 047/0140, has minus at 055 and accents at
// 0220-0237 where ISO 8859-1 has controls.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace sinew::fonts {

using Encoding = std::array<std::string_view, 256>;

const Encoding& standardEncoding();
const Encoding& isoLatin1Encoding();
// Ghostscript's SymbolEncoding and DingbatsEncoding resources. The URW Symbol and ZapfDingbats
// files agree with them except that their built-in encodings add glyphs at 0200-0215 (Symbol:
// apple at 0200; Dingbats: a89...a96), which `findfont` gives; these tables have .notdef there.
const Encoding& symbolEncoding();
const Encoding& dingbatsEncoding();

// The StandardEncoding code of a glyph name, as seac needs to go back from names to codes.
std::optional<int> standardEncodingCode(std::string_view glyphName);

}  // namespace sinew::fonts
