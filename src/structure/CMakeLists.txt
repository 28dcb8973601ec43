# Structural operator building blocks (Celi 1992, AIAA J. 30(9)): coordinate
# transformation, curvatures, section integrals, material laws, warping.
# Pulled in by src/CMakeLists.txt (add_subdirectory(structure)); Eigen3, Ceres,
# GTest and include(GoogleTest) are found by the parent project.

add_library(imra_structure STATIC
  section_geometry.cpp
  section_integrals.cpp
  composite_lamina.cpp
  stress_strain_law.cpp
  section_model.cpp
  element_operator.cpp
)
# Code includes "structure/<module>.hpp": the include root is src/.
target_include_directories(imra_structure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(imra_structure PUBLIC Eigen3::Eigen Ceres::ceres)
target_compile_features(imra_structure PUBLIC cxx_std_20)

# Unit tests beside the code (*_test.cpp), labelled unit;structure.
file(GLOB IMRA_STRUCTURE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(imra_structure_tests ${IMRA_STRUCTURE_TESTS})
target_link_libraries(imra_structure_tests PRIVATE imra_core imra_structure GTest::gtest_main)
target_compile_definitions(imra_structure_tests PRIVATE IMRA_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
get_filename_component(IMRA_STRUCTURE_REPO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
target_compile_definitions(imra_structure_tests PRIVATE
  IMRA_STRUCTURE_SHEAR_TABLE="${IMRA_STRUCTURE_REPO_ROOT}/decks/shear_law_table.dat")
# gtest_discover_tests (CMake 3.25) splits a list-valued property, so the two
# labels are set by an include file that CTest reads after the discovered tests.
gtest_discover_tests(imra_structure_tests TEST_LIST IMRA_STRUCTURE_GTESTS DISCOVERY_TIMEOUT 60)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/imra_structure_test_labels.cmake
     "if(IMRA_STRUCTURE_GTESTS)\n  set_tests_properties(\${IMRA_STRUCTURE_GTESTS} PROPERTIES LABELS \"unit;structure\")\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/imra_structure_test_labels.cmake)

# The committed shear-law table must be what tools/make_shear_table.py writes.
find_program(IMRA_PYTHON3 python3)
if(IMRA_PYTHON3)
  add_test(NAME structure_shear_table_is_current
           COMMAND ${IMRA_PYTHON3} ${IMRA_STRUCTURE_REPO_ROOT}/tools/make_shear_table.py --check)
  set_tests_properties(structure_shear_table_is_current PROPERTIES LABELS "unit;structure")
  # The explicit path's generated code must be what the sympy script writes.
  add_test(NAME structure_explicit_operator_is_current
           COMMAND ${IMRA_PYTHON3} ${IMRA_STRUCTURE_REPO_ROOT}/tools/generate_explicit_operator.py --check
                   -o ${CMAKE_CURRENT_SOURCE_DIR}/explicit_operator_generated.hpp)
  set_tests_properties(structure_explicit_operator_is_current PROPERTIES LABELS "unit;structure")
endif()
