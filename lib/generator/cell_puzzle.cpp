#include "generator/cell_puzzle.hpp"

#include <algorithm>
#include <deque>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_set>

namespace segman::generator {
namespace {

/// A state's cells: [agent, goal objects in their order, boxes sorted]. The agent cell is the
/// exact one reached; the key replaces it by the smallest cell of its free region.
using Cells = std::vector<Cell>;

constexpr std::uint8_t kFree = 0, kWall = 1, kBody = 2;

int opposite(int d) { return (d + 2) % 4; }

class Search {
 public:
  /// goals[i] is goal object i's goal (state cell 1 + i).
  Search(const CellMap& map, std::vector<Cell> goals)
      : map_(map), goals_(std::move(goals)), objects_(goals_.size()),
        walls_(static_cast<std::size_t>(map.cell_count())), occ_(walls_.size()),
        mark_(walls_.size(), 0), neighbours_(4 * walls_.size()) {
    for (const Cell g : goals_) heuristics_.push_back(map.distances(g));
    for (Cell c = 0; c < map.cell_count(); ++c) {
      walls_[static_cast<std::size_t>(c)] = map.is_wall(c) ? kWall : kFree;
      for (int d = 0; d < 4; ++d) neighbours_[static_cast<std::size_t>(4 * c + d)] = map.step(c, d);
    }
  }

  CellSolution run(Cells start, int max_expansions) {
    CellSolution solution;
    if (at_goals(start)) {
      solution.status = CellSolution::Status::Solved;
      solution.object_route = {start[1]};
      solution.visited.assign(static_cast<std::size_t>(map_.cell_count()), 0);
      for (std::size_t i = 0; i < objects_; ++i) solution.arrival_order.push_back(static_cast<int>(i));
      return solution;
    }
    if (heuristic(start) < 0) return solution;  // walls alone block
    fill_occupancy(start);
    add(std::move(start), -1, 0);
    while (!open_.empty()) {
      const int index = std::get<2>(open_.top());
      open_.pop();
      if (solution.expanded >= max_expansions) {
        solution.status = CellSolution::Status::BudgetExhausted;
        return solution;
      }
      ++solution.expanded;
      if (const int reached = expand(index); reached >= 0) {
        finish(reached, solution);
        return solution;
      }
    }
    return solution;  // every state reachable was expanded: unsolvable
  }

 private:
  struct Node {
    Cells cells;
    int parent;
    int cost;  ///< pushes and pulls from the start
  };

  /// Whether every goal object of `cells` is on its goal.
  bool at_goals(const Cells& cells) const {
    for (std::size_t i = 0; i < objects_; ++i)
      if (cells[1 + i] != goals_[i]) return false;
    return true;
  }
  /// The goal objects' wall-only distances to their goals, summed (each push or pull moves one
  /// body one cell, so it is admissible); -1 when walls alone separate one from its goal.
  int heuristic(const Cells& cells) const {
    int h = 0;
    for (std::size_t i = 0; i < objects_; ++i) {
      const int d = heuristics_[i][static_cast<std::size_t>(cells[1 + i])];
      if (d < 0) return -1;
      h += d;
    }
    return h;
  }

  Cell neighbour(Cell c, int d) const { return neighbours_[static_cast<std::size_t>(4 * c + d)]; }
  bool free_now(Cell c) const { return c != kNoCell && occ_[static_cast<std::size_t>(c)] == kFree; }

  /// occ_ := the occupancy of a state (walls, its bodies, free).
  void fill_occupancy(const Cells& cells) {
    occ_ = walls_;
    for (std::size_t i = 1; i < cells.size(); ++i) occ_[static_cast<std::size_t>(cells[i])] = kBody;
  }

  /// The agent's free region from `agent` in occ_ (BFS order) into region_; returns its smallest
  /// cell, the region's name in the state key.
  Cell flood(Cell agent) {
    ++stamp_;
    region_.clear();
    region_.push_back(agent);
    mark_[static_cast<std::size_t>(agent)] = stamp_;
    Cell smallest = agent;
    for (std::size_t i = 0; i < region_.size(); ++i)
      for (int d = 0; d < 4; ++d) {
        const Cell n = neighbour(region_[i], d);
        if (!free_now(n) || mark_[static_cast<std::size_t>(n)] == stamp_) continue;
        mark_[static_cast<std::size_t>(n)] = stamp_;
        region_.push_back(n);
        smallest = std::min(smallest, n);
      }
    return smallest;
  }

