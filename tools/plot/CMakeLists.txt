# The off-screen renderer: segman_plot_lib holds every picture (scenes and plans like
# the paper's Fig. 6, the montage, LOG and forest pictures, result charts) so that segman_bench
# can call it; build/segman_plot is its command line; build/bench_plot times it.
# OSMesa (Mesa's software OpenGL) draws without a display; libpng writes the files; FreeType
# draws the DejaVu Sans text.

file(GLOB plot_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_plot_lib STATIC ${plot_sources})
# Headers are included as "plot/....hpp" (tools/ is the include root, like lib/ for the libraries).
target_include_directories(segman_plot_lib PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(segman_plot_lib
  PUBLIC segman_manipulation_plan segman_scene segman_csv nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::OSMESA PNG::PNG Freetype::Freetype)
# Defaults for finding a run's scenes and the paper's figures (both can be overridden).
target_compile_definitions(segman_plot_lib PRIVATE
  SEGMAN_SCENES_DIR="${SEGMAN_SCENES_DIR}"
  SEGMAN_PAPER_TABLE="${SEGMAN_SCENES_DIR}/paper/table1.csv")

add_executable(segman_plot cli/segman_plot.cpp)
target_link_libraries(segman_plot PRIVATE segman_plot_lib CLI11::CLI11)

# A micro-benchmark like tests/microbenchmarks/ (which links only lib/): built, never run by ctest.
if(SEGMAN_MICROBENCHMARKS)
  add_executable(bench_plot microbenchmarks/plot_render.cpp)
  target_link_libraries(bench_plot PRIVATE segman_plot_lib)
  target_compile_definitions(bench_plot PRIVATE SEGMAN_BENCH_SCENES_DIR="${SEGMAN_SCENES_DIR}")
endif()
