file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_time_breakdown STATIC ${sources})
target_include_directories(segman_time_breakdown PUBLIC ${PROJECT_SOURCE_DIR}/lib)
