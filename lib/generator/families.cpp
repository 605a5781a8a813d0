#include "generator/families.hpp"

#include "generator/clutter.hpp"
#include "generator/draw.hpp"
#include "manipulation_plan/validator.hpp"
#include "scene/scene_transform.hpp"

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
    case Family::Bays: return "bays";
    case Family::Maze: return "maze";
    case Family::Pockets: return "pockets";
    case Family::Clutter: return "clutter";
  }
  return "?";
}

bool tight_family(Family family) {
  return family == Family::Bays || family == Family::Maze || family == Family::Pockets;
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
    case Family::Bays:
    case Family::Maze:
    case Family::Pockets:
      // The whole puzzle with several goal objects in one-cell corridors needs a larger search
      // than one object does: this project's measurement, 4 goal objects and 2 boxes certified
      // within 3 * 10^3 - 10^5 states; a refused candidate costs the whole budget, so not more.
      p.movables = {0, 4};
      p.solver_budget = 60000;
      p.min_goal_distance = 3;
      break;
    case Family::Clutter:
      // Most clutter candidates are refused within a millisecond (barriers too close, no room to
      // park a movable); scenes with 6 movables needed up to ~80 000 (this project's measurement).
      p.attempts = 100000;
      break;
  }
  return p;
}

namespace {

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

/// A hall two cells wide: 2 x 2 blocks on a coarse lattice of pitch 3 (a wall line between two
/// blocks), joined along a self-avoiding random walk by two-cell gaps; then one-cell dead-end bays
/// off it until the wall share falls to the drawn target.
Layout bays_layout(const GenerationParameters& p, Draw& draw) {
  const int n = p.lattice.cells;
  Layout layout{CellMap(n, n), {}, {}};
  CellMap& map = layout.map;
  for (Cell c = 0; c < map.cell_count(); ++c) map.set_wall(c, true);
  const double wall_share = draw.between(p.bays.wall_share.min, p.bays.wall_share.max);
  const int target_free = static_cast<int>(std::lround((1.0 - wall_share) * map.cell_count()));
  const int blocks = std::max(1, (n - 1) / 3);  // block i spans cells 3i+1, 3i+2
  const auto block_origin = [](int i) { return 3 * i + 1; };
  int free = 0;
  const auto carve = [&](int x, int y) {
    if (!map.contains(x, y) || !map.is_wall(map.cell(x, y))) return;
    map.set_wall(map.cell(x, y), false);
    ++free;
  };
  std::vector<std::uint8_t> used(static_cast<std::size_t>(blocks * blocks), 0);
  int bx = draw.below(blocks), by = draw.below(blocks);
  int hall_blocks = 0;
  for (;;) {
    used[static_cast<std::size_t>(bx + by * blocks)] = 1;
    ++hall_blocks;
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) carve(block_origin(bx) + dx, block_origin(by) + dy);
    std::vector<int> next;
    for (int d = 0; d < 4; ++d) {
      const int nx = bx + (d == 0) - (d == 2), ny = by + (d == 1) - (d == 3);
      if (nx >= 0 && ny >= 0 && nx < blocks && ny < blocks && !used[static_cast<std::size_t>(nx + ny * blocks)])
        next.push_back(d);
    }
    // A further block costs 6 free cells; the bays need some of the free share too.
    if (next.empty() || free + 6 > (3 * target_free) / 4) break;
    const int d = next[static_cast<std::size_t>(draw.below(static_cast<int>(next.size())))];
    const int nx = bx + (d == 0) - (d == 2), ny = by + (d == 1) - (d == 3);
    // The gap: the wall line between the two blocks, two cells wide.
    for (int k = 0; k < 2; ++k) {
      if (d == 0 || d == 2) carve(block_origin(std::max(bx, nx)) - 1, block_origin(by) + k);
      else carve(block_origin(bx) + k, block_origin(std::max(by, ny)) - 1);
    }
    bx = nx, by = ny;
  }
  // Bays: from a hall cell into the wall, straight, each cell touching only the one before it.
  std::vector<Cell> hall;
  for (Cell c = 0; c < map.cell_count(); ++c)
    if (!map.is_wall(c)) hall.push_back(c);
  int bays = 0;
  for (int tries = 0; tries < 400 && free < target_free; ++tries) {
    Cell at = hall[static_cast<std::size_t>(draw.below(static_cast<int>(hall.size())))];
    const int d = draw.below(4);
    const int depth = draw.between(p.bays.bay_depth.min, p.bays.bay_depth.max);
    std::vector<Cell> bay;
    for (int k = 0; k < depth; ++k) {
      const Cell c = map.step(at, d);
      if (c == kNoCell || !map.is_wall(c)) break;
      bool alone = true;  // no free neighbour but the cell it comes from
      for (int e = 0; e < 4; ++e) {
        const Cell nb = map.step(c, e);
        if (nb != kNoCell && nb != at && !map.is_wall(nb)) alone = false;
      }
      if (!alone) break;
      map.set_wall(c, false);  // carved now so that the next cell's check sees it
      bay.push_back(c);
      at = c;
    }
    if (bay.empty()) continue;
    free += static_cast<int>(bay.size());
    ++bays;
  }
  layout.parameters["wall_share"] = wall_share;
  layout.parameters["hall_blocks"] = hall_blocks;
  layout.parameters["bays"] = bays;
  return layout;
}

