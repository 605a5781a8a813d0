file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_manipulation_plan STATIC ${sources})
target_include_directories(segman_manipulation_plan PUBLIC ${PROJECT_SOURCE_DIR}/lib)
# CGAL: the convex hulls of the configuration-space obstacles of turned shapes (clearance.cpp).
target_link_libraries(segman_manipulation_plan PUBLIC segman_world CGAL::CGAL)
