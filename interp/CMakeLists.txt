add_library(sinew_interp
  dict.cpp
  file_policy.cpp
  filters.cpp
  filters_dct.cpp
  filters_encode.cpp
  filters_extra.cpp
  filters_lzw.cpp
  filters_predictor.cpp
  filters_ccitt.cpp
  filters_ccitt_encode.cpp
  line_input.cpp
  format.cpp
  interpreter.cpp
  scanner.cpp
  binary_token.cpp
  stream.cpp
  vm.cpp
)
sinew_headers(sinew_interp PUBLIC interp)
find_package(ZLIB REQUIRED)
find_package(JPEG REQUIRED)
target_link_libraries(sinew_interp PUBLIC ZLIB::ZLIB PRIVATE JPEG::JPEG)

add_subdirectory(tests)
