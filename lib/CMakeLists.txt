# One static library per concern, `segman_<folder>`. Dependencies point one way:
#   benchmark -> planner -> {optimization, motion} -> manipulation_plan -> world -> scene
#   {world, motion, optimization, planner} -> parameter_table (parameter structs as data) -> scene
#   generator -> scene (the procedural scene families)
#   {motion, optimization} -> time_breakdown (where a run's time went; depends on nothing)
# A folder joins the build once it holds a source file.
foreach(concern time_breakdown scene parameter_table generator world manipulation_plan motion optimization planner benchmark)
  file(GLOB concern_sources ${CMAKE_CURRENT_SOURCE_DIR}/${concern}/*.cpp)
  if(concern_sources)
    add_subdirectory(${concern})
  endif()
endforeach()
