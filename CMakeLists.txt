cmake_minimum_required(VERSION 3.25)
project(segman_bench VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the benchmark numbers are only meaningful optimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# All binaries land directly in build/ (build/segman_bench, build/segman_plot, build/test_*).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Every dependency comes from a Debian 12 package (tools/setup-debian.sh); nothing is downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d 2.4 REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(ompl 1.5 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)  # generate --jobs
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Freetype REQUIRED)  # plot text (DejaVu Sans)

add_compile_options(-Wall -Wextra)

# AddressSanitizer + UndefinedBehaviorSanitizer (docs/testing.md, "Sanitizers"): every UB report
# is fatal (-fno-sanitize-recover), so a test or a protocol run cannot pass over one. -O1 keeps
# the protocol's planning times within its cutoffs under the sanitizers' slowdown.
option(SEGMAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The micro-benchmarks (build/bench_*) time things; the sanitizer build has no use for them.
option(SEGMAN_MICROBENCHMARKS "Build the micro-benchmarks (tests/microbenchmarks, tools/plot/microbenchmarks)" ON)
if(SEGMAN_SANITIZE)
  set(segman_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  add_compile_options(${segman_sanitizers} -fno-omit-frame-pointer -O1 -g1)
  add_link_options(${segman_sanitizers})
  # Tests whose bounds the sanitizers' overhead moves (memory, not time) read this.
  add_compile_definitions(SEGMAN_SANITIZE=1)
endif()

# libFuzzer harnesses of the input readers (tests/fuzz, docs/testing.md "Fuzzing"): clang only,
# every library instrumented for coverage, ASan and UBSan, at -O1 like the sanitizer build;
# build the targets `fuzz` names.
option(SEGMAN_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)
if(SEGMAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SEGMAN_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

# The directory the committed scenes live in: the app resolves `--scene corner` against it.
set(SEGMAN_SCENES_DIR ${CMAKE_SOURCE_DIR}/scenes)

add_subdirectory(lib)
if(SEGMAN_SANITIZE)
  # CGAL's own Arrangement_2 iterators (Arrangement_2_iterators.h, reached through Polygon_set_2)
  # cast a base-class pointer down to a type that is not the object's dynamic type, a pattern
  # CGAL relies on: UBSan's vptr check reports it on every Phase II run. Only this file includes
  # CGAL, so only it goes without that one check; every other UBSan check stays on here too.
  set_source_files_properties(${CMAKE_SOURCE_DIR}/lib/planner/phase2/local_occupancy_grid.cpp
                              DIRECTORY ${CMAKE_SOURCE_DIR}/lib/planner
                              PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
add_subdirectory(tools/plot)  # before app/: segman_bench draws its own plots
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)

if(SEGMAN_SANITIZE)
  # Every executable carries the sanitizers' default options (tools/sanitize/default_options.cpp):
  # fatal first report, leak check with the committed suppressions.
  function(segman_add_sanitizer_defaults dir)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target ${targets})
      get_target_property(type ${target} TYPE)
      if(type STREQUAL "EXECUTABLE")
        target_sources(${target} PRIVATE ${CMAKE_SOURCE_DIR}/tools/sanitize/default_options.cpp)
        target_compile_definitions(${target} PRIVATE
          SEGMAN_LSAN_SUPPRESSIONS="${CMAKE_SOURCE_DIR}/tools/sanitize/lsan.supp")
      endif()
    endforeach()
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    foreach(subdir ${subdirs})
      segman_add_sanitizer_defaults(${subdir})
    endforeach()
  endfunction()
  segman_add_sanitizer_defaults(${CMAKE_SOURCE_DIR})
endif()
