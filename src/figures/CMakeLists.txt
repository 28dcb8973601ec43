# imra_figures: figures from results (results JSON -> plot::Figure -> PNG) and
# figure specification files (plots/*.spec, `imra plot`). Included from
# src/CMakeLists.txt with add_subdirectory(figures); the `imra` executable links
# it and gets IMRA_HAVE_FIGURES=1. GTest and include(GoogleTest) come from the
# parent project.

get_filename_component(IMRA_FIGURES_REPO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

add_library(imra_figures STATIC
  figure_common.cpp
  fan_diagram.cpp
  mode_shapes.cpp
  stress_strain.cpp
  box_section.cpp
  validation_overlay.cpp
  forward_flight_data.cpp
  tip_response.cpp
  hub_loads.cpp
  damping_sweep.cpp
  dynamic_stall_loop.cpp
  root_locus.cpp
  figure_output.cpp
  figure_spec.cpp
)
# Code includes "figures/<name>.hpp": the include root is src/.
target_include_directories(imra_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(imra_figures PUBLIC cxx_std_20)
# imra_structure (defined later in src/CMakeLists.txt): the box geometry and the shear-law table reader.
# imra_validation: the readers of case.txt and reference/*.csv, so that a VALID
# figure reads a case exactly as imra-validate does.
target_link_libraries(imra_figures PUBLIC imra_core imra_plot imra_structure imra_validation)
target_link_libraries(imra_figures PRIVATE fmt::fmt)

find_package(PNG REQUIRED)  # the tests read the PNG text chunks back
file(GLOB IMRA_FIGURES_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(imra_figures_tests ${IMRA_FIGURES_TESTS})
target_link_libraries(imra_figures_tests PRIVATE imra_figures imra_app PNG::PNG GTest::gtest_main)
target_compile_definitions(imra_figures_tests PRIVATE
  IMRA_SOURCE_DIR="${IMRA_FIGURES_REPO_ROOT}"
  IMRA_EXE="$<TARGET_FILE:imra>")
# The command-line tests run the imra executable.
add_dependencies(imra_figures_tests imra)
imra_gtests(imra_figures_tests LABELS unit plot TIMEOUT 120)
