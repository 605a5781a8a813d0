#include "generator/families.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>

namespace segman::generator {

const char* family_name(Family family) {
  switch (family) {
    case Family::Grid: return "grid";
    case Family::Rooms: return "rooms";
    case Family::Large: return "large";
  }
  return "?";
}

GenerationParameters default_parameters(Family family) {
  GenerationParameters p;
  p.family = family;
  switch (family) {
    case Family::Grid: break;
    case Family::Rooms: p.movables = {0, 4}; break;
    case Family::Large:
      p.lattice.cells = 25;
      p.min_goal_distance = 10;
      break;
  }
  return p;
}

namespace {

/// Random numbers from the raw 64-bit stream only, so that a suite is the same whatever the
/// standard library's distributions do.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double between(double lo, double hi) { return lo + (hi - lo) * unit(); }
  int below(int n) { return static_cast<int>(engine_() % static_cast<std::uint64_t>(n)); }
  int between(int lo, int hi) { return lo + below(hi - lo + 1); }
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[static_cast<std::size_t>(below(static_cast<int>(i)))]);
  }

 private:
  std::mt19937_64 engine_;
};

/// SplitMix64: decorrelates the per-scene seeds of one suite seed.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

struct Layout {
  CellMap map;
  std::vector<Cell> doors;  ///< doorway cells (rooms)
  std::map<std::string, double> parameters;
};

Layout grid_layout(const GenerationParameters& p, Draw& draw) {
  Layout layout{CellMap(p.lattice.cells, p.lattice.cells), {}, {}};
  const double density = draw.between(p.grid.wall_density.min, p.grid.wall_density.max);
  for (Cell c = 0; c < layout.map.cell_count(); ++c) layout.map.set_wall(c, draw.unit() < density);
  layout.parameters["wall_density"] = density;
  return layout;
}

/// Extents of `rooms` rooms along a side of `cells` cells with one wall cell between two rooms,
/// each at least `min_extent`: the spare cells dealt out at random.
std::vector<int> room_extents(int cells, int rooms, int min_extent, Draw& draw) {
  std::vector<int> extents(static_cast<std::size_t>(rooms), min_extent);
  for (int spare = cells - (rooms - 1) - rooms * min_extent; spare > 0; --spare)
    ++extents[static_cast<std::size_t>(draw.below(rooms))];
  return extents;
}

