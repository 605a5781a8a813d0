file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_scene STATIC ${sources})
target_include_directories(segman_scene PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(segman_scene PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
