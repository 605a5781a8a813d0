#include "generator/cell_puzzle.hpp"

#include <algorithm>
#include <deque>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>

namespace segman::generator {
namespace {

/// A state's cells: [agent, goal objects in their order, boxes sorted]. The agent cell is the
/// exact one reached; the key replaces it by the smallest cell of its free region.
using Cells = std::vector<Cell>;

constexpr std::uint8_t kFree = 0, kWall = 1, kBody = 2;

int opposite(int d) { return (d + 2) % 4; }

/// The search's lower bound on the pushes and pulls still needed.
enum class Bound {
  /// The goal objects' wall-only distances to their goals, summed.
  WallDistance,
  /// Each goal object's fewest moves alone (every other body removed), from its cell and the
  /// side of it the agent is on, summed: a table per goal (push_distances).
  PushDistance,
};

class Search {
 public:
  /// goals[i] is goal object i's goal (state cell 1 + i).
  Search(const CellMap& map, std::vector<Cell> goals, Bound bound)
      : map_(map), goals_(std::move(goals)), objects_(goals_.size()), bound_(bound),
        cells_(static_cast<std::size_t>(map.cell_count())), walls_(cells_), occ_(cells_),
        mark_(cells_, 0), neighbours_(4 * cells_) {
    for (Cell c = 0; c < map.cell_count(); ++c) {
      walls_[static_cast<std::size_t>(c)] = map.is_wall(c) ? kWall : kFree;
      for (int d = 0; d < 4; ++d) neighbours_[static_cast<std::size_t>(4 * c + d)] = map.step(c, d);
    }
    if (bound_ == Bound::WallDistance) {
      for (const Cell g : goals_) heuristics_.push_back(map.distances(g));
    } else {
      sides();
      for (const Cell g : goals_) heuristics_.push_back(push_distances(g));
    }
  }

