cmake_minimum_required(VERSION 3.25)
project(IMRA VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "IMplicit Rotor Aeroelasticity")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(SUNDIALS 6 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(GTest REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
enable_testing()
include(GoogleTest)
include(${CMAKE_SOURCE_DIR}/cmake/ImraTesting.cmake)

add_compile_options(-Wall -Wextra -Wpedantic)

# Version and source locations known to the code
configure_file(src/imra_config.hpp.in ${CMAKE_BINARY_DIR}/generated/imra_config.hpp @ONLY)

add_subdirectory(src)
add_subdirectory(validation)
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# `make install` (cmake --install): the command, the decks, the documentation and
# the reference tables (test install_tree installs into a scratch prefix and checks).
include(GNUInstallDirs)
install(TARGETS imra RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY decks/ DESTINATION ${CMAKE_INSTALL_DATADIR}/imra/decks)
install(DIRECTORY reference/ DESTINATION ${CMAKE_INSTALL_DATADIR}/imra/reference)
install(DIRECTORY plots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/imra/plots)
install(DIRECTORY doc/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
imra_test(NAME install_tree LABELS unit TIMEOUT 120 QUICK
          COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_BINARY_DIR}/install-test
                  -DSRC=${CMAKE_SOURCE_DIR} -DBINDIR=${CMAKE_INSTALL_BINDIR} -DDATADIR=${CMAKE_INSTALL_DATADIR}
                  -DDOCDIR=${CMAKE_INSTALL_DOCDIR} -P ${CMAKE_SOURCE_DIR}/tools/check_install.cmake)
imra_test(NAME makefile_local_overrides LABELS unit TIMEOUT 60 QUICK
          COMMAND sh ${CMAKE_SOURCE_DIR}/tools/check_makefile_local.sh ${CMAKE_SOURCE_DIR}
                  ${CMAKE_BINARY_DIR}/makefile-local-test)

# A sweep on 2 MPI ranks against the serial run (only when imra is built with MPI).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(IMRA_HAVE_MPI AND MPIEXEC_EXECUTABLE AND Python3_FOUND)
  imra_test(NAME mpi_sweep_two_ranks LABELS validation TIMEOUT 300
            COMMAND sh ${CMAKE_SOURCE_DIR}/tools/check_mpi_sweep.sh $<TARGET_FILE:imra> ${MPIEXEC_EXECUTABLE}
                    ${CMAKE_SOURCE_DIR}/validation/mpi_sweep ${CMAKE_BINARY_DIR}/mpi-sweep-test)
endif()

# The committed card reference must match what the registry generates.
imra_test(NAME deck_reference_is_current LABELS unit deck TIMEOUT 60 QUICK
          COMMAND ${CMAKE_COMMAND} -DIMRA=$<TARGET_FILE:imra>
                  -DCOMMITTED=${CMAKE_SOURCE_DIR}/doc/deck-reference.md
                  -DTEMPLATE=${CMAKE_SOURCE_DIR}/decks/template.deck
                  -P ${CMAKE_SOURCE_DIR}/validation/check_generated_docs.cmake)