Layout rooms_layout(const GenerationParameters& p, Draw& draw) {
  const int n = p.lattice.cells;
  Layout layout{CellMap(n, n), {}, {}};
  CellMap& map = layout.map;
  const int rx = draw.between(p.rooms.rooms_per_side.min, p.rooms.rooms_per_side.max);
  const int ry = draw.between(p.rooms.rooms_per_side.min, p.rooms.rooms_per_side.max);
  // Room r along an axis spans [start[r], start[r] + extent[r]); a wall line follows each room
  // but the last.
  const auto starts = [](const std::vector<int>& extents) {
    std::vector<int> s{0};
    for (std::size_t r = 0; r + 1 < extents.size(); ++r) s.push_back(s.back() + extents[r] + 1);
    return s;
  };
  const std::vector<int> ex = room_extents(n, rx, p.rooms.min_room_cells, draw);
  const std::vector<int> ey = room_extents(n, ry, p.rooms.min_room_cells, draw);
  const std::vector<int> sx = starts(ex), sy = starts(ey);
  for (int r = 0; r + 1 < rx; ++r)
    for (int y = 0; y < n; ++y) map.set_wall(map.cell(sx[static_cast<std::size_t>(r)] + ex[static_cast<std::size_t>(r)], y), true);
  for (int r = 0; r + 1 < ry; ++r)
    for (int x = 0; x < n; ++x) map.set_wall(map.cell(x, sy[static_cast<std::size_t>(r)] + ey[static_cast<std::size_t>(r)]), true);

  // Doors: a random spanning tree of the room graph (every room reachable), then each remaining
  // shared wall with extra_door_probability. A door is one cell of the shared wall segment.
  struct Wall { int a, b; bool vertical; int ix, iy; };
  std::vector<Wall> walls;
  const auto room = [rx](int ix, int iy) { return ix + iy * rx; };
  for (int iy = 0; iy < ry; ++iy)
    for (int ix = 0; ix < rx; ++ix) {
      if (ix + 1 < rx) walls.push_back({room(ix, iy), room(ix + 1, iy), true, ix, iy});
      if (iy + 1 < ry) walls.push_back({room(ix, iy), room(ix, iy + 1), false, ix, iy});
    }
  draw.shuffle(walls);
  std::vector<int> parent(static_cast<std::size_t>(rx * ry));
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&parent](int r) {
    while (parent[static_cast<std::size_t>(r)] != r) r = parent[static_cast<std::size_t>(r)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(r)])];
    return r;
  };
  for (const Wall& w : walls) {
    const bool joins = root(w.a) != root(w.b);
    if (joins) parent[static_cast<std::size_t>(root(w.a))] = root(w.b);
    if (!joins && draw.unit() >= p.rooms.extra_door_probability) continue;
    const auto i = [](const std::vector<int>& v, int k) { return v[static_cast<std::size_t>(k)]; };
    const Cell door = w.vertical
                          ? map.cell(i(sx, w.ix) + i(ex, w.ix), i(sy, w.iy) + draw.below(i(ey, w.iy)))
                          : map.cell(i(sx, w.ix) + draw.below(i(ex, w.ix)), i(sy, w.iy) + i(ey, w.iy));
    map.set_wall(door, false);
    layout.doors.push_back(door);
  }
  // Clutter inside the rooms, never on a door or on the cells either side of one.
  std::vector<std::uint8_t> keep(static_cast<std::size_t>(map.cell_count()), 0);
  for (const Cell d : layout.doors) {
    keep[static_cast<std::size_t>(d)] = 1;
    for (int k = 0; k < 4; ++k)
      if (const Cell nb = map.step(d, k); nb != kNoCell) keep[static_cast<std::size_t>(nb)] = 1;
  }
  const double clutter = draw.between(p.rooms.clutter.min, p.rooms.clutter.max);
  for (Cell c = 0; c < map.cell_count(); ++c)
    if (!map.is_wall(c) && !keep[static_cast<std::size_t>(c)] && draw.unit() < clutter) map.set_wall(c, true);
  layout.parameters["rooms_x"] = rx;
  layout.parameters["rooms_y"] = ry;
  layout.parameters["clutter"] = clutter;
  return layout;
}

/// The free cells of the largest 4-connected free component.
std::vector<Cell> largest_component(const CellMap& map) {
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(map.cell_count()), 0);
  std::vector<Cell> best;
  for (Cell c = 0; c < map.cell_count(); ++c) {
    if (map.is_wall(c) || seen[static_cast<std::size_t>(c)]) continue;
    const std::vector<int> dist = map.distances(c);
    std::vector<Cell> component;
    for (Cell k = 0; k < map.cell_count(); ++k)
      if (dist[static_cast<std::size_t>(k)] >= 0) {
        component.push_back(k);
        seen[static_cast<std::size_t>(k)] = 1;
      }
    if (component.size() > best.size()) best = std::move(component);
  }
  return best;
}

/// Why candidates were refused, counted, for the message when a scene cannot be made.
struct Refusals {
  std::map<std::string, int> counts;
  void add(const std::string& why) { ++counts[why]; }
  std::string most_common() const {
    std::string best;
    int n = 0;
    for (const auto& [why, k] : counts)
      if (k > n) best = why, n = k;
    return best.empty() ? "no candidate" : fmt::format("{} ({} of the candidates)", best, n);
  }
};

/// Boxes for `puzzle`: `k` distinct cells the relaxed solution passes through (never the agent's,
/// the object's or the goal's cell). Doorways and the route's last cell before the goal first
/// (the rooms family's blockers), the rest at random.
std::optional<std::vector<Cell>> place_boxes(const CellPuzzle& puzzle, const CellSolution& relaxed,
                                             const std::vector<Cell>& doors, int k, Draw& draw) {
  std::vector<Cell> first, rest;
  const std::size_t route = relaxed.object_route.size();
  const Cell before_goal = route >= 2 ? relaxed.object_route[route - 2] : kNoCell;
  for (Cell c = 0; c < puzzle.map.cell_count(); ++c) {
    if (!relaxed.visited[static_cast<std::size_t>(c)] || c == puzzle.agent || c == puzzle.object ||
        c == puzzle.goal)
      continue;
    const bool preferred = c == before_goal || std::find(doors.begin(), doors.end(), c) != doors.end();
    (preferred ? first : rest).push_back(c);
  }
  if (static_cast<int>(first.size() + rest.size()) < k) return std::nullopt;
  draw.shuffle(first);
  draw.shuffle(rest);
  // Doorways and the goal's front take at most half of the boxes, so that scenes with several
  // boxes also hold boxes elsewhere on the route.
  std::vector<Cell> boxes;
  const int preferred = std::min<int>(static_cast<int>(first.size()), doors.empty() && before_goal == kNoCell ? 0 : (k + 1) / 2);
  boxes.insert(boxes.end(), first.begin(), first.begin() + preferred);
  rest.insert(rest.end(), first.begin() + preferred, first.end());
  draw.shuffle(rest);
  boxes.insert(boxes.end(), rest.begin(), rest.begin() + (k - preferred));
  return boxes;
}

