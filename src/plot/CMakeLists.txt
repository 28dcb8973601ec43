# imra_plot: headless 2-D figures (OSMesa + FreeType + libpng). Included from
# src/CMakeLists.txt with add_subdirectory(plot); GTest and include(GoogleTest)
# come from the parent project.

find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(fmt REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)

add_library(imra_plot STATIC
  data_checks.cpp
  figure_renderer.cpp
  font_dir.cpp
  geometry.cpp
  gl_canvas.cpp
  layout.cpp
  legend.cpp
  markup.cpp
  osmesa_context.cpp
  png_writer.cpp
  series_painter.cpp
  style.cpp
  text_renderer.cpp
  ticks.cpp
)
# Code includes "plot/figure.hpp", so the include root is src/.
target_include_directories(imra_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(imra_plot PRIVATE ${OSMESA_INCLUDE_DIR})
target_compile_features(imra_plot PUBLIC cxx_std_20)
# osmesa.pc lists only -lOSMesa: libOSMesa carries its own GL entry points.
target_link_libraries(imra_plot PUBLIC imra_io)
target_link_libraries(imra_plot PRIVATE PNG::PNG Freetype::Freetype ${OSMESA_LIBRARY} fmt::fmt)

add_executable(imra_plot_examples plot_examples.cpp)
target_link_libraries(imra_plot_examples PRIVATE imra_plot)

file(GLOB IMRA_PLOT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(imra_plot_tests ${IMRA_PLOT_TESTS})
target_link_libraries(imra_plot_tests PRIVATE imra_plot PNG::PNG GTest::gtest_main)
imra_gtests(imra_plot_tests LABELS unit plot TIMEOUT 120)
