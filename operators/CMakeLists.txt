add_library(sinew_operators
  array.cpp
  cmap.cpp
  composite_font.cpp
  control.cpp
  device.cpp
  dictionary.cpp
  eps.cpp
  errors.cpp
  file.cpp
  filter.cpp
  font.cpp
  font_programs.cpp
  generic.cpp
  graphics_state.cpp
  image.cpp
  math.cpp
  matrix.cpp
  misc.cpp
  operators.cpp
  paint.cpp
  path.cpp
  pattern.cpp
  shading.cpp
  relational.cpp
  resource_forall.cpp
  show.cpp
  skeletal.cpp
  stack.cpp
  string.cpp
  type.cpp
  user_path.cpp
  vm.cpp
)
sinew_headers(sinew_operators PUBLIC operators)
target_link_libraries(sinew_operators PUBLIC sinew_interp sinew_graphics sinew_paint sinew_skeletal sinew_fonts)

add_subdirectory(tests)