/// Whether `cells` (a route, or the cells already taken) holds `c`.
bool holds(const std::vector<Cell>& cells, Cell c) {
  return std::find(cells.begin(), cells.end(), c) != cells.end();
}

/// The further goal objects of a multi-object scene: `goal_count - 1` pairs (object cell, goal cell)
/// on free cells of `component` that nothing else takes, each goal at least `min_distance` cells
/// (walls only) from its object and each pair solvable on its own with every other body removed.
/// Of up to p.goal_placements draws the first where some object's relaxed route crosses another
/// goal object or its goal (a precedence) is kept, else the last solvable one; `precedences`
/// counts such ordered pairs. std::nullopt when no draw was solvable.
std::optional<std::vector<CellPuzzle::ObjectGoalCells>> place_goal_objects(
    const GenerationParameters& p, int goal_count, const CellPuzzle& puzzle, const CellSolution& relaxed,
    const std::vector<Cell>& component, Draw& draw, int* precedences) {
  std::optional<std::vector<CellPuzzle::ObjectGoalCells>> kept;
  for (int placement = 0; placement < p.goal_placements; ++placement) {
    std::vector<Cell> taken{puzzle.agent, puzzle.object, puzzle.goal};
    taken.insert(taken.end(), puzzle.boxes.begin(), puzzle.boxes.end());
    const auto free_cells = [&] {
      std::vector<Cell> cells;
      for (const Cell c : component)
        if (!holds(taken, c)) cells.push_back(c);
      return cells;
    };
    std::vector<CellPuzzle::ObjectGoalCells> pairs;
    std::vector<std::vector<Cell>> routes{relaxed.object_route};
    for (int m = 1; m < goal_count; ++m) {
      const std::vector<Cell> cells = free_cells();
      if (cells.size() < 2) break;
      const Cell object = cells[static_cast<std::size_t>(draw.below(static_cast<int>(cells.size())))];
      const std::vector<int> from = puzzle.map.distances(object);
      std::vector<Cell> goals;
      for (const Cell c : cells)
        if (c != object && from[static_cast<std::size_t>(c)] >= p.min_goal_distance) goals.push_back(c);
      if (goals.empty()) break;
      const Cell goal = goals[static_cast<std::size_t>(draw.below(static_cast<int>(goals.size())))];
      CellPuzzle alone{puzzle.map, puzzle.agent, object, goal, {}, {}};
      const CellSolution solution = solve_cell_puzzle(alone, BoxRule::Removed, p.solver_budget);
      if (!solution.solved()) break;
      pairs.push_back({object, goal});
      routes.push_back(solution.object_route);
      taken.push_back(object);
      taken.push_back(goal);
    }
    if (static_cast<int>(pairs.size()) + 1 < goal_count) continue;
    std::vector<std::pair<Cell, Cell>> all{{puzzle.object, puzzle.goal}};
    for (const auto& g : pairs) all.emplace_back(g.object, g.goal);
    int count = 0;
    for (std::size_t i = 0; i < all.size(); ++i)
      for (std::size_t j = 0; j < all.size(); ++j)
        if (i != j && (holds(routes[i], all[j].first) || holds(routes[i], all[j].second))) ++count;
    kept = pairs;
    *precedences = count;
    if (count > 0) break;
  }
  return kept;
}

}  // namespace

int movables_for(const GenerationParameters& p, int index) {
  return p.movables.min + index % (p.movables.max - p.movables.min + 1);
}

int goals_for(const GenerationParameters& p, int index) {
  const int span = p.movables.max - p.movables.min + 1;
  return p.goals.min + (index / span) % (p.goals.max - p.goals.min + 1);
}