  /// Adds the state `cells` (occ_ must be its occupancy) unless it was seen.
  void add(Cells cells, int parent, int cost) {
    if (cells.size() > 2 + objects_) std::sort(cells.begin() + 1 + static_cast<std::ptrdiff_t>(objects_), cells.end());
    std::string key;
    key.reserve(2 * cells.size());
    const auto append = [&key](Cell c) {
      key.push_back(static_cast<char>(c & 0xff));
      key.push_back(static_cast<char>((c >> 8) & 0xff));
    };
    append(flood(cells[0]));
    for (std::size_t i = 1; i < cells.size(); ++i) append(cells[i]);
    if (!seen_.insert(std::move(key)).second) return;
    const int h = heuristic(cells);
    nodes_.push_back({std::move(cells), parent, cost});
    // Ties on f go to the deeper state: on the plateaus of box moves that finds a solution
    // sooner and keeps A*'s optimality.
    open_.push({cost + h, -cost, static_cast<int>(nodes_.size()) - 1});
  }

  /// Adds every successor of node `index`; returns the index of one with the object at the goal.
  int expand(int index) {
    const Cells cells = nodes_[static_cast<std::size_t>(index)].cells;
    const int cost = nodes_[static_cast<std::size_t>(index)].cost;
    fill_occupancy(cells);
    flood(cells[0]);
    const std::vector<Cell> reachable = region_;
    const auto body_at = [&](Cell c) {
      for (std::size_t i = 1; i < cells.size(); ++i)
        if (cells[i] == c) return static_cast<int>(i);
      return -1;
    };
    for (const Cell r : reachable) {
      for (int d = 0; d < 4; ++d) {
        const Cell n = neighbour(r, d);
        if (n == kNoCell || occ_[static_cast<std::size_t>(n)] == kWall) continue;
        int moved = -1;
        Cell from = kNoCell, to = kNoCell;
        if (occ_[static_cast<std::size_t>(n)] == kBody) {  // push
          const Cell beyond = neighbour(n, d);
          if (!free_now(beyond)) continue;
          moved = body_at(n), from = n, to = beyond;
        } else {  // step away: a pull when a body is behind
          const Cell behind = neighbour(r, opposite(d));
          if (behind == kNoCell || occ_[static_cast<std::size_t>(behind)] != kBody) continue;
          moved = body_at(behind), from = behind, to = r;
        }
        Cells next = cells;
        next[static_cast<std::size_t>(moved)] = to;
        next[0] = n;
        occ_[static_cast<std::size_t>(from)] = kFree;
        occ_[static_cast<std::size_t>(to)] = kBody;
        const std::size_t before = nodes_.size();
        add(std::move(next), index, cost + 1);
        occ_[static_cast<std::size_t>(to)] = kFree;
        occ_[static_cast<std::size_t>(from)] = kBody;
        if (nodes_.size() > before && at_goals(nodes_.back().cells))
          return static_cast<int>(nodes_.size()) - 1;
      }
    }
    return -1;
  }

  /// The solution ending at node `last`: counts, the object's route and the cells passed.
  void finish(int last, CellSolution& solution) const {
    solution.status = CellSolution::Status::Solved;
    std::vector<int> chain;
    for (int i = last; i >= 0; i = nodes_[static_cast<std::size_t>(i)].parent) chain.push_back(i);
    std::reverse(chain.begin(), chain.end());
    solution.visited.assign(static_cast<std::size_t>(map_.cell_count()), 0);
    solution.manipulations = static_cast<int>(chain.size()) - 1;
    solution.object_route.push_back(nodes_[static_cast<std::size_t>(chain[0])].cells[1]);
    std::vector<int> last_arrival(objects_, 0);  // the step after which object i stays on its goal
    for (std::size_t s = 1; s < chain.size(); ++s) {
      const Cells& before = nodes_[static_cast<std::size_t>(chain[s - 1])].cells;
      const Cells& after = nodes_[static_cast<std::size_t>(chain[s])].cells;
      // The agent walks from its cell to where the push or pull starts, then makes it.
      mark_walk(before, after, solution.visited);
      if (after[1] != before[1]) solution.object_route.push_back(after[1]);
      for (std::size_t i = 0; i < objects_; ++i)
        if (after[1 + i] != before[1 + i]) {
          ++solution.object_moves;
          last_arrival[i] = static_cast<int>(s);
        }
      for (std::size_t i = 1; i < after.size(); ++i) solution.visited[static_cast<std::size_t>(after[i])] = 1;
    }
    for (const Cell c : solution.object_route) solution.visited[static_cast<std::size_t>(c)] = 1;
    for (std::size_t i = 0; i < objects_; ++i) solution.arrival_order.push_back(static_cast<int>(i));
    std::stable_sort(solution.arrival_order.begin(), solution.arrival_order.end(),
                     [&](int a, int b) { return last_arrival[static_cast<std::size_t>(a)] < last_arrival[static_cast<std::size_t>(b)]; });
    solution.box_moves = solution.manipulations - solution.object_moves;
  }

