# Validation suite: decks compared with reference tables (reference/*.csv), and
# bad decks that must fail with the expected diagnostics.
add_executable(imra-validate
  harness/validate_main.cpp
  harness/quantity_path.cpp)
target_link_libraries(imra-validate PRIVATE imra_app imra_validation)

set(IMRA_VALIDATION_OUT ${CMAKE_BINARY_DIR}/validation)

# One CTest per case folder; labels come from the case's `labels` line. Validation cases
# (cases/*) compare with independent references; regression cases (regression/*) check a
# deck against the values it was built to reach (its own TUNE targets): they run with the
# suite (the report figures draw their results) but are reported apart, as regression.
file(GLOB IMRA_CASES CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/cases/*)
file(GLOB IMRA_REGRESSION_CASES CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/regression/*)
set(IMRA_CASE_TESTS "")
# Every case keeps its decks' results as results/<deck stem>.json (for the figures and comparisons),
# so no two case decks may share a stem: one would overwrite the other's results.
file(GLOB IMRA_CASE_DECKS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*/*.deck ${CMAKE_CURRENT_SOURCE_DIR}/regression/*/*.deck)
set(IMRA_DECK_STEMS "")
foreach(deck ${IMRA_CASE_DECKS})
  get_filename_component(stem ${deck} NAME_WE)
  if(stem IN_LIST IMRA_DECK_STEMS)
    message(FATAL_ERROR "validation: two case decks are named ${stem}.deck (one is ${deck}); their results "
                        "would overwrite each other in results/${stem}.json: rename one")
  endif()
  list(APPEND IMRA_DECK_STEMS ${stem})
endforeach()
foreach(case_dir ${IMRA_CASES} ${IMRA_REGRESSION_CASES})
  if(NOT EXISTS ${case_dir}/case.txt)
    continue()
  endif()
  get_filename_component(case ${case_dir} NAME)
  get_filename_component(kind_dir ${case_dir} DIRECTORY)
  get_filename_component(kind ${kind_dir} NAME)
  if(kind STREQUAL "regression")
    set(prefix regression)
    set(kind_labels regression)
  else()
    set(prefix validation)
    set(kind_labels "")
  endif()
  file(STRINGS ${case_dir}/case.txt label_line REGEX "^labels")
  string(REGEX REPLACE "^labels[ \t]+" "" labels "${label_line}")
  string(REGEX REPLACE "[ \t]+" ";" labels "${labels}")
  # The case's results are kept as results/<deck stem>.json (the name `imra run` gives them), for the figures.
  file(STRINGS ${case_dir}/case.txt deck_line REGEX "^deck")
  string(REGEX REPLACE "^deck[ \t]+" "" deck_file "${deck_line}")
  get_filename_component(deck_stem "${deck_file}" NAME_WE)
  # The case's labels line may carry `quick` (a case that runs in a few seconds).
  imra_test(NAME ${prefix}.${case} LABELS validation ${kind_labels} ${labels} TIMEOUT 900
            COMMAND imra-validate ${case_dir} --reference ${CMAKE_SOURCE_DIR}/reference
                    --report ${IMRA_VALIDATION_OUT}/${kind}/${case}.md
                    --results ${IMRA_VALIDATION_OUT}/results/${deck_stem}.json)
  list(APPEND IMRA_CASE_TESTS ${prefix}.${case})
endforeach()

# Bad decks: each validation/bad_decks/NAME.deck has NAME.expect (exit code and
# the diagnostic lines that must appear).
file(GLOB IMRA_BAD_DECKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_decks/*.deck)
foreach(deck ${IMRA_BAD_DECKS})
  get_filename_component(name ${deck} NAME_WE)
  imra_test(NAME bad_deck.${name} LABELS validation deck bad_deck TIMEOUT 60 QUICK
            WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/bad_decks
            COMMAND ${CMAKE_COMMAND} -DIMRA=$<TARGET_FILE:imra> -DDECK=${deck}
                    -DEXPECT=${CMAKE_CURRENT_SOURCE_DIR}/bad_decks/${name}.expect
                    -DWORK=${IMRA_VALIDATION_OUT}/bad_decks/${name}
                    -DREPORT=${IMRA_VALIDATION_OUT}/bad_decks/${name}.md
                    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_deck.cmake)
  list(APPEND IMRA_CASE_TESTS bad_deck.${name})
endforeach()

# The comparison report: runs after every case (pass or fail) and gathers them.
imra_test(NAME validation.report LABELS validation report TIMEOUT 60 DEPENDS ${IMRA_CASE_TESTS}
          COMMAND ${CMAKE_COMMAND} -DOUT=${IMRA_VALIDATION_OUT} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
                  -P ${CMAKE_CURRENT_SOURCE_DIR}/make_report.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/figures.cmake)

# The seed paper's examples (issue 13): the cases validation/cases/paper_* carry the label `paper`
# (long sweeps: left out of `make test`, run by `make paper`), and validation.paper_report gathers
# them, the figures of validation/paper/*.spec and the CPU-time table into validation/PAPER.md
# (tools/paper_report.py; doc/theory/paper-examples.md explains every difference).
set(IMRA_PAPER_TESTS "")
foreach(t ${IMRA_CASE_TESTS})
  if(t MATCHES "^validation\\.paper_")
    list(APPEND IMRA_PAPER_TESTS ${t})
  endif()
endforeach()
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND AND TARGET imra_figures)
  imra_test(NAME validation.paper_report LABELS paper report TIMEOUT 300 DEPENDS ${IMRA_PAPER_TESTS}
            COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/paper_report.py --imra $<TARGET_FILE:imra>
                    --src ${CMAKE_SOURCE_DIR} --out ${IMRA_VALIDATION_OUT})
endif()