std::optional<GeneratedScene> generate_scene(const GenerationParameters& p, int index,
                                             std::string* why) {
  Draw draw(mix(mix(p.seed) ^ static_cast<std::uint64_t>(index)));
  const int k = movables_for(p, index);
  const int goal_count = goals_for(p, index);
  Refusals refusals;
  for (int attempt = 1; attempt <= p.attempts; ++attempt) {
    Layout layout = p.family == Family::Rooms ? rooms_layout(p, draw) : grid_layout(p, draw);
    const std::vector<Cell> component = largest_component(layout.map);
    if (static_cast<int>(component.size()) < k + 3 + p.min_goal_distance) {
      refusals.add("too few connected free cells");
      continue;
    }
    CellPuzzle puzzle{layout.map, kNoCell, kNoCell, kNoCell, {}, {}};
    puzzle.object = component[static_cast<std::size_t>(draw.below(static_cast<int>(component.size())))];
    const std::vector<int> from_object = layout.map.distances(puzzle.object);
    std::vector<Cell> goals, starts;
    for (const Cell c : component) {
      if (from_object[static_cast<std::size_t>(c)] >= p.min_goal_distance) goals.push_back(c);
      if (c != puzzle.object) starts.push_back(c);
    }
    if (goals.empty()) {
      refusals.add("no goal cell far enough from the goal object");
      continue;
    }
    puzzle.goal = goals[static_cast<std::size_t>(draw.below(static_cast<int>(goals.size())))];
    std::erase(starts, puzzle.goal);
    puzzle.agent = starts[static_cast<std::size_t>(draw.below(static_cast<int>(starts.size())))];
    const CellSolution relaxed = solve_cell_puzzle(puzzle, BoxRule::Removed, p.solver_budget);
    if (!relaxed.solved()) {
      refusals.add("not solvable even without boxes");
      continue;
    }
    std::optional<CellSolution> certified;
    if (k == 0) certified = relaxed;
    for (int placement = 0; !certified && placement < p.box_placements; ++placement) {
      const auto boxes = place_boxes(puzzle, relaxed, layout.doors, k, draw);
      if (!boxes) {
        refusals.add("the relaxed solution passes too few cells for the boxes");
        break;
      }
      puzzle.boxes = *boxes;
      const CellSolution as_walls = solve_cell_puzzle(puzzle, BoxRule::AsWalls, p.solver_budget);
      if (as_walls.status != CellSolution::Status::Unsolvable) {
        refusals.add("boxes not critical (solvable with them as walls)");
        continue;
      }
      const CellSolution movable = solve_cell_puzzle(puzzle, BoxRule::Movable, p.solver_budget);
      if (!movable.solved()) {
        refusals.add(movable.status == CellSolution::Status::Unsolvable
                         ? "not solvable with the boxes movable"
                         : "cell puzzle search budget exhausted");
        continue;
      }
      certified = movable;
    }
    if (!certified) continue;
    int precedences = 0;
    if (goal_count > 1) {
      const auto more = place_goal_objects(p, goal_count, puzzle, relaxed, component, draw, &precedences);
      if (!more) {
        refusals.add("no room for the further goal objects");
        continue;
      }
      puzzle.more_goals = *more;
    }

    GeneratedScene made{scene_from_puzzle(puzzle, p.lattice), puzzle, *certified, attempt};
    Scene& scene = made.scene;
    const std::string prefix = p.name_prefix.empty() ? family_name(p.family) : p.name_prefix;
    scene.task = fmt::format("{}-{:03d}", prefix, index);
    scene.paper_name = fmt::format("{}{} {:03d}", static_cast<char>(std::toupper(prefix[0])), prefix.substr(1), index);
    scene.category = k > 0 ? "with-obstacle" : "no-obstacle";
    scene.source = fmt::format("{} --family {} --seed {} (scene {})", kGeneratorProgram,
                               family_name(p.family), p.seed, index);
    GeneratorRecord record;
    record.program = kGeneratorProgram;
    record.version = kGeneratorVersion;
    record.family = family_name(p.family);
    record.seed = p.seed;
    record.index = index;
    record.parameters = layout.parameters;
    record.parameters["cells"] = p.lattice.cells;
    record.parameters["cell_size"] = p.lattice.cell_size;
    record.parameters["agent_radius"] = p.lattice.agent_radius;
    record.parameters["object_side"] = p.lattice.object_side;
    record.parameters["box_side"] = p.lattice.box_side;
    record.parameters["movables"] = k;
    record.parameters["min_goal_distance"] = p.min_goal_distance;
    record.parameters["goal_distance"] = from_object[static_cast<std::size_t>(puzzle.goal)];
    if (goal_count > 1) {
      record.parameters["goals"] = goal_count;
      record.certificate["precedences"] = precedences;
    }
    record.certificate["relaxed_manipulations"] = relaxed.manipulations;
    record.certificate["manipulations"] = certified->manipulations;
    record.certificate["object_moves"] = certified->object_moves;
    record.certificate["box_moves"] = certified->box_moves;
    record.certificate["states_expanded"] = certified->expanded;
    record.certificate["attempts"] = attempt;
    scene.generator = std::move(record);
    return made;
  }
  if (why) *why = refusals.most_common();
  return std::nullopt;
}

