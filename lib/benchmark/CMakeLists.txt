file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_benchmark STATIC ${sources})
target_include_directories(segman_benchmark PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(segman_benchmark PUBLIC segman_planner spdlog::spdlog)
