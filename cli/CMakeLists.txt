include(GNUInstallDirs)
add_executable(sinew batch.cpp batch_report.cpp bounding_box.cpp document_info.cpp executive.cpp main.cpp options.cpp
               output.cpp resources.cpp serve.cpp serve_files.cpp serve_render.cpp serve_strokes.cpp
               child_processes.cpp test_report.cpp test_results.cpp test_runner.cpp)
target_link_libraries(sinew PRIVATE sinew_operators sinew_raster sinew_vector)
# sinew serve: cpp-httplib (Debian builds it as a library; its pkg-config file gives the
# definitions its header must be read with) and nlohmann-json (header-only, also the batch
# report), rendering through the public API (api/), whose code is linked in.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(sinew PRIVATE sinew_api_objects PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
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
set_tests_properties(cli.executive_prompts PROPERTIES SKIP_RETURN_CODE 77)

# The image module sits beside the executable in the build tree, where sinew looks first.
set_target_properties(sinew_imageio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(sinew sinew_imageio)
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

# sinew's resources (the test harness and the stroke library) go to DATADIR/sinew; the build
# tree holds a copy at the same place relative to the executable, so that sinew finds its own
# resources wherever it runs from (cli/resources.cpp).
set(SINEW_DATA_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/sinew")
file(RELATIVE_PATH _data_from_bindir "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/sinew")
target_compile_definitions(sinew PRIVATE SINEW_DATA_FROM_BINDIR="${_data_from_bindir}"
                                         SINEW_DATA_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/sinew")
set(_build_data_dir "${CMAKE_CURRENT_BINARY_DIR}/${_data_from_bindir}")
file(GLOB SINEW_STROKE_LIBRARY CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/samples/strokes/*.ps)
set(_resource_copies)
foreach(source IN LISTS SINEW_STROKE_LIBRARY ITEMS ${PROJECT_SOURCE_DIR}/testsuite/harness.ps)
  get_filename_component(leaf ${source} NAME)
  set(copy ${_build_data_dir}/${leaf})
  if(NOT leaf STREQUAL "harness.ps")
    set(copy ${_build_data_dir}/strokes/${leaf})
  endif()
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy ${source} ${copy} DEPENDS ${source}
                     COMMENT "" VERBATIM)
  list(APPEND _resource_copies ${copy})
endforeach()
add_custom_target(sinew_resources ALL DEPENDS ${_resource_copies})
add_dependencies(sinew sinew_resources)
install(FILES ${PROJECT_SOURCE_DIR}/testsuite/harness.ps DESTINATION ${SINEW_DATA_INSTALL_DIR})
install(FILES ${SINEW_STROKE_LIBRARY} DESTINATION ${SINEW_DATA_INSTALL_DIR}/strokes)

add_test(NAME cli.test_runner
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_runner_check.py $<TARGET_FILE:sinew>
                 ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_runner)
set_tests_properties(cli.test_runner PROPERTIES TIMEOUT 120)
# The worked example of docs/testing.md passes, under Ghostscript too where it is installed.
find_program(GHOSTSCRIPT gs)
set(_against_gs)
if(GHOSTSCRIPT)
  set(_against_gs --against ${GHOSTSCRIPT})
endif()
add_test(NAME docs.testing_example COMMAND $<TARGET_FILE:sinew> test ${_against_gs} rounding_test.ps
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/docs/examples/testing)
add_test(NAME cli.gs_command_line COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/gs_command_line_test.sh $<TARGET_FILE:sinew>)
set_tests_properties(cli.gs_command_line PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli.batch COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/batch_check.py $<TARGET_FILE:sinew>)
set_tests_properties(cli.batch PROPERTIES TIMEOUT 120)
