# The producers corpus (issue 13): PostScript made by the programs people use - groff, enscript,
# a2ps, cairo, matplotlib, LaTeX with dvips, poppler's pdftops, Ghostscript's ps2write - from the
# sources in sources/, regenerated into the build tree by generate.sh (the fixture test), then
# every page rendered by sinew and Ghostscript at 100 and 150 dpi (same page count, PSNR at least
# 28 dB per page) and the metrics of every font the program uses compared (metrics.ps). A file
# whose producer is not installed is skipped, with the reason; `ctest -L producers` runs them all.
find_program(GHOSTSCRIPT gs)
set(producers_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(producers_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
file(STRINGS ${producers_dir}/names.txt producers_names)
set(SINEW_PRODUCERS_MIN_PSNR 28)

# Expected to fail: tests named producers.expected_failure.* and marked WILL_FAIL, so that a file
# that starts passing shows up as a failure asking for its entry to go. name:reason; an entry
# covers the file's render and metrics tests (name.render or name.metrics: only that one).
# None at present: every page of every producer file meets the bar.
set(SINEW_PRODUCERS_EXPECTED_TO_FAIL)

add_test(NAME producers.generate COMMAND ${producers_dir}/generate.sh ${producers_corpus})
set_tests_properties(producers.generate PROPERTIES FIXTURES_SETUP producers_corpus LABELS producers TIMEOUT 300)

function(producers_test kind name)
  string(REGEX MATCH "^[a-z]+" check ${kind})  # render or metrics
  set(reason)
  foreach(entry IN LISTS SINEW_PRODUCERS_EXPECTED_TO_FAIL)
    if(entry MATCHES "^${name}(\\.${check})?:(.*)$")
      set(reason ${CMAKE_MATCH_2})
    endif()
  endforeach()
  if(reason)
    set(test producers.expected_failure.${kind})
  else()
    set(test producers.${kind})
  endif()
  add_test(NAME ${test} COMMAND ${ARGN})
  set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED producers_corpus LABELS producers
                       SKIP_RETURN_CODE 77 TIMEOUT 300)
  if(reason)
    set_tests_properties(${test} PROPERTIES WILL_FAIL TRUE)
  endif()
endfunction()

foreach(name IN LISTS producers_names)
  foreach(dpi 100 150)
    producers_test(render.${name}.${dpi}dpi ${name} ${producers_dir}/render.sh $<TARGET_FILE:sinew>
                   $<TARGET_FILE:sinew_psnr> "${GHOSTSCRIPT}" ${producers_corpus}/${name}.ps ${dpi}
                   ${SINEW_PRODUCERS_MIN_PSNR})
  endforeach()
  producers_test(metrics.${name} ${name} ${producers_dir}/metrics.sh $<TARGET_FILE:sinew> "${GHOSTSCRIPT}"
                 ${producers_corpus}/${name}.ps)
endforeach()

# Text stays text in sinew's PDF (issue 16): fonts embedded and subset, 99% of the words of gs
# pdfwrite's PDF, and poppler's renders of the two PDFs alike to 35 dB at 100 dpi. Below that:
# latex-article 33 dB (sinew places glyphs at their exact positions, pdfwrite by the font's
# widths with TJ corrections) and 96% of the words, matplotlib-type42 93%: in the maths,
# pdftotext joins sub- and superscripts differently (xi2 / x 2), and gs maps TeX's unnamed math
# glyphs (summationdisplay, integraldisplay) to their codes (X, Z), which sinew leaves unmapped.
foreach(entry groff-ms:35:99 groff-man:35:99 latex-article:33:96 matplotlib-type42:35:93 pdftops-level2:35:99
              ps2write:35:99)
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 name)
  list(GET entry 1 min_db)
  list(GET entry 2 min_words)
  producers_test(text_as_text.${name} ${name} ${CMAKE_SOURCE_DIR}/testsuite/render/text_as_text.sh
                 $<TARGET_FILE:sinew> $<TARGET_FILE:sinew_common_psnr> ${producers_corpus}/${name}.ps ${min_db}
                 ${min_words})
endforeach()
