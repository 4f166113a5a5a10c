add_executable(sinew bounding_box.cpp executive.cpp main.cpp options.cpp output.cpp)
target_link_libraries(sinew PRIVATE sinew_operators sinew_raster sinew_vector)
sinew_headers(sinew PRIVATE cli)
# Line editing and history for the interactive executive.
find_library(EDIT_LIBRARY edit)
find_path(EDIT_INCLUDE_DIR editline/readline.h)
if(EDIT_LIBRARY AND EDIT_INCLUDE_DIR)
  target_compile_definitions(sinew PRIVATE SINEW_HAVE_LIBEDIT)
  target_include_directories(sinew PRIVATE ${EDIT_INCLUDE_DIR})
  target_link_libraries(sinew PRIVATE ${EDIT_LIBRARY})
endif()

add_test(NAME cli.executive_prompts
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/executive_test.sh $<TARGET_FILE:sinew>
                 ${CMAKE_CURRENT_SOURCE_DIR}/tests)

# The image module sits beside the executable in the build tree, where sinew looks first.
set_target_properties(sinew_imageio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(sinew sinew_imageio)
include(GNUInstallDirs)
install(TARGETS sinew sinew_imageio
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${SINEW_MODULE_INSTALL_DIR})
add_test(NAME cli.image_module COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/image_module_test.sh $<TARGET_FILE:sinew>)
add_test(NAME cli.gif_output COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/gif_test.sh $<TARGET_FILE:sinew>)
set_tests_properties(cli.gif_output PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME cli.output_targets COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/output_targets_test.sh $<TARGET_FILE:sinew>)
set_tests_properties(cli.output_targets PROPERTIES TIMEOUT 300)
add_test(NAME cli.font_search COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/font_search_test.sh $<TARGET_FILE:sinew>)
set_tests_properties(cli.font_search PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli.eps_files COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/eps_test.sh $<TARGET_FILE:sinew> $<TARGET_FILE:sinew_psnr>)
add_test(NAME cli.eps_fit_page COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/eps_fit_test.sh $<TARGET_FILE:sinew> $<TARGET_FILE:sinew_psnr>)
set_tests_properties(cli.eps_fit_page PROPERTIES TIMEOUT 300)
add_test(NAME cli.gs_command_line COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/gs_command_line_test.sh $<TARGET_FILE:sinew>)
set_tests_properties(cli.gs_command_line PROPERTIES SKIP_RETURN_CODE 77)