/// A maze of one-cell corridors: nodes on every other cell (7 x 7 on 13 cells), a perfect maze by
/// a randomised depth-first search, a few extra openings (loops) and 3 x 3 halls.
Layout maze_layout(const GenerationParameters& p, Draw& draw) {
  const int n = p.lattice.cells;
  Layout layout{CellMap(n, n), {}, {}};
  CellMap& map = layout.map;
  for (Cell c = 0; c < map.cell_count(); ++c) map.set_wall(c, true);
  const int m = (n + 1) / 2;  // nodes per side, at cells 0, 2, ..., 2(m-1)
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) map.set_wall(map.cell(2 * i, 2 * j), false);
  const auto open_between = [&](int i, int j, int d) {
    const int x = 2 * i + (d == 0) - (d == 2), y = 2 * j + (d == 1) - (d == 3);
    if (map.contains(x, y)) map.set_wall(map.cell(x, y), false);
  };
  const auto node_ok = [m](int i, int j) { return i >= 0 && j >= 0 && i < m && j < m; };
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(m * m), 0);
  std::vector<std::pair<int, int>> stack{{draw.below(m), draw.below(m)}};
  seen[static_cast<std::size_t>(stack[0].first + stack[0].second * m)] = 1;
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    std::vector<int> next;
    for (int d = 0; d < 4; ++d) {
      const int ni = i + (d == 0) - (d == 2), nj = j + (d == 1) - (d == 3);
      if (node_ok(ni, nj) && !seen[static_cast<std::size_t>(ni + nj * m)]) next.push_back(d);
    }
    if (next.empty()) {
      stack.pop_back();
      continue;
    }
    const int d = next[static_cast<std::size_t>(draw.below(static_cast<int>(next.size())))];
    open_between(i, j, d);
    const int ni = i + (d == 0) - (d == 2), nj = j + (d == 1) - (d == 3);
    seen[static_cast<std::size_t>(ni + nj * m)] = 1;
    stack.push_back({ni, nj});
  }
  const int loops = draw.between(p.maze.loops.min, p.maze.loops.max);
  int opened = 0;
  for (int tries = 0; tries < 200 && opened < loops; ++tries) {
    const int i = draw.below(m), j = draw.below(m), d = draw.below(2);  // +x or +y
    if (!node_ok(i + (d == 0), j + (d == 1))) continue;
    const Cell between = map.cell(2 * i + (d == 0), 2 * j + (d == 1));
    if (!map.is_wall(between)) continue;
    map.set_wall(between, false);
    ++opened;
  }
  const int halls = draw.between(p.maze.halls.min, p.maze.halls.max);
  for (int h = 0; h < halls && m >= 2; ++h) {
    const int i = draw.below(m - 1), j = draw.below(m - 1);
    for (int y = 2 * j; y <= 2 * j + 2; ++y)
      for (int x = 2 * i; x <= 2 * i + 2; ++x) map.set_wall(map.cell(x, y), false);
  }
  layout.parameters["loops"] = opened;
  layout.parameters["halls"] = halls;
  return layout;
}

