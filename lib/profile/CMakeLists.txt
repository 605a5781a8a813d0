file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_profile STATIC ${sources})
target_include_directories(segman_profile PUBLIC ${PROJECT_SOURCE_DIR}/lib)
