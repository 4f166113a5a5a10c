cmake_minimum_required(VERSION 3.25)
project(sinew VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(SINEW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SINEW_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SINEW_TSAN "Build with ThreadSanitizer (CI builds only the band renderer's tests)" OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Every library is also linked into the shared libsinew (api/) and the Python module, so all
# code is position independent; without semantic interposition the compiler still inlines and
# calls directly as it does for an executable.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
if(SINEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SINEW_TSAN)
  if(SINEW_SANITIZE)
    message(FATAL_ERROR "SINEW_TSAN and SINEW_SANITIZE cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

enable_testing()
find_package(GTest REQUIRED)
# Test discovery runs when the tests run, not at build time: loading OpenImageIO on a busy
# machine can take longer than discovery's default 5 s.
set(CMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE PRE_TEST)
find_package(Threads REQUIRED)

# One library per folder; each lists only the layers below it, so the build enforces the
# direction of dependency: files <- raster, vector; graphics <- paint, skeletal, raster, vector, fonts <- operators -> interp;
# cli on top. A library's only include directory is a folder of its own in the build tree that
# holds a link to its source folder, so `#include "raster/..."` compiles only in code that links
# sinew_raster: a file that includes a folder its library does not link fails to build.
function(sinew_headers target visibility folder)
  set(root ${CMAKE_BINARY_DIR}/include/${target})
  file(MAKE_DIRECTORY ${root})
  if(NOT IS_SYMLINK ${root}/${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  endif()
  target_include_directories(${target} ${visibility} ${root})
endfunction()
add_subdirectory(files)
add_subdirectory(graphics)
add_subdirectory(paint)
add_subdirectory(skeletal)
add_subdirectory(raster)
add_subdirectory(fonts)
add_subdirectory(vector)
add_subdirectory(interp)
add_subdirectory(operators)
add_subdirectory(cli)
add_subdirectory(api)
add_subdirectory(python)
add_subdirectory(testsuite)
add_subdirectory(testsuite/security)
add_subdirectory(testsuite/filters)
add_subdirectory(testsuite/render)
add_subdirectory(testsuite/producers)
add_subdirectory(testsuite/skeletal)
add_subdirectory(bench)
add_subdirectory(testsuite/hostile)
add_subdirectory(testsuite/interpreter)
add_subdirectory(testsuite/serve)
if(SINEW_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(packaging)
# The editor's build files go to web-build/, so that <build>/web holds only the bundle that
# `sinew serve` serves.
add_subdirectory(web ${PROJECT_BINARY_DIR}/web-build)
