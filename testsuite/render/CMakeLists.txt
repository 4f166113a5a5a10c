# Rendering conformance: sinew's pages against Ghostscript's, its banded and threaded renderings
# against each other, and its vector output read back by other programs. Tests that need a
# program that is not installed exit 77 and are reported as skipped.
find_program(GHOSTSCRIPT gs)
set(render_dir ${CMAKE_CURRENT_SOURCE_DIR})
# The corpus lives in shared/, beside the checkout (../shared/corpus/ps).
get_filename_component(_sinew_default_corpus ${PROJECT_SOURCE_DIR}/../shared/corpus/ps ABSOLUTE)
if(NOT EXISTS ${_sinew_default_corpus})
  set(_sinew_default_corpus /work/shared/corpus/ps)
endif()
set(SINEW_CORPUS_DIR ${_sinew_default_corpus} CACHE PATH "Folder of the PostScript test corpus")

# Renderings that do not reach the bar yet (file.dpi, or format.file for vector read-back): their
# tests are named render.known_failure.* and marked WILL_FAIL, so that reaching the bar shows up
# as a failure that asks for the entry to be taken off this list.
# pdf.golfer: PDF keeps strokes as strokes (issue 16), and poppler stroke-adjusts golfer's 0.2 pt
# speed lines to whole dark pixels where sinew's raster antialiases them at its one-pixel minimum
# (29 dB; Ghostscript's pdfwrite PDF of the page reads back at 26 dB against the same raster).
# PDF text (docs/vector-text.md) is placed at the exact pen position; the raster rounds each
# glyph's origin to the pixel grid as gs's character cache does, so pages of large or many glyphs
# read back 18-29 dB against sinew's own raster (and 29-40 dB against gs pdfwrite's PDF).
set(SINEW_KNOWN_BELOW_BAR pdf.golfer pdf.alphabet pdf.chess pdf.waterfal pdf.sample.fig4-assortment.page1
    pdf.sample.higher-order.page1 pdf.sample.anchoring.page1)
set(SINEW_CORPUS_MIN_PSNR 28)

function(sinew_skippable_test name)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endfunction()

