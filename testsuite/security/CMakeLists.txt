# Security probes: each escape attempt (most from Ghostscript's SAFER history) prints the
# outcome it got; the expected text says what it must get. The same operations under -dNOSAFER
# really work on files in a temporary directory.
foreach(probe safer_read safer_write safer_devices safer_unlock)
  add_test(NAME security.${probe}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_probe.sh $<TARGET_FILE:sinew>
                   ${CMAKE_CURRENT_SOURCE_DIR}/${probe}.ps ${CMAKE_CURRENT_SOURCE_DIR}/${probe}.expected)
endforeach()
add_test(NAME security.nosafer_works
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_probe.sh $<TARGET_FILE:sinew>
                 ${CMAKE_CURRENT_SOURCE_DIR}/nosafer_works.ps ${CMAKE_CURRENT_SOURCE_DIR}/nosafer_works.expected
                 -dNOSAFER)
