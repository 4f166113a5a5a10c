# The Python bindings (docs/python.md): the package sinew in ${CMAKE_CURRENT_BINARY_DIR}, which
# is importable from the build tree (PYTHONPATH=build/python), its extension _sinew linking
# libsinew. Built with Debian's pybind11 against /usr/bin/python3.
if(SINEW_SANITIZE OR SINEW_TSAN)
  # An instrumented extension cannot be loaded into an uninstrumented python3.
  return()
endif()
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the bindings are built for")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: no Python bindings (tools/setup-debian.sh installs it)")
  return()
endif()

include(GNUInstallDirs)
set(_package ${CMAKE_CURRENT_BINARY_DIR}/sinew)
pybind11_add_module(_sinew module.cpp)
target_link_libraries(_sinew PRIVATE sinew_api)
set_target_properties(_sinew PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_package})
file(MAKE_DIRECTORY ${_package})
foreach(_file __init__.py __init__.pyi _sinew.pyi dask.py py.typed)
  if(NOT IS_SYMLINK ${_package}/${_file})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/sinew/${_file} ${_package}/${_file} SYMBOLIC)
  endif()
endforeach()

add_test(NAME python.bindings
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_sinew.py)
set_tests_properties(python.bindings PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SINEW_SOURCE_DIR=${PROJECT_SOURCE_DIR};SINEW_EXECUTABLE=$<TARGET_FILE:sinew>" TIMEOUT 300)

# Installed where Debian's Python looks under /usr/local (lib/python3.11/dist-packages), the
# extension finding libsinew in the prefix's lib/ through its run path.
set(SINEW_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE PATH "Where the Python package is installed, under the prefix")
file(RELATIVE_PATH _to_lib /prefix/${SINEW_PYTHON_INSTALL_DIR}/sinew /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(_sinew PROPERTIES INSTALL_RPATH "$ORIGIN/${_to_lib}")
install(TARGETS _sinew LIBRARY DESTINATION ${SINEW_PYTHON_INSTALL_DIR}/sinew)
install(FILES sinew/__init__.py sinew/__init__.pyi sinew/_sinew.pyi sinew/dask.py sinew/py.typed
        DESTINATION ${SINEW_PYTHON_INSTALL_DIR}/sinew)

# sinew.dask on a local cluster it starts (python3-distributed; skipped without it).
add_test(NAME python.dask
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_dask.py)
set_tests_properties(python.dask PROPERTIES LABELS dask TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SINEW_EXECUTABLE=$<TARGET_FILE:sinew>")