file(GLOB corpus_files ${SINEW_CORPUS_DIR}/*.ps ${SINEW_CORPUS_DIR}/*.eps)
foreach(file IN LISTS corpus_files)
  get_filename_component(stem ${file} NAME_WE)
  foreach(dpi 150 300)
    list(FIND SINEW_KNOWN_BELOW_BAR ${stem}.${dpi} known)
    if(known EQUAL -1)
      set(name render.corpus.${stem}.${dpi}dpi)
    else()
      set(name render.known_failure.${stem}.${dpi}dpi)
    endif()
    sinew_skippable_test(${name} ${render_dir}/compare_with_gs.sh $<TARGET_FILE:sinew>
                         $<TARGET_FILE:sinew_psnr> "${GHOSTSCRIPT}" ${file} ${dpi} ${SINEW_CORPUS_MIN_PSNR})
    if(NOT known EQUAL -1)
      set_tests_properties(${name} PROPERTIES WILL_FAIL TRUE)
    endif()
  endforeach()
endforeach()

# Feature pages at 72 dpi against Ghostscript. A page NAME.ps with a NAME.gs.ps beside it is
# sinew-only (skeletal strokes): Ghostscript draws the equivalent plain PostScript instead.
file(GLOB golden_files ${render_dir}/golden/*.ps)
list(FILTER golden_files EXCLUDE REGEX "\\.gs\\.ps$")
foreach(file IN LISTS golden_files)
  get_filename_component(stem ${file} NAME_WE)
  set(gs_file ${render_dir}/golden/${stem}.gs.ps)
  if(NOT EXISTS ${gs_file})
    set(gs_file ${file})
  endif()
  set(min_psnr 30)
  # Shadings: gs paints them aliased (any pixel they touch), sinew antialiased at their edges.
  if(stem STREQUAL "shadings")
    set(min_psnr 28)
  endif()
  sinew_skippable_test(render.golden.${stem} ${render_dir}/compare_with_gs.sh $<TARGET_FILE:sinew>
                       $<TARGET_FILE:sinew_psnr> "${GHOSTSCRIPT}" ${file} 72 ${min_psnr} ${gs_file})
endforeach()

# Smooth shadings of every type (issue 14) also at the producers' resolutions.
foreach(dpi 100 150)
  sinew_skippable_test(render.golden.shadings.${dpi}dpi ${render_dir}/compare_with_gs.sh $<TARGET_FILE:sinew>
                       $<TARGET_FILE:sinew_psnr> "${GHOSTSCRIPT}" ${render_dir}/golden/shadings.ps ${dpi} 28)
endforeach()

# Text in font programs read through FreeType (Type 42, CFF; testsuite/fonts/make_test_fonts.py
# makes these pages) also at the resolutions issue 13 asks for.
foreach(stem type42_text cff_text cairo_type42)
  foreach(dpi 100 150)
    sinew_skippable_test(render.golden.${stem}.${dpi}dpi ${render_dir}/compare_with_gs.sh $<TARGET_FILE:sinew>
                         $<TARGET_FILE:sinew_psnr> "${GHOSTSCRIPT}" ${render_dir}/golden/${stem}.ps ${dpi} 28)
  endforeach()
endforeach()

# PDF, SVG and EPS output read back by pdftoppm, rsvg-convert and Ghostscript.
add_executable(sinew_common_psnr common_psnr.cpp)
target_link_libraries(sinew_common_psnr PRIVATE sinew_raster sinew_imageio_objects)
foreach(file IN LISTS corpus_files)
  get_filename_component(stem ${file} NAME_WE)
  foreach(format pdf svg eps)
    list(FIND SINEW_KNOWN_BELOW_BAR ${format}.${stem} known)
    if(known EQUAL -1)
      set(name render.vector.${format}.${stem})
    else()
      set(name render.known_failure.vector.${format}.${stem})
    endif()
    sinew_skippable_test(${name} ${render_dir}/vector_roundtrip.sh
                         $<TARGET_FILE:sinew> $<TARGET_FILE:sinew_common_psnr> ${format} ${file} 150 30)
    if(NOT known EQUAL -1)
      set_tests_properties(${name} PROPERTIES WILL_FAIL TRUE)
    endif()
  endforeach()
endforeach()

# Every page of every sample the same way (run from the source root, where their library is).
foreach(sample fig1-letter-s:1 fig4-assortment:1 fig5-joints:1 fig8-fish:1 higher-order:2
               recursive:2 anchoring:1 speedlines:1 examples:1 animation:9)
  string(REPLACE ":" ";" sample ${sample})
  list(GET sample 0 stem)
  list(GET sample 1 pages)
  foreach(page RANGE 1 ${pages})
    foreach(format pdf svg eps)
      list(FIND SINEW_KNOWN_BELOW_BAR ${format}.sample.${stem}.page${page} known)
      if(known EQUAL -1)
        set(name render.vector.${format}.sample.${stem}.page${page})
      else()
        set(name render.known_failure.vector.${format}.sample.${stem}.page${page})
      endif()
      sinew_skippable_test(${name} ${render_dir}/vector_roundtrip.sh $<TARGET_FILE:sinew>
                           $<TARGET_FILE:sinew_common_psnr> ${format} samples/${stem}.ps 150 30
                           -dNOSAFER -dFirstPage=${page} -dLastPage=${page})
      set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      if(NOT known EQUAL -1)
        set_tests_properties(${name} PROPERTIES WILL_FAIL TRUE)
      endif()
    endforeach()
  endforeach()
endforeach()

# What vector output keeps whatever reads it (issue 16, vector_structure.sh): the drawing does
# not depend on -r, it agrees with Ghostscript's pdfwrite, EPS boxes are the marks painted, and
# SOURCE_DATE_EPOCH makes the file reproducible; qpdf --check passes on every PDF written.
# Pages without text and without device-pixel snapping (Illustrator's files snap, and glyphs are
# placed on device pixels), so that -r cannot move what they draw.
foreach(stem clip dashes fill_rules strokes images color-spaces)
  sinew_skippable_test(render.vector.structure.resolution.${stem} ${render_dir}/vector_structure.sh
                       $<TARGET_FILE:sinew> $<TARGET_FILE:sinew_common_psnr> resolution
                       ${render_dir}/golden/${stem}.ps 50)
  sinew_skippable_test(render.vector.structure.gs.${stem} ${render_dir}/vector_structure.sh
                       $<TARGET_FILE:sinew> $<TARGET_FILE:sinew_common_psnr> gs ${render_dir}/golden/${stem}.ps 35)
endforeach()
# Corpus pages against gs's pdfwrite; tiger snaps to device pixels, so it is made at pdfwrite's
# own resolution, 720 dpi.
foreach(stem escher snowflak colorcir)
  sinew_skippable_test(render.vector.structure.gs.${stem} ${render_dir}/vector_structure.sh
                       $<TARGET_FILE:sinew> $<TARGET_FILE:sinew_common_psnr> gs ${SINEW_CORPUS_DIR}/${stem}.ps 35)
endforeach()
sinew_skippable_test(render.vector.structure.gs.tiger ${render_dir}/vector_structure.sh
                     $<TARGET_FILE:sinew> $<TARGET_FILE:sinew_common_psnr> gs ${SINEW_CORPUS_DIR}/tiger.eps 35 -r720)
foreach(stem golfer tiger)
  sinew_skippable_test(render.vector.structure.bbox.${stem} ${render_dir}/vector_structure.sh
                       $<TARGET_FILE:sinew> $<TARGET_FILE:sinew_common_psnr> bbox ${SINEW_CORPUS_DIR}/${stem}.eps 1)
endforeach()
# Hairlines and thin strokes under odd CTMs, in every format at the readers' 100 dpi.
set(hairlines ${render_dir}/vector/hairlines.ps)
foreach(format pdf svg eps)
  sinew_skippable_test(render.vector.${format}.hairlines ${render_dir}/vector_roundtrip.sh $<TARGET_FILE:sinew>
                       $<TARGET_FILE:sinew_common_psnr> ${format} ${hairlines} 100 30)
endforeach()
foreach(check resolution:50 gs:35)
  string(REPLACE ":" ";" check ${check})
  list(GET check 0 what)
  list(GET check 1 min)
  sinew_skippable_test(render.vector.structure.${what}.hairlines ${render_dir}/vector_structure.sh
                       $<TARGET_FILE:sinew> $<TARGET_FILE:sinew_common_psnr> ${what} ${hairlines} ${min})
endforeach()
# SVG strokes read back by librsvg at 100 dpi.
foreach(stem strokes dashes clip)
  sinew_skippable_test(render.vector.svg.100dpi.${stem} ${render_dir}/vector_roundtrip.sh $<TARGET_FILE:sinew>
                       $<TARGET_FILE:sinew_common_psnr> svg ${render_dir}/golden/${stem}.ps 100 30)
endforeach()
sinew_skippable_test(render.vector.structure.reproducible ${render_dir}/vector_structure.sh
                     $<TARGET_FILE:sinew> $<TARGET_FILE:sinew_common_psnr> reproducible
                     ${SINEW_CORPUS_DIR}/golfer.eps "golfer art+")

# Banded and unbanded, one thread and two: the same bytes.
add_executable(sinew_render_bands render_bands.cpp)
target_link_libraries(sinew_render_bands PRIVATE sinew_operators sinew_raster sinew_imageio_objects)
foreach(stem tiger escher)
  file(GLOB file ${SINEW_CORPUS_DIR}/${stem}.*ps)
  if(file)
    sinew_skippable_test(render.bands.${stem} $<TARGET_FILE:sinew_render_bands> ${file} 150)
  endif()
endforeach()
sinew_skippable_test(render.bands.golden_images $<TARGET_FILE:sinew_render_bands>
                     ${render_dir}/golden/images.ps 150)

# CID-keyed fonts as pdftops -level3 writes them, from a PDF made here with cairo (Noto CJK).
sinew_skippable_test(render.producer.cid_fonts_pdftops ${render_dir}/cid_fonts_from_pdftops.sh
                     $<TARGET_FILE:sinew> $<TARGET_FILE:sinew_psnr> "${GHOSTSCRIPT}" ${SINEW_CORPUS_MIN_PSNR})

# Text stays text in PDF (issue 16, text_as_text.sh): alphabet.ps against gs pdfwrite's PDF. Its
# 50-point glyphs read back at 29 dB, not 35: pdfwrite places glyphs by the font's widths with
# TJ corrections, sinew at the exact pen positions, a few hundredths of a point apart.
sinew_skippable_test(render.text_as_text.alphabet ${render_dir}/text_as_text.sh $<TARGET_FILE:sinew>
                     $<TARGET_FILE:sinew_common_psnr> ${SINEW_CORPUS_DIR}/alphabet.ps 28 99)
