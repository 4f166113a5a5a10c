# The browser editor of `sinew serve` (docs/editor.md). esbuild bundles web/src (CodeMirror and
# all, from web/node_modules) into <build>/web, where `sinew serve` finds it beside the
# executable (<exe dir>/../web); it is installed to DATADIR/sinew/web.
#
# The bundle is part of ALL when node and web/node_modules (`npm ci` in web/, which
# tools/setup-debian.sh runs) are there at configure time. Without node_modules but with npm,
# the target sinew_web runs `npm ci` first (it needs the npm registry) and is left out of ALL.
include(GNUInstallDirs)
find_program(SINEW_NODE NAMES node nodejs)
find_program(SINEW_NPM npm)

set(web_out ${PROJECT_BINARY_DIR}/web)
set(web_bundle ${web_out}/editor.js ${web_out}/editor.css ${web_out}/index.html)
file(GLOB web_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*)
list(APPEND web_sources ${CMAKE_CURRENT_SOURCE_DIR}/index.html ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs
     ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json)
set(web_have_modules FALSE)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/esbuild/package.json)
  set(web_have_modules TRUE)
endif()

if(SINEW_NODE AND (web_have_modules OR SINEW_NPM))
  set(web_install_modules)
  if(NOT web_have_modules)
    set(web_install_modules COMMAND ${SINEW_NPM} ci --no-audit --no-fund)
  endif()
  add_custom_command(OUTPUT ${web_bundle}
    ${web_install_modules}
    COMMAND ${SINEW_NODE} build.mjs ${web_out}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    DEPENDS ${web_sources}
    COMMENT "Bundling the editor into ${web_out}" VERBATIM)
  if(web_have_modules)
    add_custom_target(sinew_web ALL DEPENDS ${web_bundle})
  else()
    add_custom_target(sinew_web DEPENDS ${web_bundle})
    message(STATUS "web editor: web/node_modules is missing; `cmake --build . --target sinew_web` runs npm ci")
  endif()
  install(FILES ${web_bundle} DESTINATION ${CMAKE_INSTALL_DATADIR}/sinew/web OPTIONAL)
else()
  message(STATUS "web editor: not bundled (needs node and npm; see docs/editor.md)")
endif()

if(SINEW_NODE)
  # The editor's pure logic: curve fitting, program generation and reading back, Catmull-Rom,
  # the render queue (node's own test runner, no packages needed).
  add_test(NAME web.unit COMMAND ${SINEW_NODE} --test test/unit/ WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # The editor in headless Chromium against `sinew serve` (skipped, 77, without Chromium or
  # web/node_modules).
  add_test(NAME web.browser
    COMMAND ${SINEW_NODE} test/browser/editor.test.mjs --sinew $<TARGET_FILE:sinew> --web ${web_out}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(web.browser PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 180 RUN_SERIAL TRUE)
endif()
