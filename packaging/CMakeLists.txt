# What `cmake --install` puts beside the program (cli/ installs sinew, its image module and its
# resources): the documentation, the man page, shell completion; and the Debian package.
include(GNUInstallDirs)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The man page is written from the Markdown documentation, so the two cannot disagree.
set(SINEW_MAN_SOURCES ${PROJECT_SOURCE_DIR}/docs/command-line.md ${PROJECT_SOURCE_DIR}/docs/testing.md
                      ${PROJECT_SOURCE_DIR}/docs/batch.md
                      ${PROJECT_SOURCE_DIR}/docs/serve.md)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/sinew.1
                   COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/md2man.py
                           ${CMAKE_CURRENT_BINARY_DIR}/sinew.1 ${PROJECT_VERSION} ${SINEW_MAN_SOURCES}
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/md2man.py ${SINEW_MAN_SOURCES} VERBATIM)
add_custom_target(sinew_man_page ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/sinew.1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sinew.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

install(FILES completion/sinew.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME sinew)
install(FILES completion/_sinew DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)

install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "*.gif" PATTERN "*.svg" PATTERN "*.ps")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/samples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/samples
        FILES_MATCHING PATTERN "*.ps" PATTERN "*.md")

# cpack -G DEB: dpkg-shlibdeps finds the libraries the program and the image module need.
set(CPACK_PACKAGE_NAME sinew)
set(CPACK_PACKAGE_VENDOR "the sinew project")
set(CPACK_PACKAGE_CONTACT "sinew maintainers <sinew@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "PostScript interpreter with skeletal strokes, and a PostScript test runner")
set(CPACK_PACKAGE_DESCRIPTION
    "sinew runs PostScript programs and writes their pages as PNG, TIFF, JPEG, EXR, GIF, PDF, SVG or EPS. It extends stroke with skeletal strokes (pictures bent along paths), and runs users' PostScript tests (sinew test) with TAP or JUnit output, under Ghostscript too.")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
include(CPack)

add_test(NAME install.layout
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_layout_test.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(install.layout PROPERTIES TIMEOUT 300)
# A clean Debian 12 chroot (debootstrap) with the .deb installed: only as root with debootstrap
# and a reachable mirror (or a cached chroot); skipped otherwise.
add_test(NAME install.debian_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/deb_chroot_test.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(install.debian_package PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 1800)
