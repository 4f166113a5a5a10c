# libFuzzer targets. Configure with
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DSINEW_FUZZ=ON -DSINEW_SANITIZE=ON
# and run them with fuzz/run-all.sh SECONDS.
set(SINEW_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined)

# The libraries under test get libFuzzer's coverage instrumentation.
foreach(library sinew_graphics sinew_skeletal sinew_raster sinew_fonts sinew_vector sinew_interp sinew_operators)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

function(sinew_fuzzer name)
  add_executable(sinew_${name}_fuzzer ${name}_fuzzer.cpp)
  target_compile_options(sinew_${name}_fuzzer PRIVATE ${SINEW_FUZZ_FLAGS})
  target_link_options(sinew_${name}_fuzzer PRIVATE ${SINEW_FUZZ_FLAGS})
  target_link_libraries(sinew_${name}_fuzzer PRIVATE ${ARGN})
endfunction()

sinew_fuzzer(scanner sinew_interp)
sinew_fuzzer(interpreter sinew_operators sinew_raster)
sinew_fuzzer(skeletal sinew_skeletal)
