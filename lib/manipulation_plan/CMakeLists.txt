file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_manipulation_plan STATIC ${sources})
target_include_directories(segman_manipulation_plan PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(segman_manipulation_plan PUBLIC segman_world)
