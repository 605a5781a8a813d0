file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_optimization STATIC ${sources})
target_include_directories(segman_optimization PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(segman_optimization PUBLIC segman_manipulation_plan segman_time_breakdown NLopt::nlopt)