Scene scene_from_puzzle(const CellPuzzle& puzzle, const LatticeParameters& lattice) {
  const CellMap& map = puzzle.map;
  const double c = lattice.cell_size, t = lattice.outer_wall;
  const Vec2 interior_min(-0.5 * c * map.width(), -0.5 * c * map.height());
  const Vec2 interior_max = -interior_min;
  const auto centre = [&](Cell cell) {
    return Vec2(interior_min.x() + (map.x(cell) + 0.5) * c, interior_min.y() + (map.y(cell) + 0.5) * c);
  };
  Scene scene;
  scene.arena_min = interior_min - Vec2::Constant(t);
  scene.arena_max = interior_max + Vec2::Constant(t);
  const Vec2 outer = scene.arena_max - scene.arena_min;
  scene.walls.push_back({"outwall_bottom", {Vec2(0.0, interior_min.y() - 0.5 * t), Vec2(outer.x(), t), 0.0}});
  scene.walls.push_back({"outwall_top", {Vec2(0.0, interior_max.y() + 0.5 * t), Vec2(outer.x(), t), 0.0}});
  scene.walls.push_back({"outwall_left", {Vec2(interior_min.x() - 0.5 * t, 0.0), Vec2(t, map.height() * c), 0.0}});
  scene.walls.push_back({"outwall_right", {Vec2(interior_max.x() + 0.5 * t, 0.0), Vec2(t, map.height() * c), 0.0}});
  // Wall cells merged greedily into maximal rectangles: a run along x, grown along y while the
  // whole run stays wall. Fewer, larger boxes, and no seams inside a wall for a disc to catch on.
  std::vector<std::uint8_t> used(static_cast<std::size_t>(map.cell_count()), 0);
  const auto open_wall = [&](int x, int y) {
    return map.is_wall(map.cell(x, y)) && !used[static_cast<std::size_t>(map.cell(x, y))];
  };
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      if (!open_wall(x, y)) continue;
      int x1 = x;
      while (x1 + 1 < map.width() && open_wall(x1 + 1, y)) ++x1;
      int y1 = y;
      const auto row_open = [&](int row) {
        for (int k = x; k <= x1; ++k)
          if (!open_wall(k, row)) return false;
        return true;
      };
      while (y1 + 1 < map.height() && row_open(y1 + 1)) ++y1;
      for (int yy = y; yy <= y1; ++yy)
        for (int xx = x; xx <= x1; ++xx) used[static_cast<std::size_t>(map.cell(xx, yy))] = 1;
      const Vec2 lo = centre(map.cell(x, y)) - Vec2::Constant(0.5 * c);
      const Vec2 hi = centre(map.cell(x1, y1)) + Vec2::Constant(0.5 * c);
      scene.walls.push_back({fmt::format("wall_{}_{}", x, y), {0.5 * (lo + hi), hi - lo, 0.0}});
    }
  scene.agent = Agent{"ego", centre(puzzle.agent), lattice.agent_radius};
  const auto square = [&](const std::string& name, Cell cell, double side) {
    return Body{name, centre(cell),
                {NamedBox{name, RoundedBox{Vec2::Zero(), Vec2::Constant(side), lattice.body_corner_radius}}}};
  };
  scene.bodies.push_back(square("obj", puzzle.object, lattice.object_side));
  for (std::size_t i = 0; i < puzzle.boxes.size(); ++i) {
    const std::string name = fmt::format("obj{}", i + 1);
    scene.bodies.push_back(square(name, puzzle.boxes[i], lattice.box_side));
    scene.movable_obstacles.push_back(name);
  }
  scene.goal_object = "obj";
  const Vec2 goal_size(0.2, 0.2);  // the reference tasks' goal region
  scene.goal = Goal{"goal", centre(puzzle.goal), goal_size};
  // Further goal objects: goal object k (from 2) is gobj<k>, its goal goal<k>.
  for (std::size_t i = 0; i < puzzle.more_goals.size(); ++i) {
    const std::string object = fmt::format("gobj{}", i + 2);
    scene.bodies.push_back(square(object, puzzle.more_goals[i].object, lattice.object_side));
    scene.more_goals.push_back(
        {object, Goal{fmt::format("goal{}", i + 2), centre(puzzle.more_goals[i].goal), goal_size}});
  }
  return scene;
}

