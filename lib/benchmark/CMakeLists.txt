# The CSV reader and writer on their own, so that the plot tool reads the benchmark's files with
# the same code without depending on the planners.
add_library(segman_csv STATIC ${CMAKE_CURRENT_SOURCE_DIR}/csv.cpp)
target_include_directories(segman_csv PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(segman_csv PUBLIC segman_scene)

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/csv.cpp)
add_library(segman_benchmark STATIC ${sources})
target_include_directories(segman_benchmark PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(segman_benchmark PUBLIC segman_csv segman_planner spdlog::spdlog)
# What manifest.json records about the build: the source tree (for `git rev-parse` at run time),
# the compiler, its flags and the build type.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}" build_cxx_flags)
target_compile_definitions(segman_benchmark PRIVATE
  SEGMAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SEGMAN_CXX_FLAGS="${build_cxx_flags}"
  SEGMAN_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  SEGMAN_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
