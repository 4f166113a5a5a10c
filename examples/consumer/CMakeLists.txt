# A program that uses an installed sinew: configure with
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<sinew's install prefix>
# (tools/check-install.sh does, against a temporary prefix, in CI).
cmake_minimum_required(VERSION 3.20)
project(sinew_consumer LANGUAGES CXX)
find_package(sinew 0.1 CONFIG REQUIRED)
add_executable(render_page render_page.cpp)
target_link_libraries(render_page PRIVATE sinew::sinew)
