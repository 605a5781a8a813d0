# One static library per concern, `segman_<folder>`. Dependencies point one way:
#   benchmark -> planner -> {optimization, motion} -> plan -> world -> scene
#   generator -> scene (the procedural scene families)
#   {motion, optimization} -> profile (a run's time breakdown; depends on nothing)
# A folder joins the build once it holds a source file.
foreach(concern profile scene generator world plan motion optimization planner benchmark)
  file(GLOB concern_sources ${CMAKE_CURRENT_SOURCE_DIR}/${concern}/*.cpp)
  if(concern_sources)
    add_subdirectory(${concern})
  endif()
endforeach()
