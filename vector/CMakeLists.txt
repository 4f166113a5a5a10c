find_package(ZLIB REQUIRED)

add_library(sinew_vector
  atomic_file.cpp
  content_stream.cpp
  drawable.cpp
  encoding.cpp
  eps_writer.cpp
  far_geometry.cpp
  number_format.cpp
  painted_bounds.cpp
  pdf_fonts.cpp
  pdf_text.cpp
  pdf_writer.cpp
  png_encoder.cpp
  single_page_writer.cpp
  svg_text.cpp
  svg_writer.cpp
  vector_writer.cpp
)
sinew_headers(sinew_vector PUBLIC vector)
target_link_libraries(sinew_vector PUBLIC sinew_graphics sinew_files sinew_fonts PRIVATE ZLIB::ZLIB)

add_subdirectory(tests)
