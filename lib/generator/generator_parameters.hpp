// The knobs of the procedural scene families (`segman_bench generate`), each with its default and
// where that default comes from. None is the paper's: the paper has no generated scenes. The
// lattice defaults follow the grid puzzles of published procedural generators for SeGMan scenes
// (a 4 m arena of 0.3 m cells, a 0.135 m agent, 0.18 m boxes); everything else is this project's
// choice, made so that a default suite holds corridors one cell wide, turns in them, and boxes
// that must be moved. docs/generator.md describes the families and the certificate.
#pragma once

#include <cstdint>
#include <string>

namespace segman::generator {

/// A closed range of a knob. A suite spreads integer knobs evenly over it (scene i takes
/// min + i mod (max - min + 1)); a real knob is drawn uniformly in it per scene.
template <class T>
struct Range {
  T min{};
  T max{};
};

/// The lattice and the bodies on it, shared by every family.
struct LatticeParameters {
  int cells = 13;               ///< cells per side: 13 x 0.3 m is the reference's 3.9 m interior
  double cell_size = 0.3;       ///< metres: a one-cell corridor leaves the agent 1.5 cm a side
  double agent_radius = 0.135;  ///< metres
  double object_side = 0.18;    ///< the goal object's square side, metres
  double box_side = 0.18;       ///< a movable box's square side, metres
  double body_corner_radius = 0.02;  ///< of the goal object and boxes: the reference's ssBox r
  double outer_wall = 0.1;      ///< thickness of the fence round the interior: the reference's
};

/// `grid`: independent random wall cells.
struct GridParameters {
  Range<double> wall_density{0.20, 0.35};  ///< share of interior cells that are walls
};

/// `rooms`: the interior cut by full wall lines into rooms, joined by one-cell doorways.
struct RoomsParameters {
  Range<int> rooms_per_side{2, 3};       ///< rooms along x and along y
  int min_room_cells = 3;                ///< a room's inner extent along either axis, at least
  double extra_door_probability = 0.35;  ///< per wall shared by two rooms beyond a spanning tree
  Range<double> clutter{0.0, 0.08};      ///< share of room cells that are wall cells (not at doors)
};

/// `bays`: a hall two cells wide (a random walk of 2 x 2 blocks on a coarse lattice of pitch 3)
/// with dead-end bays one cell wide off it; this project's choice, after puzzles whose goal
/// objects must be parked in one-cell bays.
struct BaysParameters {
  Range<double> wall_share{0.50, 0.70};  ///< share of wall cells the bays are carved down to
  Range<int> bay_depth{1, 3};            ///< cells a bay reaches into the wall
};

/// `maze`: a maze of one-cell corridors on a lattice of 7 x 7 nodes (every other cell), opened
/// by a few loops and small halls; this project's choice.
struct MazeParameters {
  Range<int> loops{2, 5};  ///< walls between two nodes opened beyond the perfect maze
  Range<int> halls{1, 2};  ///< 3 x 3 cell halls cleared in the maze
};

/// `pockets`: an open centre with dead-end pockets one cell wide off its sides; goals at the
/// pockets' ends, two or three stacked in one pocket, so that only the deepest-first order
/// works; this project's choice.
struct PocketsParameters {
  Range<int> pockets{4, 7};               ///< pockets carved off the centre
  Range<int> pocket_depth{2, 3};          ///< cells a pocket reaches out from the centre
  Range<double> centre_clutter{0.05, 0.20};  ///< share of the centre's cells that are walls
  Range<int> stacked{2, 3};               ///< goals stacked in one pocket (multi-object scenes)
};

/// `clutter`: continuous, not cell-aligned scenes (docs/planar-geometry.md, "The clutter family"):
/// turned barriers across the arena, each with one narrow gate; the movables sit in the gates the
/// goal object's route crosses; turned boxes, discs and convex polygons strewn off a witness
/// solution that the validator accepts. Every default is this project's choice: the agent and
/// body sizes are the lattice families' (LatticeParameters), so that both kinds of suite ask for
/// the same fit.
struct ClutterParameters {
  double interior = 3.9;  ///< side of the square interior inside the fence, metres: the 15 tasks'
  Range<double> density{0.02, 0.14};  ///< share of the interior covered by free clutter (summed areas)
  Range<int> barriers{1, 3};  ///< barriers drawn per scene, raised to what the movables need (3 per gate)
  double barrier_spacing = 0.95;  ///< metres between two barriers everywhere inside the interior, at least
  double barrier_tilt = 0.15;     ///< radians: a barrier's normal within this of the scene's main axis
  Range<double> barrier_thickness{0.06, 0.14};  ///< metres
  /// Gap between a gate's jambs and the witness's moving shapes (each side), metres: what the
  /// narrowest passage leaves the agent and the carried body beyond the witness's own motion.
  Range<double> gate_gap{0.002, 0.025};
  Range<double> clutter_gap{0.004, 0.10};  ///< the same for each clutter item, metres
  Range<double> body_size{0.14, 0.22};     ///< goal object's and movables' extents, metres
  double min_goal_distance = 1.4;  ///< metres from the goal object to its goal, straight line
  /// Agent-body signed distance at a witness grasp, metres: inside the validator's 1 mm touch.
  double grasp_gap = 2e-4;
  /// Cells of the criticality proof (a conservative grid over the goal object's translations), metres.
  double proof_cell = 0.02;
  int clutter_tries = 500;  ///< clutter items drawn per scene, at most
  int witness_tries = 400;  ///< relocation spots tried per movable
};

enum class Family { Grid, Rooms, Large, Bays, Maze, Pockets, Clutter };

/// Whether `family` is one of the tight families (bays, maze, pockets): their multi-object
/// scenes are certified as a whole (every goal object and box movable, together) and their goals
/// lean to dead ends.
bool tight_family(Family family);

/// One `segman_bench generate` call: `count` scenes of one family.
struct GenerationParameters {
  Family family = Family::Grid;
  int count = 10;
  std::uint64_t seed = 1;
  LatticeParameters lattice;
  GridParameters grid;
  RoomsParameters rooms;
  BaysParameters bays;
  MazeParameters maze;
  PocketsParameters pockets;
  ClutterParameters clutter;
  /// Degrees: every scene turned by this about the arena's centre (transform_scene), its witness
  /// with it; 0 leaves the scenes as drawn.
  double rotate_degrees = 0.0;
  Range<int> movables{0, 6};      ///< boxes that must be moved, spread over the suite
  /// Goal objects per scene, each with its own goal, spread over the suite independently of the
  /// movables. 1: the single-object scenes (the draws and the scenes are exactly those of a
  /// generator without this knob).
  Range<int> goals{1, 1};
  /// Placements of the further goal objects tried per certified scene, looking for one where an
  /// object's route crosses another object or its goal (a precedence).
  int goal_placements = 50;
  int min_goal_distance = 4;      ///< cells from the goal object to the goal, walls only
  int attempts = 2000;            ///< candidate scenes per requested scene before giving up
  int box_placements = 20;        ///< box placements tried per candidate layout
  int solver_budget = 20000;      ///< states the cell puzzle search may expand per check
  /// The difficulty knob: the certificate's fewest pushes and pulls (the whole puzzle's) must be at
  /// least this many, else the candidate is refused. 0: no floor.
  int min_manipulations = 0;
  /// Tight families: share of goals drawn on dead-end cells (a free cell with one free
  /// neighbour) rather than on any free cell; this project's choice.
  double dead_end_goal_share = 0.7;
  /// Tight families: goal-object placements drawn per layout, looking for one where an object
  /// sits on another's wall-only route (it must move first).
  int parking_placements = 30;
  std::string name_prefix;        ///< scene names: <prefix>-<index>; default: the family's name
};

/// The defaults of a family: `large` is the grid family on 25 x 25 cells (a 7.5 m interior).
GenerationParameters default_parameters(Family family);

const char* family_name(Family family);
/// Throws std::invalid_argument naming the knob when a value is out of range or inconsistent.
void check_parameters(const GenerationParameters& p);

/// The generator's algorithm version, recorded in every scene it writes.
inline constexpr int kGeneratorVersion = 1;
inline constexpr const char* kGeneratorProgram = "segman_bench generate";

}  // namespace segman::generator