/// An open centre (cells [depth, n-1-depth] on both axes, lightly cluttered) and straight pockets
/// one cell wide out of its sides; `pockets` gets each pocket's cells, entrance first.
Layout pockets_layout(const GenerationParameters& p, Draw& draw, std::vector<std::vector<Cell>>& pockets) {
  const int n = p.lattice.cells;
  Layout layout{CellMap(n, n), {}, {}};
  CellMap& map = layout.map;
  for (Cell c = 0; c < map.cell_count(); ++c) map.set_wall(c, true);
  const int reach = std::min(p.pockets.pocket_depth.max, (n - 3) / 2);
  const int lo = reach, hi = n - 1 - reach;
  const double clutter = draw.between(p.pockets.centre_clutter.min, p.pockets.centre_clutter.max);
  for (int y = lo; y <= hi; ++y)
    for (int x = lo; x <= hi; ++x) map.set_wall(map.cell(x, y), draw.unit() < clutter);
  // Candidate pockets: every side position, shuffled; one taken when neither side neighbour on
  // the same side is taken (a wall cell between two pockets).
  struct Candidate { int side, along; };
  std::vector<Candidate> candidates;
  for (int side = 0; side < 4; ++side)
    for (int along = lo; along <= hi; ++along) candidates.push_back({side, along});
  draw.shuffle(candidates);
  const int wanted = draw.between(p.pockets.pockets.min, p.pockets.pockets.max);
  std::vector<std::vector<int>> taken(4);
  pockets.clear();
  for (const Candidate& c : candidates) {
    if (static_cast<int>(pockets.size()) >= wanted) break;
    bool near = false;
    for (const int a : taken[static_cast<std::size_t>(c.side)]) near = near || std::abs(a - c.along) < 2;
    if (near) continue;
    taken[static_cast<std::size_t>(c.side)].push_back(c.along);
    const int depth = draw.between(p.pockets.pocket_depth.min, reach);
    // Side 0: out of x = hi along +x, 1: out of y = hi along +y, 2: -x, 3: -y.
    const auto at = [&](int k) {  // k = 0 the centre cell at the entrance, 1.. the pocket
      switch (c.side) {
        case 0: return map.cell(hi + k, c.along);
        case 1: return map.cell(c.along, hi + k);
        case 2: return map.cell(lo - k, c.along);
        default: return map.cell(c.along, lo - k);
      }
    };
    map.set_wall(at(0), false);  // the entrance stays open
    std::vector<Cell> pocket;
    for (int k = 1; k <= depth; ++k) {
      map.set_wall(at(k), false);
      pocket.push_back(at(k));
    }
    pockets.push_back(std::move(pocket));
  }
  layout.parameters["pockets"] = static_cast<double>(pockets.size());
  layout.parameters["centre_clutter"] = clutter;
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

/// A generated scene's name, category, source and the common part of its generator record.
void label_scene(const GenerationParameters& p, int index, Scene& scene) {
  const std::string prefix = p.name_prefix.empty() ? family_name(p.family) : p.name_prefix;
  scene.task = fmt::format("{}-{:03d}", prefix, index);
  scene.paper_name = fmt::format("{}{} {:03d}", static_cast<char>(std::toupper(prefix[0])), prefix.substr(1), index);
  scene.category = scene.movable_obstacles.empty() ? "no-obstacle" : "with-obstacle";
  scene.source = fmt::format("{} --family {} --seed {} (scene {})", kGeneratorProgram,
                             family_name(p.family), p.seed, index);
  GeneratorRecord& record = scene.generator ? *scene.generator : scene.generator.emplace();
  record.program = kGeneratorProgram;
  record.version = kGeneratorVersion;
  record.family = family_name(p.family);
  record.seed = p.seed;
  record.index = index;
}

/// The scene of a certified puzzle with its name, category, source and generator record.
GeneratedScene make_scene(const GenerationParameters& p, int index, const Layout& layout,
                          const CellPuzzle& puzzle, const CellSolution& relaxed,
                          const CellSolution& certified, int attempt) {
  const int k = static_cast<int>(puzzle.boxes.size());
  GeneratedScene made{scene_from_puzzle(puzzle, p.lattice), puzzle, certified, attempt, std::nullopt};
  Scene& scene = made.scene;
  scene.generator = GeneratorRecord{};
  label_scene(p, index, scene);
  GeneratorRecord& record = *scene.generator;
  record.parameters = layout.parameters;
  record.parameters["cells"] = p.lattice.cells;
  record.parameters["cell_size"] = p.lattice.cell_size;
  record.parameters["agent_radius"] = p.lattice.agent_radius;
  record.parameters["object_side"] = p.lattice.object_side;
  record.parameters["box_side"] = p.lattice.box_side;
  record.parameters["movables"] = k;
  record.parameters["min_goal_distance"] = p.min_goal_distance;
  record.parameters["goal_distance"] = puzzle.map.distances(puzzle.object)[static_cast<std::size_t>(puzzle.goal)];
  if (p.min_manipulations > 0) record.parameters["min_manipulations"] = p.min_manipulations;
  record.certificate["relaxed_manipulations"] = relaxed.manipulations;
  record.certificate["manipulations"] = certified.manipulations;
  record.certificate["object_moves"] = certified.object_moves;
  record.certificate["box_moves"] = certified.box_moves;
  record.certificate["states_expanded"] = certified.expanded;
  record.certificate["attempts"] = attempt;
  return made;
}

/// The cell of each goal object's wall-only route (a shortest one, ties to the lower direction)
/// from `object` to `goal`.
std::vector<Cell> wall_route(const CellMap& map, Cell object, Cell goal) {
  const std::vector<int> to_goal = map.distances(goal);
  std::vector<Cell> route{object};
  if (to_goal[static_cast<std::size_t>(object)] < 0) return route;
  for (Cell c = object; c != goal;) {
    for (int d = 0; d < 4; ++d) {
      const Cell n = map.step(c, d);
      if (n != kNoCell && to_goal[static_cast<std::size_t>(n)] == to_goal[static_cast<std::size_t>(c)] - 1) {
        c = n;
        break;
      }
    }
    route.push_back(c);
  }
  return route;
}

/// Whether the boxes are critical for the whole puzzle, proven cheaply: with them as walls some
/// goal object alone (every other body removed) cannot reach its goal. Removing bodies only frees
/// cells, so that proves the whole puzzle unsolvable with the boxes as walls; and each search is
/// over one object (small). A proof over the whole puzzle would have to exhaust its states, which
/// the budget rarely allows, so boxes critical only together are refused.
CellSolution::Status whole_with_boxes_as_walls(const CellPuzzle& puzzle, int budget) {
  CellPuzzle alone{puzzle.map, puzzle.agent, kNoCell, kNoCell, puzzle.boxes, {}};
  std::vector<std::pair<Cell, Cell>> all{{puzzle.object, puzzle.goal}};
  for (const auto& g : puzzle.more_goals) all.emplace_back(g.object, g.goal);
  for (const auto& [object, goal] : all) {
    alone.object = object, alone.goal = goal;
    if (solve_cell_puzzle(alone, BoxRule::AsWalls, budget).status == CellSolution::Status::Unsolvable)
      return CellSolution::Status::Unsolvable;
  }
  return CellSolution::Status::Solved;
}

/// The boxes of a candidate and its certificate: up to p.box_placements placements of `k` boxes
/// on the cells `route` passes (place_boxes), the first kept whose boxes are critical (unsolvable
/// as walls) and that is solvable with them movable, within the budget; then the difficulty
/// floor. `whole`: the whole puzzle (every goal object) is solved, else the first goal object
/// alone. With k = 0 the certificate is `relaxed`. Sets puzzle.boxes; std::nullopt (and the
/// reason counted) when refused.
std::optional<CellSolution> certify_boxes(const GenerationParameters& p, int k, const CellSolution& route,
                                          const CellSolution& relaxed, const std::vector<Cell>& doors,
                                          bool whole, CellPuzzle& puzzle, Draw& draw, Refusals& refusals) {
  std::optional<CellSolution> certified;
  if (k == 0) certified = relaxed;
  for (int placement = 0; !certified && placement < p.box_placements; ++placement) {
    const auto boxes = place_boxes(puzzle, route, doors, k, draw);
    if (!boxes) {
      refusals.add("the relaxed solution passes too few cells for the boxes");
      break;
    }
    puzzle.boxes = *boxes;
    const CellSolution::Status as_walls = whole ? whole_with_boxes_as_walls(puzzle, p.solver_budget)
                                                : solve_cell_puzzle(puzzle, BoxRule::AsWalls, p.solver_budget).status;
    if (as_walls != CellSolution::Status::Unsolvable) {
      refusals.add("boxes not critical (solvable with them as walls)");
      continue;
    }
    const CellSolution movable = whole ? solve_whole_puzzle(puzzle, BoxRule::Movable, p.solver_budget)
                                       : solve_cell_puzzle(puzzle, BoxRule::Movable, p.solver_budget);
    if (!movable.solved()) {
      refusals.add(movable.status == CellSolution::Status::Unsolvable ? "not solvable with the boxes movable"
                                                                       : "cell puzzle search budget exhausted");
      continue;
    }
    certified = movable;
  }
  if (certified && certified->manipulations < p.min_manipulations) {
    refusals.add("certificate below --min-manipulations");
    return std::nullopt;
  }
  return certified;
}

/// A scene of a tight family (bays, maze, pockets): goals leaning to dead ends (stacked in one
/// pocket for `pockets`), goal objects parked on each other's routes where a draw allows, boxes on
/// the relaxed solution's cells, and the whole puzzle certified: solvable with every goal object
/// and box movable together, unsolvable with the boxes as walls, at least p.min_manipulations.
std::optional<GeneratedScene> generate_tight_scene(const GenerationParameters& p, int index, std::string* why) {
  Draw draw = scene_draw(p.seed, index);
  const int k = movables_for(p, index);
  const int goal_count = goals_for(p, index);
  Refusals refusals;
  for (int attempt = 1; attempt <= p.attempts; ++attempt) {
    std::vector<std::vector<Cell>> pockets;
    Layout layout = p.family == Family::Bays   ? bays_layout(p, draw)
                    : p.family == Family::Maze ? maze_layout(p, draw)
                                               : pockets_layout(p, draw, pockets);
    const std::vector<Cell> component = largest_component(layout.map);
    if (static_cast<int>(component.size()) < k + 2 * goal_count + 1 + p.min_goal_distance) {
      refusals.add("too few connected free cells");
      continue;
    }
    const CellMap& map = layout.map;
    std::vector<Cell> dead_ends;
    for (const Cell c : component) {
      int open = 0;
      for (int d = 0; d < 4; ++d)
        if (const Cell n = map.step(c, d); n != kNoCell && !map.is_wall(n)) ++open;
      if (open == 1) dead_ends.push_back(c);
    }
    // Goals: a stack in one pocket first (pockets), then dead ends or any free cell.
    std::vector<Cell> goals;
    const auto free_of = [&](const std::vector<Cell>& cells, const std::vector<Cell>& taken) {
      std::vector<Cell> out;
      for (const Cell c : cells)
        if (!holds(taken, c)) out.push_back(c);
      return out;
    };
    const auto pick = [&](const std::vector<Cell>& cells) {
      return cells[static_cast<std::size_t>(draw.below(static_cast<int>(cells.size())))];
    };
    if (!pockets.empty()) {
      const int stack = goal_count == 1 ? 1 : std::min(goal_count, draw.between(p.pockets.stacked.min, p.pockets.stacked.max));
      std::vector<std::size_t> deep;
      for (std::size_t i = 0; i < pockets.size(); ++i)
        if (static_cast<int>(pockets[i].size()) >= stack && holds(component, pockets[i][0])) deep.push_back(i);
      if (!deep.empty()) {
        const std::vector<Cell>& pocket = pockets[deep[static_cast<std::size_t>(draw.below(static_cast<int>(deep.size())))]];
        for (int s = 0; s < stack; ++s) goals.push_back(pocket[pocket.size() - 1 - static_cast<std::size_t>(s)]);
      }
      // Further goals at other pockets' ends.
      std::vector<Cell> ends;
      for (const auto& pocket : pockets)
        if (holds(component, pocket.back()) && !holds(goals, pocket.back())) ends.push_back(pocket.back());
      draw.shuffle(ends);
      for (std::size_t e = 0; e < ends.size() && static_cast<int>(goals.size()) < goal_count; ++e)
        goals.push_back(ends[e]);
    }
    while (static_cast<int>(goals.size()) < goal_count) {
      const std::vector<Cell> ends = free_of(dead_ends, goals);
      const std::vector<Cell> any = free_of(component, goals);
      if (any.empty()) break;
      goals.push_back(!ends.empty() && draw.unit() < p.dead_end_goal_share ? pick(ends) : pick(any));
    }
    if (static_cast<int>(goals.size()) < goal_count) {
      refusals.add("no room for the goals");
      continue;
    }
    draw.shuffle(goals);  // which goal object has the deepest goal is drawn too
    // Goal objects and the agent: of p.parking_placements draws, the first where a goal object
    // sits on another's wall-only route (it must move first), else the last one that fits.
    std::optional<CellPuzzle> kept;
    int parked_kept = 0;
    for (int placement = 0; placement < p.parking_placements; ++placement) {
      std::vector<Cell> taken = goals, objects;
      for (int g = 0; g < goal_count; ++g) {
        const std::vector<int> from = map.distances(goals[static_cast<std::size_t>(g)]);
        std::vector<Cell> cells;
        for (const Cell c : component)
          if (!holds(taken, c) && from[static_cast<std::size_t>(c)] >= p.min_goal_distance) cells.push_back(c);
        if (cells.empty()) break;
        objects.push_back(pick(cells));
        taken.push_back(objects.back());
      }
      if (static_cast<int>(objects.size()) < goal_count) continue;
      const std::vector<Cell> starts = free_of(component, taken);
      if (starts.empty()) continue;
      CellPuzzle puzzle{map, pick(starts), objects[0], goals[0], {}, {}};
      for (int g = 1; g < goal_count; ++g)
        puzzle.more_goals.push_back({objects[static_cast<std::size_t>(g)], goals[static_cast<std::size_t>(g)]});
      int parked = 0;
      for (int i = 0; i < goal_count; ++i) {
        const std::vector<Cell> route = wall_route(map, objects[static_cast<std::size_t>(i)], goals[static_cast<std::size_t>(i)]);
        for (int j = 0; j < goal_count; ++j)
          if (i != j && holds(route, objects[static_cast<std::size_t>(j)])) ++parked;
      }
      kept = puzzle;
      parked_kept = parked;
      if (goal_count == 1 || parked > 0) break;
    }
    if (!kept) {
      refusals.add("no room for the goal objects");
      continue;
    }
    CellPuzzle puzzle = *kept;
    const CellSolution relaxed = solve_whole_puzzle(puzzle, BoxRule::Removed, p.solver_budget);
    if (!relaxed.solved()) {
      refusals.add(relaxed.status == CellSolution::Status::Unsolvable ? "not solvable even without boxes"
                                                                       : "cell puzzle search budget exhausted");
      continue;
    }
    // Boxes go on cells the relaxed solution passes, never on a goal object or a goal.
    CellSolution route_cells = relaxed;
    for (const auto& g : puzzle.more_goals) {
      route_cells.visited[static_cast<std::size_t>(g.object)] = 0;
      route_cells.visited[static_cast<std::size_t>(g.goal)] = 0;
    }
    const std::optional<CellSolution> certified =
        certify_boxes(p, k, route_cells, relaxed, {}, /*whole=*/true, puzzle, draw, refusals);
    if (!certified) continue;
    GeneratedScene made = make_scene(p, index, layout, puzzle, relaxed, *certified, attempt);
    GeneratorRecord& record = *made.scene.generator;
    record.certificate["whole_puzzle"] = 1;
    if (goal_count > 1) {
      record.parameters["goals"] = goal_count;
      record.certificate["parked_on_routes"] = parked_kept;
      // The placement order the certificate found: the goal objects (0 obj, i gobj<i+1>) in the
      // order they last reach their goals, as digits.
      double order = 0.0;
      for (const int i : certified->arrival_order) order = 10.0 * order + (i + 1);
      record.certificate["arrival_order"] = order;
    }
    return made;
  }
  if (why) *why = refusals.most_common();
  return std::nullopt;
}

}  // namespace

