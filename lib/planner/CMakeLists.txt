file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(segman_planner STATIC ${sources})
target_include_directories(segman_planner PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(segman_planner PUBLIC segman_motion segman_optimization CGAL::CGAL spdlog::spdlog)
# SeGMan's two phases (lib/planner/phase1/, lib/planner/phase2/) and the baselines of Table I
# (lib/planner/baselines/), and the placement of several goal objects (lib/planner/multi_object/):
# their own folders, same library.
file(GLOB phase_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/phase1/*.cpp
                                          ${CMAKE_CURRENT_SOURCE_DIR}/phase2/*.cpp
                                          ${CMAKE_CURRENT_SOURCE_DIR}/baselines/*.cpp
                                          ${CMAKE_CURRENT_SOURCE_DIR}/multi_object/*.cpp)
target_sources(segman_planner PRIVATE ${phase_sources})
