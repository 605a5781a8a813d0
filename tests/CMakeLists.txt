include(Catch)

add_library(segman_test_main STATIC catch_main.cpp)
target_link_libraries(segman_test_main PUBLIC Catch2::Catch2)
target_include_directories(segman_test_main PUBLIC ${PROJECT_SOURCE_DIR}/lib ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(segman_test_main PUBLIC
  SEGMAN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SEGMAN_SCENES_DIR="${SEGMAN_SCENES_DIR}"
  SEGMAN_BENCH_EXE="${CMAKE_BINARY_DIR}/segman_bench"
  SEGMAN_BENCH_DIAGNOSTICS_EXE="${CMAKE_BINARY_DIR}/segman_bench_diagnostics")

# The diagnostic planners (tests/support): test doubles of the runner's isolation, registered only
# in the tests' own build of the command line, never in the shipped segman_bench.
add_library(segman_test_support STATIC support/diagnostic_planners.cpp)
target_include_directories(segman_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(segman_test_support PUBLIC segman_planner)
add_executable(segman_bench_diagnostics support/diagnostic_main.cpp)
target_link_libraries(segman_bench_diagnostics PRIVATE segman_cli segman_test_support)

# One test executable per concern: tests/<concern>/*.cpp -> build/test_<concern>, linked to the
# library of that concern (and, through it, everything below it).
set(test_links_time_breakdown segman_time_breakdown)
set(test_links_scene segman_scene)
set(test_links_world segman_world)
# The generator's tests also build each scene's collision world.
set(test_links_generator segman_generator segman_world)
set(test_links_manipulation_plan segman_manipulation_plan)
set(test_links_motion segman_motion)
set(test_links_optimization segman_optimization)
# The planner's regression scenes are drawn on the generator's lattice.
set(test_links_planner segman_planner segman_generator)
set(test_links_benchmark segman_benchmark segman_test_support)
set(test_links_app segman_scene)
set(test_links_plot segman_plot_lib)
foreach(concern time_breakdown scene generator world manipulation_plan motion optimization planner benchmark app plot)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${concern}/*.cpp)
  list(GET test_links_${concern} 0 concern_library)
  if(sources AND TARGET ${concern_library})
    add_executable(test_${concern} ${sources})
    target_link_libraries(test_${concern} PRIVATE segman_test_main ${test_links_${concern}})
    # A test that cannot run here (a tool it needs is not installed) says "SKIPPED: why" and
    # returns; CTest then counts it as skipped, not passed.
    catch_discover_tests(test_${concern} TEST_PREFIX "${concern}: " WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                         PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: ")
  endif()
endforeach()
# These tests run the built command lines.
foreach(cli_test test_app test_benchmark)
  if(TARGET ${cli_test})
    add_dependencies(${cli_test} segman_bench segman_bench_diagnostics)
  endif()
endforeach()
if(TARGET test_plot)
  add_dependencies(test_plot segman_plot)
endif()

# Micro-benchmarks: tests/microbenchmarks/<name>.cpp -> build/bench_<name>. Built, never run by ctest:
# timings on a shared 2-core machine belong in benchmark reports, not in pass/fail tests.
if(SEGMAN_MICROBENCHMARKS)
  set(bench_links "")
  foreach(lib segman_benchmark segman_planner segman_optimization segman_motion segman_manipulation_plan segman_world)
    if(TARGET ${lib})
      list(APPEND bench_links ${lib})
    endif()
  endforeach()
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/microbenchmarks/*.cpp)
  foreach(source ${bench_sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(bench_${name} ${source})
    target_include_directories(bench_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(bench_${name} PRIVATE ${bench_links})
  endforeach()
endif()

if(SEGMAN_FUZZ)
  add_subdirectory(fuzz)
endif()
