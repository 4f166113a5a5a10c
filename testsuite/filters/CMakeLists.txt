# Filter and file-operator programs whose output must equal Ghostscript 10's (recorded with
# gs -q -dNODISPLAY -dBATCH -dNOPAUSE into the .expected files).
foreach(program decoders encoders eexec_binary eexec_hex eexec_string exec_filters gc_references subfile_readahead lineedit flate_inline)
  add_test(NAME filters.${program}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_compare.sh $<TARGET_FILE:sinew>
                   ${CMAKE_CURRENT_SOURCE_DIR}/${program}.ps)
endforeach()