  CellSolution run(Cells start, int max_expansions) {
    CellSolution solution;
    stride_ = start.size();
    if (at_goals(start.data())) {
      solution.status = CellSolution::Status::Solved;
      solution.object_route = {start[1]};
      solution.visited.assign(cells_, 0);
      for (std::size_t i = 0; i < objects_; ++i) solution.arrival_order.push_back(static_cast<int>(i));
      return solution;
    }
    if (heuristic(start.data()) < 0) return solution;  // the bound alone proves it unsolvable
    fill_occupancy(start.data());
    pool_.insert(pool_.end(), start.begin(), start.end());
    add(-1, 0);
    while (!open_.empty()) {
      const auto [f, minus_cost, index] = open_.top();
      open_.pop();
      if (-minus_cost != costs_[static_cast<std::size_t>(index)]) continue;  // reached cheaper since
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
  const Cell* cells_of(int node) const { return pool_.data() + static_cast<std::size_t>(node) * stride_; }

  /// Whether every goal object of `cells` is on its goal.
  bool at_goals(const Cell* cells) const {
    for (std::size_t i = 0; i < objects_; ++i)
      if (cells[1 + i] != goals_[i]) return false;
    return true;
  }
  /// The lower bound (Bound) of the state `cells`; -1 when it proves the goals unreachable.
  /// Each push or pull moves one body one cell, so a sum of per-object bounds is admissible; and
  /// a move changes one object's term by at most one (the others' cells and, for PushDistance,
  /// the agent's side of them stay), so it is consistent and A* keeps the fewest moves.
  int heuristic(const Cell* cells) const {
    int h = 0;
    for (std::size_t i = 0; i < objects_; ++i) {
      const Cell c = cells[1 + i];
      int d = 0;
      if (bound_ == Bound::WallDistance) {
        d = heuristics_[i][static_cast<std::size_t>(c)];
      } else if (c != goals_[i]) {
        const int s = side_[static_cast<std::size_t>(c) * cells_ + static_cast<std::size_t>(cells[0])];
        d = s < 0 ? -1 : heuristics_[i][static_cast<std::size_t>(4 * c + s)];
      }
      if (d < 0) return -1;
      h += d;
    }
    return h;
  }

  Cell neighbour(Cell c, int d) const { return neighbours_[static_cast<std::size_t>(4 * c + d)]; }
  bool free_now(Cell c) const { return c != kNoCell && occ_[static_cast<std::size_t>(c)] == kFree; }
  bool open_cell(Cell c) const { return c != kNoCell && walls_[static_cast<std::size_t>(c)] == kFree; }

  /// side_[c * cells + a]: with walls and a body on free cell c only, the side of c the agent at
  /// free cell a is on, named by the first direction from c into a's component; -1 when that
  /// component does not touch c (or a == c, or either is a wall).
  void sides() {
    side_.assign(cells_ * cells_, -1);
    std::vector<Cell> queue;
    for (Cell c = 0; c < map_.cell_count(); ++c) {
      if (!open_cell(c)) continue;
      std::int8_t* row = side_.data() + static_cast<std::size_t>(c) * cells_;
      for (int d = 0; d < 4; ++d) {
        const Cell n = neighbour(c, d);
        if (!open_cell(n) || row[n] >= 0) continue;
        queue.assign(1, n);
        row[n] = static_cast<std::int8_t>(d);
        for (std::size_t q = 0; q < queue.size(); ++q)
          for (int e = 0; e < 4; ++e) {
            const Cell m = neighbour(queue[q], e);
            if (!open_cell(m) || m == c || row[m] >= 0) continue;
            row[m] = static_cast<std::int8_t>(d);
            queue.push_back(m);
          }
      }
    }
  }

  /// The fewest moves of one object alone (walls only) from (cell c, agent side s) to `goal`, at
  /// [4 * c + s]; -1 where it cannot get there. Every move is reversible (a push undone by a pull
  /// and back), so a breadth-first search out from the goal gives the distances to it.
  std::vector<int> push_distances(Cell goal) const {
    std::vector<int> dist(4 * cells_, -1);
    std::vector<int> queue;
    const auto side = [&](Cell c, Cell a) { return side_[static_cast<std::size_t>(c) * cells_ + static_cast<std::size_t>(a)]; };
    for (int d = 0; d < 4; ++d)
      if (const Cell n = neighbour(goal, d); open_cell(n) && side(goal, n) == d) {
        dist[static_cast<std::size_t>(4 * goal + d)] = 0;
        queue.push_back(4 * goal + d);
      }
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const Cell c = queue[q] / 4;
      const int s = queue[q] % 4;
      const int next_cost = dist[static_cast<std::size_t>(queue[q])] + 1;
      const auto reach = [&](Cell to, Cell agent) {
        const int t = 4 * to + side(to, agent);
        if (dist[static_cast<std::size_t>(t)] >= 0) return;
        dist[static_cast<std::size_t>(t)] = next_cost;
        queue.push_back(t);
      };
      for (int d = 0; d < 4; ++d) {
        const Cell ahead = neighbour(c, d);
        if (!open_cell(ahead)) continue;
        if (const Cell back = neighbour(c, opposite(d)); open_cell(back) && side(c, back) == s)
          reach(ahead, c);  // push: the agent steps from back into c
        if (const Cell beyond = neighbour(ahead, d); open_cell(beyond) && side(c, ahead) == s)
          reach(ahead, beyond);  // pull: the agent steps from ahead to beyond
      }
    }
    return dist;
  }

  /// occ_ := the occupancy of a state (walls, its bodies, free).
  void fill_occupancy(const Cell* cells) {
    occ_ = walls_;
    for (std::size_t i = 1; i < stride_; ++i) occ_[static_cast<std::size_t>(cells[i])] = kBody;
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

  /// A hash of the key of the state `cells` whose region is named `name`.
  std::uint64_t key_hash(Cell name, const Cell* cells) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ static_cast<std::uint64_t>(name);
    for (std::size_t i = 1; i < stride_; ++i) {
      h ^= static_cast<std::uint64_t>(cells[i]) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    }
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    return h;
  }
  bool same_key(int node, Cell name, const Cell* cells) const {
    if (names_[static_cast<std::size_t>(node)] != name) return false;
    const Cell* other = cells_of(node);
    for (std::size_t i = 1; i < stride_; ++i)
      if (other[i] != cells[i]) return false;
    return true;
  }
  void grow_table() {
    std::vector<int> old = std::move(table_);
    table_.assign(old.empty() ? 1024 : 2 * old.size(), -1);
    for (const int node : old)
      if (node >= 0) place(node, key_hash(names_[static_cast<std::size_t>(node)], cells_of(node)));
  }
  void place(int node, std::uint64_t hash) {
    const std::size_t mask = table_.size() - 1;
    for (std::size_t slot = hash & mask;; slot = (slot + 1) & mask)
      if (table_[slot] < 0) {
        table_[slot] = node;
        return;
      }
  }

  /// Adds the state at the pool's end (occ_ must be its occupancy) unless it was seen or the
  /// bound proves it a dead end; the pool's end is dropped then. Returns whether it was added.
  bool add(int parent, int cost) {
    const std::size_t at = pool_.size() - stride_;
    Cell* cells = pool_.data() + at;
    if (stride_ > 2 + objects_) std::sort(cells + 1 + objects_, cells + stride_);
    const int h = heuristic(cells);
    if (h < 0) {
      pool_.resize(at);
      return false;
    }
    const Cell name = flood(cells[0]);
    const std::uint64_t hash = key_hash(name, cells);
    if (2 * (parents_.size() + 1) > table_.size()) grow_table();
    const std::size_t mask = table_.size() - 1;
    std::size_t slot = hash & mask;
    for (; table_[slot] >= 0; slot = (slot + 1) & mask)
      if (same_key(table_[slot], name, cells)) {
        // Seen. The exact search (PushDistance) takes a cheaper way to it and opens it again,
        // so that a state's cost is its fewest moves when it is expanded; WallDistance keeps
        // the first way found, as the single-object certificate always has (its suites are
        // made again exactly; its count is then an upper bound on the fewest, see the header).
        const int seen = table_[slot];
        if (bound_ == Bound::PushDistance && cost < costs_[static_cast<std::size_t>(seen)]) {
          costs_[static_cast<std::size_t>(seen)] = cost;
          parents_[static_cast<std::size_t>(seen)] = parent;
          std::copy(cells, cells + stride_, pool_.data() + static_cast<std::size_t>(seen) * stride_);
          open_.push({cost + h, -cost, seen});
        }
        pool_.resize(at);
        return false;
      }
    const int node = static_cast<int>(parents_.size());
    table_[slot] = node;
    parents_.push_back(parent);
    costs_.push_back(cost);
    names_.push_back(name);
    // Ties on f go to the deeper state: on the plateaus of box moves that finds a solution
    // sooner and keeps A*'s optimality.
    open_.push({cost + h, -cost, node});
    return true;
  }

  /// Adds every successor of node `index`; returns the index of one with the objects at the goals.
  int expand(int index) {
    const Cells cells(cells_of(index), cells_of(index) + stride_);
    const int cost = costs_[static_cast<std::size_t>(index)];
    fill_occupancy(cells.data());
    flood(cells[0]);
    reachable_ = region_;
    const auto body_at = [&](Cell c) {
      for (std::size_t i = 1; i < cells.size(); ++i)
        if (cells[i] == c) return static_cast<int>(i);
      return -1;
    };
    for (const Cell r : reachable_) {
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
        const std::size_t at = pool_.size();
        pool_.insert(pool_.end(), cells.begin(), cells.end());
        pool_[at + static_cast<std::size_t>(moved)] = to;
        pool_[at] = n;
        occ_[static_cast<std::size_t>(from)] = kFree;
        occ_[static_cast<std::size_t>(to)] = kBody;
        const bool added = add(index, cost + 1);
        occ_[static_cast<std::size_t>(to)] = kFree;
        occ_[static_cast<std::size_t>(from)] = kBody;
        if (added && at_goals(cells_of(static_cast<int>(parents_.size()) - 1)))
          return static_cast<int>(parents_.size()) - 1;
      }
    }
    return -1;
  }

