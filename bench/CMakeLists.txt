# Benchmarks: Google Benchmark programs on the raster and skeletal layers. The PostScript-level
# comparisons with Ghostscript are shell scripts (run-interp.sh, run-render.sh); see README.md.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: bench/ programs are not built")
  return()
endif()

add_executable(sinew_fill_rate_bench fill_rate.cpp)
target_link_libraries(sinew_fill_rate_bench PRIVATE sinew_raster sinew_graphics benchmark::benchmark_main)

add_executable(sinew_skeletal_bench skeletal_bench.cpp)
target_link_libraries(sinew_skeletal_bench PRIVATE sinew_skeletal sinew_raster sinew_graphics
  benchmark::benchmark_main)
