add_library(sinew_graphics
  geometry.cpp
  path.cpp
)
target_include_directories(sinew_graphics PUBLIC ${PROJECT_SOURCE_DIR})
