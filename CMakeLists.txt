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

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(SINEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

enable_testing()
find_package(GTest REQUIRED)
# Test discovery runs when the tests run, not at build time: loading OpenImageIO on a busy
# machine can take longer than discovery's default 5 s.
set(CMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE PRE_TEST)
find_package(Threads REQUIRED)

# One library per folder; each lists only the layers below it, so the build enforces the
# direction of dependency: graphics <- skeletal, raster, vector, fonts <- operators -> interp; cli on top.
add_subdirectory(graphics)
add_subdirectory(skeletal)
add_subdirectory(raster)
add_subdirectory(fonts)
add_subdirectory(vector)
add_subdirectory(interp)
add_subdirectory(operators)
add_subdirectory(cli)
add_subdirectory(testsuite)
add_subdirectory(testsuite/security)
add_subdirectory(testsuite/filters)
add_subdirectory(testsuite/render)
add_subdirectory(testsuite/skeletal)
add_subdirectory(bench)
add_subdirectory(testsuite/hostile)
add_subdirectory(testsuite/interpreter)
if(SINEW_FUZZ)
  add_subdirectory(fuzz)
endif()
