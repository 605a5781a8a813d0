// The numeric thresholds of the scene concern, in one place: what the JSON loader, the scene
// checks and the rai importer accept. None of them comes from the paper; they are sanity bounds
// on user input chosen so that every one of the 15 reference tasks passes with a wide margin.
#pragma once

namespace segman {

struct SceneLimits {
  /// Any coordinate, extent or radius whose magnitude exceeds this (metres) is rejected as
  /// absurd: the reference arena is 4.1 m wide, so 1 km can only be a unit or typing mistake.
  double max_magnitude = 1e3;

  /// How far (metres) a footprint may stick out of the arena bounds and still count as inside.
  /// The outer walls end exactly on the floor's edge (2.0 + 0.1/2 vs 4.1/2), which differ in the
  /// last bit of a double; 1 nm absorbs that and nothing a planner could exploit.
  double containment_slack = 1e-9;

  /// Tolerance (radians, and on rotation-matrix entries) within which the rai importer treats a
  /// rotation as exactly a multiple of 90 degrees about z. Reference files write identity
  /// rotations as quaternions [1 0 0 0] or [-1 0 0 0], which land exactly on the grid.
  double rotation_tolerance = 1e-9;

  /// Nesting limits of the rai .g parser, so that a malicious or broken file (cyclic Include,
  /// thousands of nested braces) is rejected with a message instead of exhausting the stack.
  int max_include_depth = 16;
  int max_brace_depth = 64;

  /// Most levels of nested arrays and objects a JSON input file (scene or plan) may have. A scene
  /// nests 4 levels deep (bodies[i].parts[k].size), a plan 4 (segments[i].agent_path[k]); a
  /// deeper document is rejected while it is parsed, before any code walks it recursively (a value
  /// nested 100,000 levels deep exhausts the stack of a recursive dump()).
  int max_json_depth = 32;
};

}  // namespace segman