int movables_for(const GenerationParameters& p, int index) {
  return p.movables.min + index % (p.movables.max - p.movables.min + 1);
}

int goals_for(const GenerationParameters& p, int index) {
  const int span = p.movables.max - p.movables.min + 1;
  return p.goals.min + (index / span) % (p.goals.max - p.goals.min + 1);
}

namespace {

/// A scene of the clutter family, named and labelled.
std::optional<GeneratedScene> generate_clutter(const GenerationParameters& p, int index, std::string* why) {
  std::optional<ClutterScene> made = generate_clutter_scene(p, index, why);
  if (!made) return std::nullopt;
  GeneratedScene out{std::move(made->scene), CellPuzzle{CellMap(1, 1), kNoCell, kNoCell, kNoCell, {}, {}}, {},
                     made->attempts, std::nullopt};
  label_scene(p, index, out.scene);
  GeneratorRecord& record = *out.scene.generator;
  record.parameters["min_goal_distance"] = p.clutter.min_goal_distance;
  if (goals_for(p, index) > 1) record.parameters["goals"] = goals_for(p, index);
  made->witness.task = out.scene.task;
  made->witness.seed = p.seed;
  out.witness = std::move(made->witness);
  return out;
}

std::optional<GeneratedScene> generate_cell_scene(const GenerationParameters& p, int index, std::string* why) {
  Draw draw = scene_draw(p.seed, index);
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
    const std::optional<CellSolution> certified =
        certify_boxes(p, k, relaxed, relaxed, layout.doors, /*whole=*/false, puzzle, draw, refusals);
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

    GeneratedScene made = make_scene(p, index, layout, puzzle, relaxed, *certified, attempt);
    if (goal_count > 1) {
      made.scene.generator->parameters["goals"] = goal_count;
      made.scene.generator->certificate["precedences"] = precedences;
    }
    return made;
  }
  if (why) *why = refusals.most_common();
  return std::nullopt;
}

}  // namespace

