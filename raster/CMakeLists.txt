find_package(OpenImageIO 2.4 CONFIG REQUIRED)
# Debian's imported target names /usr/include/opencv4, which does not exist; CMake refuses
# a missing include directory, so drop it (see ../shared/debian-notes.md).
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_includes EXCLUDE REGEX "/usr/include/opencv4")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_includes}")

include(GNUInstallDirs)

# Only the image module links OpenImageIO, whose ~250 shared libraries would otherwise be loaded
# at every start; sinew_raster dlopens it on the first image read or write (imageio_module.h).
# The objects are also linked straight into test programs, which then need no module file.
add_library(sinew_imageio_objects OBJECT imageio_module.cpp)
# The module exports only its entry point, sinew_imageio_functions.
set_target_properties(sinew_imageio_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
sinew_headers(sinew_imageio_objects PUBLIC raster)
target_link_libraries(sinew_imageio_objects PUBLIC OpenImageIO::OpenImageIO)
# raster's headers name files::OutputFile; the module uses the type only, so it sees the header
# without linking the library (sinew, which loads the module, has it).
target_include_directories(sinew_imageio_objects PUBLIC $<TARGET_PROPERTY:sinew_files,INTERFACE_INCLUDE_DIRECTORIES>)

add_library(sinew_imageio MODULE)
target_link_libraries(sinew_imageio PRIVATE sinew_imageio_objects)

set(SINEW_MODULE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/sinew" CACHE INTERNAL "Where the image module is installed")
file(RELATIVE_PATH _imageio_from_bindir "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_PREFIX}/${SINEW_MODULE_INSTALL_DIR}")

add_library(sinew_raster
  imageio_loader.cpp
  rasterizer.cpp
  transfer.cpp
  canvas.cpp
  clip_masks.cpp
  render.cpp
  image_output.cpp
  png_encoder.cpp
  render_to_file.cpp
  compare.cpp
)
sinew_headers(sinew_raster PUBLIC raster)
find_package(PNG REQUIRED)
target_link_libraries(sinew_raster PUBLIC sinew_graphics sinew_files PRIVATE PNG::PNG Threads::Threads ${CMAKE_DL_LIBS})
set_source_files_properties(imageio_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "SINEW_IMAGEIO_MODULE_NAME=\"$<TARGET_FILE_NAME:sinew_imageio>\";SINEW_IMAGEIO_FROM_BINDIR=\"${_imageio_from_bindir}\";SINEW_IMAGEIO_INSTALL_DIR=\"${CMAKE_INSTALL_PREFIX}/${SINEW_MODULE_INSTALL_DIR}\"")

add_executable(sinew_raster_tests
  tests/rasterizer_test.cpp
  tests/render_test.cpp
  tests/image_output_test.cpp
  tests/ghostscript_test.cpp
)
target_link_libraries(sinew_raster_tests PRIVATE sinew_raster sinew_imageio_objects GTest::gtest_main)
include(GoogleTest)
# Loading OpenImageIO's libraries takes seconds on a busy machine; do not fail the build on it.
gtest_discover_tests(sinew_raster_tests DISCOVERY_TIMEOUT 300)
