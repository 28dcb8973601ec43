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
find_package(GTest REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
enable_testing()
include(GoogleTest)

add_compile_options(-Wall -Wextra -Wpedantic)

# Version and source locations known to the code
configure_file(src/imra_config.hpp.in ${CMAKE_BINARY_DIR}/generated/imra_config.hpp @ONLY)

add_subdirectory(src)
add_subdirectory(validation)
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The committed card reference must match what the registry generates.
add_test(NAME deck_reference_is_current
         COMMAND ${CMAKE_COMMAND} -DIMRA=$<TARGET_FILE:imra>
                 -DCOMMITTED=${CMAKE_SOURCE_DIR}/doc/deck-reference.md
                 -DTEMPLATE=${CMAKE_SOURCE_DIR}/decks/template.deck
                 -P ${CMAKE_SOURCE_DIR}/validation/check_generated_docs.cmake)
set_tests_properties(deck_reference_is_current PROPERTIES LABELS "unit;deck")
