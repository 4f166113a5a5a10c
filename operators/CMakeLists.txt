add_library(sinew_operators
  array.cpp
  control.cpp
  dictionary.cpp
  errors.cpp
  file.cpp
  filter.cpp
  generic.cpp
  math.cpp
  misc.cpp
  operators.cpp
  relational.cpp
  stack.cpp
  string.cpp
  type.cpp
  vm.cpp
)
target_include_directories(sinew_operators PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sinew_operators PUBLIC sinew_interp)
