# Skeletal strokes against plain PostScript: each NAME.ps applies a skeletal stroke, NAME.gs.ps
# paints what the contract says it must (mostly stroke with butt caps, or the polygons of a width
# profile or a shear), rendered by Ghostscript; the two pages must agree to within MIN dB at
# 150 dpi. Skipped (77) without Ghostscript. operators.ps checks the operators' state and errors.
find_program(GHOSTSCRIPT gs)
set(skeletal_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(SINEW_SKELETAL_MIN_PSNR 33)

# Pages that do not reach the bar yet; marked WILL_FAIL so that reaching it asks to be listed off.
set(SINEW_SKELETAL_KNOWN_BELOW_BAR)

file(GLOB skeletal_pages ${skeletal_dir}/*.ps)
list(FILTER skeletal_pages EXCLUDE REGEX "\\.gs\\.ps$")
list(FILTER skeletal_pages EXCLUDE REGEX "/operators\\.ps$")
foreach(file IN LISTS skeletal_pages)
  get_filename_component(stem ${file} NAME_WE)
  list(FIND SINEW_SKELETAL_KNOWN_BELOW_BAR ${stem} known)
  if(known EQUAL -1)
    set(name skeletal.equivalence.${stem})
  else()
    set(name skeletal.known_failure.${stem})
  endif()
  add_test(NAME ${name}
           COMMAND ${PROJECT_SOURCE_DIR}/testsuite/render/compare_with_gs.sh $<TARGET_FILE:sinew>
                   $<TARGET_FILE:sinew_psnr> "${GHOSTSCRIPT}" ${file} 150 ${SINEW_SKELETAL_MIN_PSNR}
                   ${skeletal_dir}/${stem}.gs.ps)
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  if(NOT known EQUAL -1)
    set_tests_properties(${name} PROPERTIES WILL_FAIL TRUE)
  endif()
endforeach()

# One-colour bands against plain stroke by ink (ink/*.ps draw each band with a skeletal stroke
# under sinew and with stroke under Ghostscript): at most 1 % of the ink pixels may differ.
set(SINEW_SKELETAL_MAX_INK_DIFFERENCE 0.01)
file(GLOB ink_pages ${skeletal_dir}/ink/*.ps)
foreach(file IN LISTS ink_pages)
  get_filename_component(stem ${file} NAME_WE)
  foreach(dpi 100 150)
    add_test(NAME skeletal.ink.${stem}.${dpi}dpi
             COMMAND ${skeletal_dir}/compare_ink_with_gs.sh $<TARGET_FILE:sinew>
                     $<TARGET_FILE:sinew_ink_difference> "${GHOSTSCRIPT}" ${file} ${dpi}
                     ${SINEW_SKELETAL_MAX_INK_DIFFERENCE})
    set_tests_properties(skeletal.ink.${stem}.${dpi}dpi PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
endforeach()

add_test(NAME skeletal.operators
         COMMAND $<TARGET_FILE:sinew> test -j1 skeletal/operators.ps
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/testsuite)
set_tests_properties(skeletal.operators PROPERTIES TIMEOUT 120)

# Regression tests named after the defects of issue 15: each regressions/NAME.ps declares in
# %check lines how it must render (colours counted in boxes, stderr notes; check.sh).
file(GLOB skeletal_regressions CONFIGURE_DEPENDS ${skeletal_dir}/regressions/*.ps)
foreach(file IN LISTS skeletal_regressions)
  get_filename_component(stem ${file} NAME_WE)
  add_test(NAME skeletal.regression.${stem}
           COMMAND ${skeletal_dir}/regressions/check.sh $<TARGET_FILE:sinew>
                   $<TARGET_FILE:sinew_color_pixels> ${file}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(skeletal.regression.${stem} PROPERTIES TIMEOUT 300)
endforeach()
