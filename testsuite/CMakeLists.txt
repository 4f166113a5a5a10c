add_executable(sinew_psnr tools/psnr.cpp)
# Linked with the image module's objects, so that it runs from any directory.
target_link_libraries(sinew_psnr PRIVATE sinew_raster sinew_imageio_objects)
add_executable(sinew_ink_difference tools/ink_difference.cpp)
target_link_libraries(sinew_ink_difference PRIVATE sinew_raster sinew_imageio_objects)
add_executable(sinew_color_pixels tools/color_pixels.cpp)
target_link_libraries(sinew_color_pixels PRIVATE sinew_raster sinew_imageio_objects)

# The PostScript operator tests: each file of ops/ runs through `sinew test` (the runner users
# have, on harness.ps) under sinew and, when Ghostscript is installed, under gs too, which proves
# the expectations (--against gs fails where the two disagree). The conformance test compares
# sinew's text output with Ghostscript's, program by program.
find_program(GHOSTSCRIPT gs)

file(GLOB SINEW_OPERATOR_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ops/*.ps)
foreach(test_file IN LISTS SINEW_OPERATOR_TESTS)
  get_filename_component(family ${test_file} NAME_WE)
  add_test(NAME ops.${family}.sinew
           COMMAND $<TARGET_FILE:sinew> test -j1 ops/${family}.ps
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(ops.${family}.sinew PROPERTIES TIMEOUT 60)
  if(GHOSTSCRIPT)
    add_test(NAME ops.${family}.gs
             COMMAND $<TARGET_FILE:sinew> test -j1 --against ${GHOSTSCRIPT} ops/${family}.ps
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(ops.${family}.gs PROPERTIES TIMEOUT 60)
  endif()
endforeach()

if(GHOSTSCRIPT)
  add_test(NAME conformance
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/conformance/compare.sh $<TARGET_FILE:sinew> ${GHOSTSCRIPT}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/conformance)
  set_tests_properties(conformance PROPERTIES TIMEOUT 300)
endif()

# Every step of docs/tutorial.md is a runnable program that draws (under SAFER, in its ink).
file(GLOB SINEW_TUTORIAL_STEPS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/examples/tutorial/*.ps)
foreach(step IN LISTS SINEW_TUTORIAL_STEPS)
  get_filename_component(name ${step} NAME_WE)
  add_test(NAME docs.tutorial.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/renders_ink.sh $<TARGET_FILE:sinew>
                   $<TARGET_FILE:sinew_color_pixels> ${step} 26 51 128)
endforeach()
