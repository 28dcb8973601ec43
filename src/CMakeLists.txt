# Layers, arrows one way (doc/architecture.md): deck -> model <- fem <- (solve, report) <- figures; app drives them.
# The one atomic file writer (report/ and plot/ write through it).
add_library(imra_io io/atomic_file.cpp)
target_include_directories(imra_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(imra_io PUBLIC cxx_std_20)

add_library(imra_core
  deck/source_location.cpp
  deck/diagnostics.cpp
  deck/card_image.cpp
  deck/field_value.cpp
  deck/units.cpp
  deck/card_registry.cpp
  deck/card_docs.cpp
  deck/deck_reader.cpp
  deck/shear_table.cpp
  deck/regular_file.cpp
  deck/content_hash.cpp
  deck/deck_checker.cpp
  deck/model_builder.cpp
  deck/structure_builder.cpp
  deck/plot_cards.cpp
  deck/forward_flight_cards.cpp
  deck/forward_flight_builder.cpp
  deck/subcase_builder.cpp
  deck/plot_request_builder.cpp
  model/blade_properties.cpp
  model/rotor_model.cpp
  model/nondimensional_groups.cpp
  fem/gauss_quadrature.cpp
  fem/shape_functions.cpp
  fem/blade_mesh.cpp
  fem/centrifugal_tension.cpp
  fem/beam_element.cpp
  fem/assembly.cpp
  fem/rotating_modes.cpp
  fem/mode_classification.cpp
  fem/fan_plot.cpp
  solve/frequency_tuning.cpp
  solve/static_solution.cpp
  solve/floquet.cpp
  solve/constant_coefficient.cpp
  solve/blade_equations.cpp
  solve/periodic_response.cpp
  solve/trim.cpp
  solve/harmonic_balance_trim.cpp
  solve/cvode_integrator.cpp
  solve/transition_matrix.cpp
  solve/magnus_transition.cpp
  solve/linear_periodic.cpp
  solve/quasilinearization.cpp
  solve/stability.cpp
  solve/exponent_labels.cpp
  solve/floquet_modes.cpp
  solve/basis_convergence.cpp
  solve/time_integration.cpp
  solve/forward_flight.cpp
  solve/hub_loads.cpp
  solve/dynamic_inflow_point.cpp
  solve/rotor_inflow_stability.cpp
  fem/displacement_field.cpp
  aero/inflow.cpp
  aero/dynamic_inflow.cpp
  aero/peters_he.cpp
  aero/airfoil_table.cpp
  aero/dynamic_stall.cpp
  structure/blade_structural_operator.cpp
  structure/section_calibration.cpp
  report/output_set.cpp
  report/listing.cpp
  report/basis_convergence_report.cpp
  report/results_json.cpp
  report/forward_flight_report.cpp
  report/subcase_report.cpp
)
target_include_directories(imra_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(imra_core PUBLIC imra_io imra_structure Eigen3::Eigen Ceres::ceres nlohmann_json::nlohmann_json
                      SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
                      SUNDIALS::sunmatrixdense_shared)
# fmt formats the listing, the CSV tables and messages inside the sources only (no header uses it).
target_link_libraries(imra_core PRIVATE fmt::fmt)

# The application layer: the run driver (deck -> model -> solvers -> outputs)
# and the exit codes; used by the imra command, the validation harness and tests.
add_library(imra_app app/run_case.cpp app/thread_count.cpp app/point_archive.cpp)
target_link_libraries(imra_app PUBLIC imra_core)

# Readers of the validation cases (validation/cases/*/case.txt) and the reference
# tables (reference/*.csv): the harness and the figures read them alike.
add_library(imra_validation validation/reference_table.cpp validation/validation_case.cpp)
target_include_directories(imra_validation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(imra_validation PUBLIC cxx_std_20)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plot/CMakeLists.txt)
  add_subdirectory(plot)
endif()
# Figures from results (results -> plot::Figure), used by the app.
option(IMRA_WITH_FIGURES "Build the figures layer (src/figures)" ON)
if(IMRA_WITH_FIGURES AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/figures/CMakeLists.txt)
  add_subdirectory(figures)
endif()

add_executable(imra app/main.cpp)
target_link_libraries(imra PRIVATE imra_app)
# Distributed sweeps (doc/parallel.md): optional, only when CMake finds MPI (Debian libopenmpi-dev).
option(IMRA_WITH_MPI "Distribute sweeps with MPI when MPI is found" ON)
if(IMRA_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(IMRA_WITH_MPI AND MPI_CXX_FOUND)
  message(STATUS "MPI found (${MPI_CXX_LIBRARIES}): imra distributes sweeps under mpirun")
  target_sources(imra PRIVATE app/mpi_distribution.cpp)
  target_link_libraries(imra PRIVATE MPI::MPI_CXX)
  target_compile_definitions(imra PRIVATE IMRA_HAVE_MPI=1)
  set(IMRA_HAVE_MPI ON PARENT_SCOPE)
  set(IMRA_HAVE_MPI ON)
else()
  message(STATUS "MPI not found (Debian: libopenmpi-dev): imra runs sweeps in one process")
endif()
if(TARGET imra_figures)
  target_link_libraries(imra PRIVATE imra_figures)
  target_compile_definitions(imra PRIVATE IMRA_HAVE_FIGURES=1)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/structure/CMakeLists.txt)
  add_subdirectory(structure)
endif()

# Unit tests live beside the code they test (*_test.cpp), labelled `unit`.
file(GLOB_RECURSE IMRA_UNIT_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/ad/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/deck/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/model/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/fem/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/solve/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/inertia/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/aero/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/report/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/app/*_test.cpp)
add_executable(imra_unit_tests ${IMRA_UNIT_TESTS})
target_link_libraries(imra_unit_tests PRIVATE imra_app imra_validation GTest::gtest_main)
target_compile_definitions(imra_unit_tests PRIVATE IMRA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
imra_gtests(imra_unit_tests LABELS unit TIMEOUT 300
            SLOW RunCase.SweepMarksFailedPointsAndRunsTheOthers ForwardFlight.PropulsiveTrimBalancesWeightDragAndMoments
                 ForwardFlight.WindTunnelTrimZeroesTheFirstHarmonicFlapping
                 ForwardFlight.QuasilinearizationConvergesQuadratically RunCase.BaselineListingAndResults)

# The deck fuzzer (clang + libFuzzer), in its own build folder: make fuzz.
option(IMRA_FUZZ "Build the deck fuzzer (src/fuzz, clang only)" OFF)
if(IMRA_FUZZ)
  add_subdirectory(fuzz)
endif()
