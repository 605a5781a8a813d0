// The numeric thresholds of the scene concern, in one place: what the JSON loader, the scene
// checks and the rai importer accept. None of them comes from the paper; they are sanity bounds
// on user input chosen so that every one of the 15 reference tasks passes with a wide margin,
// and the size caps keep a hostile file from costing more than a fraction of a second to load
// (measured in docs/design.md, "Input limits"). Each cap is named in the error that enforces it.
#pragma once

#include <cstddef>

namespace segman {

struct SceneLimits {
  /// Any coordinate, extent or radius whose magnitude exceeds this (metres) is rejected as
  /// absurd: the reference arena is 4.1 m wide, so 1 km can only be a unit or typing mistake.
  double max_magnitude = 1e3;

  /// Any angle (radians) whose magnitude exceeds this is rejected as absurd: a turn is at most a
  /// few times 2 pi, and at 1e3 rad a double still holds the angle to ~1e-13 rad.
  double max_angle_magnitude = 1e3;

  /// Most vertices of a convex polygon (a wall or a body part of shape "polygon"). Box2D 2.4's
  /// b2PolygonShape holds at most b2_maxPolygonVertices = 8, and the collision world represents
  /// each polygon by exactly one of them (world.hpp asserts that the two agree), so that signed
  /// distances and penetration depths are those of the whole polygon, not of pieces of it.
  std::size_t max_polygon_vertices = 8;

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

  /// Largest input file (bytes) any reader accepts: a scene at the wall and part caps below is
  /// about 2 MB, the largest plan of the committed results 0.3 MB.
  std::size_t max_input_bytes = std::size_t{16} << 20;

  /// Most walls, and most body parts (all bodies together), a scene may have: the reference
  /// tasks have at most 15 walls and 6 parts. Loading a scene at both caps takes about 0.2 s.
  std::size_t max_walls = 10'000;
  std::size_t max_parts = 10'000;
  /// Most movable bodies: a body is one bit of the collision world's BodyMask (world.hpp's
  /// kMaxBodies, which asserts that the two agree).
  std::size_t max_bodies = 64;

  /// Most frames (top-level nodes, after Include) of a rai .g file, and most Include lines it may
  /// expand in all (the reference scenes: under 100 frames, one Include each). The caps bound the
  /// importer's work even for files that include each other many times over.
  std::size_t max_rai_frames = 50'000;
  std::size_t max_includes = 256;
  /// Most nodes (keys, at every level of braces) a rai import may parse, in the file and all it
  /// includes; max_input_bytes then counts the bytes of all those files together. The reference
  /// frames have about 10 nodes each; the cap leaves 10 for each frame at max_rai_frames, and
  /// bounds the parse of a file that is one frame with a million attributes.
  std::size_t max_rai_nodes = 500'000;
};

}  // namespace segman
