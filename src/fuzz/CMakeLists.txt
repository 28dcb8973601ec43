# The deck fuzzer (doc/fuzzing.md): libFuzzer, clang only, optional. Configure a
# separate build folder with -DIMRA_FUZZ=ON and clang (make fuzz does it); the
# target is skipped with a message when the compiler or its fuzzer runtime is missing.
include(CheckCXXSourceCompiles)
set(IMRA_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -g)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(STATUS "IMRA_FUZZ: the compiler is ${CMAKE_CXX_COMPILER_ID}, not Clang; the deck fuzzer is skipped")
  return()
endif()
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer,address,undefined")
check_cxx_source_compiles("
  #include <cstddef>
  #include <cstdint>
  extern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }" IMRA_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
if(NOT IMRA_HAVE_LIBFUZZER)
  message(STATUS "IMRA_FUZZ: clang cannot link -fsanitize=fuzzer (install libclang-rt-14-dev); the deck fuzzer is skipped")
  return()
endif()

# The deck layer and the model objects it builds, instrumented (no solvers).
file(GLOB imra_fuzz_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/deck/*.cpp ${PROJECT_SOURCE_DIR}/src/model/*.cpp)
list(FILTER imra_fuzz_sources EXCLUDE REGEX "_test\\.cpp$")
list(APPEND imra_fuzz_sources ${PROJECT_SOURCE_DIR}/src/aero/airfoil_table.cpp ${PROJECT_SOURCE_DIR}/src/aero/inflow.cpp)
add_library(imra_deck_fuzzable STATIC ${imra_fuzz_sources})
target_include_directories(imra_deck_fuzzable PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(imra_deck_fuzzable PUBLIC Eigen3::Eigen Ceres::ceres)
target_link_libraries(imra_deck_fuzzable PRIVATE fmt::fmt)
target_compile_options(imra_deck_fuzzable PRIVATE ${IMRA_FUZZ_FLAGS})

add_executable(deck_fuzzer deck_fuzzer.cpp)
target_compile_options(deck_fuzzer PRIVATE ${IMRA_FUZZ_FLAGS})
target_compile_definitions(deck_fuzzer PRIVATE IMRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(deck_fuzzer PRIVATE imra_deck_fuzzable)
target_link_options(deck_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)

add_executable(deck_fuzz_dictionary deck_dictionary.cpp)
target_compile_options(deck_fuzz_dictionary PRIVATE ${IMRA_FUZZ_FLAGS})
target_link_libraries(deck_fuzz_dictionary PRIVATE imra_deck_fuzzable)
target_link_options(deck_fuzz_dictionary PRIVATE -fsanitize=address,undefined)
