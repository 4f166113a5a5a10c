find_package(Freetype REQUIRED)
find_package(Fontconfig REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HARFBUZZ_SUBSET REQUIRED IMPORTED_TARGET harfbuzz-subset)

add_library(sinew_fonts
  cmap.cpp
  encodings.cpp
  font_file.cpp
  font_map.cpp
  fontmap_file.cpp
  freetype_outline.cpp
  glyph_list.cpp
  glyph_placement.cpp
  memory_face.cpp
  sfnt.cpp
  sfnt_subset.cpp
  system_fonts.cpp
  truetype_file.cpp
  type1_charstring.cpp
  type1_decrypt.cpp
  type1_pieces.cpp
  type1_subset.cpp
)
sinew_headers(sinew_fonts PUBLIC fonts)
target_link_libraries(sinew_fonts PUBLIC sinew_graphics PRIVATE Freetype::Freetype Fontconfig::Fontconfig PkgConfig::HARFBUZZ_SUBSET)

add_executable(sinew_fonts_tests
  tests/cff_face_test.cpp
  tests/cmap_test.cpp
  tests/encodings_test.cpp
  tests/font_file_test.cpp
  tests/font_map_test.cpp
  tests/font_subset_test.cpp
  tests/fontmap_file_test.cpp
  tests/fuzz_regressions_test.cpp
  tests/glyph_placement_test.cpp
  tests/metrics_test.cpp
  tests/sfnt_test.cpp
  tests/type1_charstring_test.cpp
  tests/type1_decrypt_test.cpp
  tests/type1_font_reader.cpp
  tests/type1_freetype_compare_test.cpp
  tests/type1_synthetic_font_test.cpp
)
target_link_libraries(sinew_fonts_tests PRIVATE sinew_fonts GTest::gtest_main)
target_compile_definitions(sinew_fonts_tests PRIVATE SINEW_FONT_FUZZ_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds")
include(GoogleTest)
gtest_discover_tests(sinew_fonts_tests DISCOVERY_TIMEOUT 300)

# Configure with -DCMAKE_CXX_COMPILER=clang++-14 -DSINEW_FUZZ=ON -DSINEW_SANITIZE=ON.
if(SINEW_FUZZ)
  target_compile_options(sinew_fonts PRIVATE -fsanitize=fuzzer-no-link)
  add_executable(sinew_fonts_charstring_fuzzer fuzz/charstring_fuzzer.cpp)
  target_compile_options(sinew_fonts_charstring_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(sinew_fonts_charstring_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(sinew_fonts_charstring_fuzzer PRIVATE sinew_fonts)
  foreach(target sfnt cff cmap)
    add_executable(sinew_fonts_${target}_fuzzer fuzz/${target}_fuzzer.cpp)
    target_compile_options(sinew_fonts_${target}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(sinew_fonts_${target}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(sinew_fonts_${target}_fuzzer PRIVATE sinew_fonts)
  endforeach()
endif()
