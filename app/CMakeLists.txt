# The command line only: every piece of logic lives in lib/.
# segman_cli holds every subcommand; segman_bench is main() over it, and the tests link the same
# library into segman_bench_diagnostics, which adds the test planners (tests/support).
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(segman_cli STATIC ${app_sources})
target_include_directories(segman_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(segman_bench main.cpp)
target_link_libraries(segman_bench PRIVATE segman_cli)
set(app_links "")
foreach(lib segman_plot_lib segman_benchmark segman_planner segman_optimization segman_motion segman_manipulation_plan segman_world segman_generator segman_scene)
  if(TARGET ${lib})
    list(APPEND app_links ${lib})
  endif()
endforeach()
target_link_libraries(segman_cli PUBLIC ${app_links} CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(segman_cli PRIVATE SEGMAN_SCENES_DIR="${SEGMAN_SCENES_DIR}")