  /// The solution ending at node `last`: counts, the object's route and the cells passed.
  void finish(int last, CellSolution& solution) const {
    solution.status = CellSolution::Status::Solved;
    std::vector<int> chain;
    for (int i = last; i >= 0; i = parents_[static_cast<std::size_t>(i)]) chain.push_back(i);
    std::reverse(chain.begin(), chain.end());
    solution.visited.assign(cells_, 0);
    solution.manipulations = static_cast<int>(chain.size()) - 1;
    solution.object_route.push_back(cells_of(chain[0])[1]);
    std::vector<int> last_arrival(objects_, 0);  // the step after which object i stays on its goal
    for (std::size_t s = 1; s < chain.size(); ++s) {
      const Cells before(cells_of(chain[s - 1]), cells_of(chain[s - 1]) + stride_);
      const Cells after(cells_of(chain[s]), cells_of(chain[s]) + stride_);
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
  Bound bound_;
  std::size_t cells_;                        ///< the lattice's cells
  /// Per goal object: wall-only distances to its goal by cell (WallDistance), or its fewest moves
  /// alone by [4 * cell + agent side] (PushDistance).
  std::vector<std::vector<int>> heuristics_;
  std::vector<std::int8_t> side_;            ///< PushDistance: see sides()
  std::vector<std::uint8_t> walls_, occ_;    ///< the lattice's walls; a state's occupancy
  std::vector<int> mark_;                    ///< flood-fill marks, == stamp_ when visited
  int stamp_ = 0;
  std::vector<Cell> region_, reachable_;     ///< the last flood's cells; the expanded state's region
  std::vector<Cell> neighbours_;             ///< 4 per cell, kNoCell outside
  // The states found: node i's cells at pool_[i * stride_ ...], its parent, pushes and pulls
  // from the start, and its key's region name; table_ is an open-addressing set of node indices
  // by key (region name, bodies' cells).
  std::size_t stride_ = 0;
  std::vector<Cell> pool_;
  std::vector<int> parents_, costs_;
  std::vector<Cell> names_;
  std::vector<int> table_;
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
  return Search(map, {puzzle.goal}, Bound::WallDistance).run(std::move(start), max_expansions);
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
  return Search(map, std::move(goals), Bound::PushDistance).run(std::move(start), max_expansions);
}

}  // namespace segman::generator
