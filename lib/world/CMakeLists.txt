file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_world STATIC ${sources})
target_include_directories(segman_world PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(segman_world PUBLIC segman_scene segman_parameter_table box2d::box2d)
