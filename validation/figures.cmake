# Figures of the validation report. Two uses of this one file:
#  - included at the end of validation/CMakeLists.txt: defines the CTest
#    `validation.figures` (after the cases, before `validation.report`);
#  - run by that test with `cmake -P`: renders every plots/*.spec with
#    `imra plot SPEC --results-dir <out>/results -o <out>/figures` from the results
#    the cases keep (imra-validate --results), and writes <out>/figures.md, the
#    fragment make_report.cmake embeds in REPORT.md (relative links figures/*.png).
# A spec's caption is its `$ caption:` comment line (plots/README.md).
if(NOT CMAKE_SCRIPT_MODE_FILE)
  if(TARGET imra_figures)
    imra_test(NAME validation.figures LABELS validation report TIMEOUT 300 DEPENDS ${IMRA_CASE_TESTS}
              COMMAND ${CMAKE_COMMAND} -DIMRA=$<TARGET_FILE:imra> -DPLOTS=${CMAKE_SOURCE_DIR}/plots
                      -DOUT=${IMRA_VALIDATION_OUT} -P ${CMAKE_CURRENT_LIST_FILE})
    set_property(TEST validation.report APPEND PROPERTY DEPENDS validation.figures)
  endif()
  return()
endif()

file(GLOB specs ${PLOTS}/*.spec)
file(REMOVE_RECURSE ${OUT}/figures)
file(MAKE_DIRECTORY ${OUT}/figures)
set(md "## Figures\n\nRendered by the test `validation.figures` with `imra plot` from the results the cases\nabove wrote (`results/`), one figure per specification file in `plots/` (doc/figures.md).\n\n")
set(n 0)
set(failed 0)
foreach(spec ${specs})
  get_filename_component(name ${spec} NAME)
  file(STRINGS ${spec} caption_line REGEX "^\\$ caption:")
  string(REGEX REPLACE "^\\$ caption:[ \t]*" "" caption "${caption_line}")
  string(REPLACE "\\;" ";" caption "${caption}")  # file(STRINGS) escapes ';' as a list separator
  if(caption STREQUAL "")
    set(caption "${name}")
  endif()
  execute_process(COMMAND ${IMRA} plot ${spec} --results-dir ${OUT}/results -o ${OUT}/figures
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  math(EXPR n "${n}+1")
  if(rc EQUAL 0 AND out MATCHES "wrote ([^\n]*\\.png)")
    get_filename_component(png "${CMAKE_MATCH_1}" NAME)
    string(APPEND md "![${caption}](figures/${png})\n\n*Figure ${n}.* ${caption} (`plots/${name}`)\n\n")
    message(STATUS "${name}: wrote figures/${png}")
  else()
    math(EXPR failed "${failed}+1")
    string(REGEX REPLACE "\n.*" "" first "${err}")
    string(APPEND md "*Figure ${n}* (`plots/${name}`): **not rendered** (exit ${rc}): ${first}\n\n")
    message(STATUS "${name}: imra plot failed (exit ${rc}):\n${err}")
  endif()
endforeach()
file(WRITE ${OUT}/figures.md "${md}")
if(failed GREATER 0)
  message(FATAL_ERROR "${failed} report figures were not rendered; see ${OUT}/figures.md")
endif()
