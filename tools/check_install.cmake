# Test install_tree: `cmake --install` into a scratch prefix puts the command, the
# decks, the reference tables, the figure specifications and the documentation in
# place, and the installed command runs a deck from the installed decks.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
foreach(f ${BINDIR}/imra
          ${DATADIR}/imra/decks/baseline.deck
          ${DATADIR}/imra/decks/shear_law_table.dat
          ${DATADIR}/imra/reference/celi1992_baseline.csv
          ${DOCDIR}/user-guide.md
          ${DOCDIR}/deck-reference.md
          ${DOCDIR}/README.md)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()
file(GLOB specs ${SRC}/plots/*.spec)
list(LENGTH specs n_src)
file(GLOB inst ${PREFIX}/${DATADIR}/imra/plots/*.spec)
list(LENGTH inst n_inst)
if(NOT n_src EQUAL n_inst)
  message(FATAL_ERROR "plots: ${n_src} specifications in the tree, ${n_inst} installed")
endif()
execute_process(COMMAND ${PREFIX}/${BINDIR}/imra check ${PREFIX}/${DATADIR}/imra/decks/baseline.deck
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed imra cannot check the installed baseline deck (${rc}):\n${out}${err}")
endif()
message(STATUS "install_tree: ok (${PREFIX})")
