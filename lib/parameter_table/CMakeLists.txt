# Parameter structs as data (parameter_table.hpp): JSON in and out, ranges, descriptions. Below
# every library that has a parameter struct (world, motion, optimization, planner).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_parameter_table STATIC ${sources})
target_include_directories(segman_parameter_table PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(segman_parameter_table PUBLIC segman_scene nlohmann_json::nlohmann_json)
