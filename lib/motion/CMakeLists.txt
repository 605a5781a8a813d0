# OMPL 1.5's config exports variables only; give it a target so the rest can link normally.
if(NOT TARGET ompl_imported)
  add_library(ompl_imported INTERFACE)
  target_include_directories(ompl_imported SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(ompl_imported INTERFACE ${OMPL_LIBRARIES})
endif()
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_motion STATIC ${sources})
target_include_directories(segman_motion PUBLIC ${PROJECT_SOURCE_DIR}/lib)
# CGAL: the convex hulls of the configuration-space obstacles of turned shapes (shortest_path.cpp).
target_link_libraries(segman_motion PUBLIC segman_manipulation_plan segman_time_breakdown ompl_imported CGAL::CGAL)
