add_library(sinew_interp
  dict.cpp
  file_policy.cpp
  format.cpp
  interpreter.cpp
  scanner.cpp
  stream.cpp
  vm.cpp
)
target_include_directories(sinew_interp PUBLIC ${PROJECT_SOURCE_DIR})
add_subdirectory(tests)
