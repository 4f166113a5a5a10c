// The font-program fuzzers' seeds and findings (fonts/fuzz/seeds/sfnt, cff), replayed through
// what the fuzzers run, so that every input once found to crash stays harmless.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "fonts/fuzz/font_program_fuzz.h"

namespace sinew::fonts {
namespace {

std::vector<std::vector<uint8_t>> inputsIn(const std::string& folder) {
  std::vector<std::vector<uint8_t>> inputs;
  for (const auto& file : std::filesystem::directory_iterator(std::string(SINEW_FONT_FUZZ_SEEDS) + "/" + folder)) {
    std::ifstream in(file.path(), std::ios::binary);
    inputs.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return inputs;
}

TEST(FontProgramFuzzInputs, SfntInputsLoadOrAreRefused) {
  auto inputs = inputsIn("sfnt");
  EXPECT_FALSE(inputs.empty());
  for (const auto& input : inputs) fuzzSfnt(input.data(), input.size());
}

TEST(FontProgramFuzzInputs, CffInputsLoadOrAreRefused) {
  auto inputs = inputsIn("cff");
  EXPECT_FALSE(inputs.empty());
  for (const auto& input : inputs) fuzzCff(input.data(), input.size());
}

}  // namespace
}  // namespace sinew::fonts
