// Test helper: pulls the Subrs and CharStrings out of a Type 1 font file by hand (eexec
// decryption and a token scan of the private dictionary), so the charstring interpreter can be
// checked against FreeType without either sharing code with the other.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fonts/type1.h"

namespace sinew::fonts::testing {

struct Type1Program {
  std::vector<uint8_t> privateText;  // the decrypted eexec part
  int lenIV = kDefaultLenIV;
  std::vector<std::vector<uint8_t>> subrs;                // encrypted, as stored
  std::map<std::string, std::vector<uint8_t>> charStrings;  // encrypted, as stored

  CharstringContext context() const;
};

std::vector<uint8_t> readFileBytes(const std::string& path);
// PFA or PFB; nullopt when there is no eexec part or no CharStrings.
std::optional<Type1Program> readType1Program(const std::vector<uint8_t>& file);

}  // namespace sinew::fonts::testing