void check_parameters(const GenerationParameters& p) {
  const auto fail = [](const std::string& knob, const std::string& problem) {
    throw std::invalid_argument(knob + ": " + problem);
  };
  const LatticeParameters& l = p.lattice;
  if (p.count < 1 || p.count > 100000) fail("--count", "must be 1 to 100000");
  if (l.cells < 3 || l.cells > 200) fail("--cells", "must be 3 to 200");
  if (!(l.cell_size > 0.0) || l.cell_size > 10.0) fail("--cell-size", "must be in (0, 10] m");
  if (!(l.agent_radius > 0.0) || 2.0 * l.agent_radius >= l.cell_size)
    fail("--agent-radius", fmt::format("the agent must fit a cell: 0 < radius < {} m", 0.5 * l.cell_size));
  for (const auto& [knob, side] : {std::pair{"--object-side", l.object_side}, std::pair{"--box-side", l.box_side}})
    if (!(side > 2.0 * l.body_corner_radius) || side >= l.cell_size)
      fail(knob, fmt::format("must be in ({}, {}) m (a body fits its cell)", 2.0 * l.body_corner_radius, l.cell_size));
  if (p.movables.min < 0 || p.movables.max < p.movables.min) fail("--movables", "must be MIN-MAX with 0 <= MIN <= MAX");
  if (p.movables.max > 60) fail("--movables", "at most 60 boxes (one bit each in the world's body mask)");
  if (p.min_goal_distance < 1) fail("--goal-distance", "must be at least 1 cell");
  if (p.goals.min < 1 || p.goals.max > 12 || p.goals.max < p.goals.min)
    fail("--goals", "must be N or MIN-MAX with 1 <= MIN <= MAX <= 12");
  if (p.goal_placements < 1) fail("goal_placements", "must be at least 1");
  if (p.attempts < 1) fail("--attempts", "must be at least 1");
  if (p.solver_budget < 1) fail("--solver-budget", "must be at least 1");
  const double cells = static_cast<double>(l.cells) * l.cells;
  double free_share = 1.0;
  if (p.family == Family::Rooms) {
    const RoomsParameters& r = p.rooms;
    if (r.rooms_per_side.min < 1 || r.rooms_per_side.max < r.rooms_per_side.min)
      fail("--rooms", "must be MIN-MAX with 1 <= MIN <= MAX");
    if (r.min_room_cells < 1) fail("min_room_cells", "must be at least 1");
    if (r.rooms_per_side.max * r.min_room_cells + r.rooms_per_side.max - 1 > l.cells)
      fail("--rooms", fmt::format("{} rooms of {} cells and their walls do not fit {} cells",
                                  r.rooms_per_side.max, r.min_room_cells, l.cells));
    if (r.clutter.min < 0.0 || r.clutter.max > 0.9 || r.clutter.max < r.clutter.min)
      fail("--clutter", "must be MIN-MAX within [0, 0.9]");
    free_share = 1.0 - r.clutter.max;
  } else {
    const Range<double>& d = p.grid.wall_density;
    if (d.min < 0.0 || d.max > 0.9 || d.max < d.min) fail("--wall-density", "must be MIN-MAX within [0, 0.9]");
    free_share = 1.0 - d.max;
  }
  // The agent, the goal object, the goal and the boxes each need a free cell, and the goal lies
  // min_goal_distance cells from the object.
  if (p.movables.max + 2 * p.goals.max + p.min_goal_distance > cells * free_share)
    fail("--movables", fmt::format("{} boxes and {} goal object(s) with goals {} cells away cannot fit "
                                   "the ~{:.0f} free cells of a {} x {} lattice", p.movables.max, p.goals.max,
                                   p.min_goal_distance, cells * free_share, l.cells, l.cells));
}

}  // namespace segman::generator
