# libsinew: the public C++ API (include/sinew/sinew.h, docs/api.md), a shared library holding
# every layer; only the API's symbols are exported. The API's own code is an object library
# that the sinew program links too (sinew serve renders through the API).
add_library(sinew_api_objects OBJECT interpreter.cpp page_output.cpp)
set_target_properties(sinew_api_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
sinew_headers(sinew_api_objects PRIVATE api)
target_include_directories(sinew_api_objects PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(sinew_api_objects PUBLIC sinew_operators sinew_raster sinew_vector)

add_library(sinew_api SHARED $<TARGET_OBJECTS:sinew_api_objects>)
add_library(sinew::sinew ALIAS sinew_api)
set_target_properties(sinew_api PROPERTIES OUTPUT_NAME sinew EXPORT_NAME sinew
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(sinew_api PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(sinew_api PUBLIC cxx_std_20)
target_link_libraries(sinew_api PRIVATE sinew_operators sinew_raster sinew_vector)
target_link_options(sinew_api PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
# The image module beside the library, where the loader looks (lib/sinew/ once installed).
add_dependencies(sinew_api sinew_imageio)
add_custom_command(TARGET sinew_api POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:sinew_imageio>
          $<TARGET_FILE_DIR:sinew_api>/$<TARGET_FILE_NAME:sinew_imageio>)

add_executable(sinew_api_tests tests/api_test.cpp tests/threads_test.cpp)
target_link_libraries(sinew_api_tests PRIVATE sinew_api GTest::gtest_main Threads::Threads)
target_compile_definitions(sinew_api_tests PRIVATE SINEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(sinew_api_tests DISCOVERY_TIMEOUT 300)

# Installed: the library, its header, a CMake package (find_package(sinew CONFIG) gives
# sinew::sinew) and sinew.pc. The sinew program and the image module (lib/sinew/, where the
# library looks for it) are installed by cli/.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS sinew_api EXPORT sinewTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/include/sinew/sinew.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sinew)
set(_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/sinew)
install(EXPORT sinewTargets NAMESPACE sinew:: DESTINATION ${_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sinewConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/sinewConfig.cmake INSTALL_DESTINATION ${_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sinewConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sinewConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/sinewConfigVersion.cmake
        DESTINATION ${_cmake_dir})
file(RELATIVE_PATH SINEW_PREFIX_FROM_PC /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${PROJECT_SOURCE_DIR}/cmake/sinew.pc.in ${CMAKE_CURRENT_BINARY_DIR}/sinew.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sinew.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