std::optional<GeneratedScene> generate_scene(const GenerationParameters& p, int index, std::string* why) {
  std::optional<GeneratedScene> made = p.family == Family::Clutter ? generate_clutter(p, index, why)
                                       : tight_family(p.family)    ? generate_tight_scene(p, index, why)
                                                                   : generate_cell_scene(p, index, why);
  if (!made || p.rotate_degrees == 0.0) return made;
  const PlaneTransform turn{p.rotate_degrees, false, Vec2::Zero()};
  Scene turned = transform_scene(made->scene, turn);
  turned.task = made->scene.task;
  turned.source = made->scene.source + fmt::format(" --rotate {}", p.rotate_degrees);
  turned.generator->parameters["rotate_degrees"] = p.rotate_degrees;
  if (made->witness) {
    made->witness = transform_plan(made->scene, *made->witness, turn);
    if (!validate_plan(turned, *made->witness).valid) {
      if (why) *why = "the turned witness does not validate";
      return std::nullopt;
    }
  }
  made->scene = std::move(turned);
  return made;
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
  if (p.min_manipulations < 0 || p.min_manipulations > 1000) fail("--min-manipulations", "must be 0 to 1000");
  if (p.parking_placements < 1) fail("parking_placements", "must be at least 1");
  if (!(p.dead_end_goal_share >= 0.0 && p.dead_end_goal_share <= 1.0)) fail("dead_end_goal_share", "must be in [0, 1]");
  if (!std::isfinite(p.rotate_degrees) || std::abs(p.rotate_degrees) > 360.0)
    fail("--rotate", "must be a number of degrees within [-360, 360]");
  if (p.family == Family::Clutter) {
    const ClutterParameters& c = p.clutter;
    if (!(c.density.min >= 0.0 && c.density.max <= 0.4 && c.density.max >= c.density.min))
      fail("--clutter", "clutter: must be MIN-MAX within [0, 0.4] (share of the interior covered)");
    if (p.movables.max > 9) fail("--movables", "clutter: at most 9 (3 in a row in each of 3 gates)");
    if (p.goals.max > 2) fail("--goals", "clutter: 1 or 2 goal objects");
    return;
  }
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
  } else if (p.family == Family::Bays) {
    const Range<double>& w = p.bays.wall_share;
    if (w.min < 0.3 || w.max > 0.9 || w.max < w.min) fail("--wall-density", "bays: must be MIN-MAX within [0.3, 0.9]");
    if (p.bays.bay_depth.min < 1 || p.bays.bay_depth.max < p.bays.bay_depth.min) fail("bay_depth", "must be MIN-MAX with 1 <= MIN <= MAX");
    if (l.cells < 7) fail("--cells", "bays: at least 7 cells (two blocks of the hall)");
    free_share = 1.0 - w.max;
  } else if (p.family == Family::Maze) {
    if (p.maze.loops.min < 0 || p.maze.loops.max < p.maze.loops.min) fail("loops", "must be MIN-MAX with 0 <= MIN <= MAX");
    if (p.maze.halls.min < 0 || p.maze.halls.max < p.maze.halls.min) fail("halls", "must be MIN-MAX with 0 <= MIN <= MAX");
    free_share = 0.25;  // the maze's nodes alone
  } else if (p.family == Family::Pockets) {
    const PocketsParameters& k = p.pockets;
    if (k.pockets.min < 1 || k.pockets.max < k.pockets.min) fail("pockets", "must be MIN-MAX with 1 <= MIN <= MAX");
    if (k.pocket_depth.min < 1 || k.pocket_depth.max < k.pocket_depth.min || 2 * k.pocket_depth.max + 3 > l.cells)
      fail("pocket_depth", "must be MIN-MAX with 1 <= MIN <= MAX, two pockets and a centre of 3 cells fitting --cells");
    if (k.stacked.min < 1 || k.stacked.max < k.stacked.min) fail("stacked", "must be MIN-MAX with 1 <= MIN <= MAX");
    if (k.centre_clutter.min < 0.0 || k.centre_clutter.max > 0.5 || k.centre_clutter.max < k.centre_clutter.min)
      fail("--clutter", "pockets: must be MIN-MAX within [0, 0.5]");
    const double centre = l.cells - 2.0 * k.pocket_depth.max;
    free_share = centre * centre * (1.0 - k.centre_clutter.max) / cells;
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
