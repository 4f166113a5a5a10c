# libFuzzer targets. Configure with
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DSINEW_FUZZ=ON -DSINEW_SANITIZE=ON
# and run them with fuzz/run-all.sh SECONDS (the charstring and CMap fuzzers are built in fonts/).
set(SINEW_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined)

# The libraries under test get libFuzzer's coverage instrumentation.
foreach(library sinew_files sinew_graphics sinew_paint sinew_skeletal sinew_raster sinew_fonts sinew_vector sinew_interp sinew_operators)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

# What the whole-program fuzzers share: the job they run in, the operator-program encoding.
add_library(sinew_fuzz_support STATIC fuzz_job.cpp program_encoding.cpp)
target_compile_options(sinew_fuzz_support PRIVATE -fsanitize=fuzzer-no-link)
target_link_libraries(sinew_fuzz_support PUBLIC sinew_operators sinew_raster)
sinew_headers(sinew_fuzz_support PUBLIC fuzz)

function(sinew_fuzzer name)
  add_executable(sinew_${name}_fuzzer ${name}_fuzzer.cpp)
  target_compile_options(sinew_${name}_fuzzer PRIVATE ${SINEW_FUZZ_FLAGS})
  target_link_options(sinew_${name}_fuzzer PRIVATE ${SINEW_FUZZ_FLAGS})
  target_link_libraries(sinew_${name}_fuzzer PRIVATE ${ARGN})
endfunction()

sinew_fuzzer(scanner sinew_interp)
sinew_fuzzer(filters sinew_interp)
sinew_fuzzer(interpreter sinew_fuzz_support)
sinew_fuzzer(program sinew_fuzz_support)
sinew_fuzzer(skeletal sinew_skeletal)
sinew_fuzzer(shading sinew_fuzz_support)

# Translates PostScript files into seeds for the program fuzzer (fuzz/run-all.sh runs it).
add_executable(sinew_program_seeds program_seeds.cpp)
target_link_libraries(sinew_program_seeds PRIVATE sinew_fuzz_support)