  /// Marks the agent's walk of one move: a shortest path in the `before` state from its cell to
  /// the free neighbour of its end cell it stepped from, and the end cell.
  void mark_walk(const Cells& before, const Cells& after, std::vector<std::uint8_t>& visited) const {
    std::vector<std::uint8_t> occ = walls_;
    for (std::size_t i = 1; i < before.size(); ++i) occ[static_cast<std::size_t>(before[i])] = kBody;
    std::vector<std::uint8_t> blocked(occ.size(), 0);
    for (std::size_t c = 0; c < occ.size(); ++c) blocked[c] = occ[c] == kBody;
    const std::vector<int> dist = map_.distances(before[0], blocked);
    // The start of the move is a region cell next to the agent's end cell.
    Cell start = kNoCell;
    for (int d = 0; d < 4 && start == kNoCell; ++d) {
      const Cell n = map_.step(after[0], d);
      if (n != kNoCell && dist[static_cast<std::size_t>(n)] >= 0 && occ[static_cast<std::size_t>(n)] == kFree)
        start = n;
    }
    visited[static_cast<std::size_t>(after[0])] = 1;
    if (start == kNoCell) return;
    for (Cell c = start; dist[static_cast<std::size_t>(c)] > 0;) {  // walk back down the distances
      visited[static_cast<std::size_t>(c)] = 1;
      for (int d = 0; d < 4; ++d) {
        const Cell n = map_.step(c, d);
        if (n != kNoCell && dist[static_cast<std::size_t>(n)] == dist[static_cast<std::size_t>(c)] - 1) {
          c = n;
          break;
        }
      }
    }
    visited[static_cast<std::size_t>(before[0])] = 1;
  }

  const CellMap& map_;
  std::vector<Cell> goals_;                  ///< goal object i's goal
  std::size_t objects_;                      ///< goal objects, state cells 1 .. objects_
  std::vector<std::vector<int>> heuristics_; ///< per goal object: wall-only distances to its goal
  std::vector<std::uint8_t> walls_, occ_;    ///< the lattice's walls; a state's occupancy
  std::vector<int> mark_;                    ///< flood-fill marks, == stamp_ when visited
  int stamp_ = 0;
  std::vector<Cell> region_;                 ///< the last flood's cells
  std::vector<Cell> neighbours_;             ///< 4 per cell, kNoCell outside
  std::vector<Node> nodes_;
  std::unordered_set<std::string> seen_;
  using Entry = std::tuple<int, int, int>;   ///< f, -cost, node index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open_;
};

}  // namespace

CellPuzzle cell_puzzle_from_rows(const std::vector<std::string>& rows) {
  if (rows.empty() || rows[0].empty()) throw std::invalid_argument("cell puzzle: no rows");
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  CellPuzzle p{CellMap(w, h), kNoCell, kNoCell, kNoCell, {}, {}};
  const auto once = [](Cell& slot, Cell c, char what) {
    if (slot != kNoCell) throw std::invalid_argument(std::string("cell puzzle: two '") + what + "'");
    slot = c;
  };
  for (int r = 0; r < h; ++r) {
    const std::string& row = rows[static_cast<std::size_t>(r)];
    if (static_cast<int>(row.size()) != w) throw std::invalid_argument("cell puzzle: ragged rows");
    for (int x = 0; x < w; ++x) {
      const Cell c = p.map.cell(x, h - 1 - r);
      switch (row[static_cast<std::size_t>(x)]) {
        case '#': p.map.set_wall(c, true); break;
        case '.': break;
        case 'A': once(p.agent, c, 'A'); break;
        case 'O': once(p.object, c, 'O'); break;
        case 'G': once(p.goal, c, 'G'); break;
        case 'B': p.boxes.push_back(c); break;
        default: throw std::invalid_argument("cell puzzle: unknown character in a row");
      }
    }
  }
  if (p.agent == kNoCell || p.object == kNoCell || p.goal == kNoCell)
    throw std::invalid_argument("cell puzzle: needs one A, one O and one G");
  return p;
}

CellSolution solve_cell_puzzle(const CellPuzzle& puzzle, BoxRule rule, int max_expansions) {
  CellMap map = puzzle.map;
  Cells start{puzzle.agent, puzzle.object};
  for (const Cell b : puzzle.boxes) {
    if (rule == BoxRule::AsWalls) map.set_wall(b, true);
    if (rule == BoxRule::Movable) start.push_back(b);
  }
  return Search(map, {puzzle.goal}).run(std::move(start), max_expansions);
}

CellSolution solve_whole_puzzle(const CellPuzzle& puzzle, BoxRule rule, int max_expansions) {
  CellMap map = puzzle.map;
  Cells start{puzzle.agent, puzzle.object};
  std::vector<Cell> goals{puzzle.goal};
  for (const CellPuzzle::ObjectGoalCells& g : puzzle.more_goals) {
    start.push_back(g.object);
    goals.push_back(g.goal);
  }
  for (const Cell b : puzzle.boxes) {
    if (rule == BoxRule::AsWalls) map.set_wall(b, true);
    if (rule == BoxRule::Movable) start.push_back(b);
  }
  return Search(map, std::move(goals)).run(std::move(start), max_expansions);
}

}  // namespace segman::generator
