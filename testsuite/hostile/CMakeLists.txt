# Hostile programs (and the inputs the fuzzers found, in regressions/): each must end by itself
# within its budgets with the PostScript error it expects, exit status 1, and no crash.
file(GLOB SINEW_HOSTILE_PROGRAMS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.ps ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*.ps)
foreach(program IN LISTS SINEW_HOSTILE_PROGRAMS)
  get_filename_component(name ${program} NAME_WE)
  get_filename_component(folder ${program} DIRECTORY)
  if(folder MATCHES "regressions$")
    set(name regression.${name})
  endif()
  add_test(NAME hostile.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-hostile.sh $<TARGET_FILE:sinew> ${program})
  set_tests_properties(hostile.${name} PROPERTIES TIMEOUT 300)
endforeach()

# With no budget options, the defaults still end runaway programs.
add_test(NAME hostile.default_budgets
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/default-budgets.sh $<TARGET_FILE:sinew>
                 ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(hostile.default_budgets PROPERTIES TIMEOUT 900 LABELS slow)

# Nothing lost: pages shown before a failure are written; a failed write leaves no file;
# output bytes do not depend on the thread count.
add_test(NAME hostile.output
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output-test.sh $<TARGET_FILE:sinew>
                 ${CMAKE_CURRENT_SOURCE_DIR}/output)
set_tests_properties(hostile.output PROPERTIES TIMEOUT 120)
