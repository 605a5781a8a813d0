file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_generator STATIC ${sources})
target_include_directories(segman_generator PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(segman_generator PUBLIC segman_scene PRIVATE spdlog::spdlog Threads::Threads)  # spdlog brings fmt
