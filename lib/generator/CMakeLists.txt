file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_generator STATIC ${sources})
target_include_directories(segman_generator PUBLIC ${PROJECT_SOURCE_DIR}/lib)
# The clutter family checks its witness with the validator and its walls with the collision world;
# generate --jobs makes scenes on worker threads.
target_link_libraries(segman_generator PUBLIC segman_scene segman_manipulation_plan segman_world PRIVATE spdlog::spdlog Threads::Threads)  # spdlog brings fmt
