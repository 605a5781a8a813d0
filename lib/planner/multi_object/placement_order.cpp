#include "planner/multi_object/placement_order.hpp"

#include <algorithm>
#include <limits>
#include <optional>

namespace segman {

namespace {

/// The edges (indices into `edges`) of a cycle of the graph, or nothing when it has none.
std::optional<std::vector<std::size_t>> find_cycle(int objects, const std::vector<Precedence>& edges) {
  enum class Mark { New, Open, Done };
  std::vector<Mark> mark(static_cast<std::size_t>(objects), Mark::New);
  std::vector<std::size_t> path;  // edges from the search's root to the current node
  std::optional<std::vector<std::size_t>> cycle;
  const auto visit = [&](auto&& self, int node) -> void {
    mark[node] = Mark::Open;
    for (std::size_t e = 0; e < edges.size() && !cycle; ++e) {
      if (edges[e].before != node) continue;
      const int next = edges[e].after;
      if (mark[next] == Mark::Open) {
        // The cycle: the path's edges from where it left `next`, and e.
        std::vector<std::size_t> found{e};
        for (std::size_t k = path.size(); k-- > 0;) {
          found.push_back(path[k]);
          if (edges[path[k]].before == next) break;
        }
        cycle = found;
      } else if (mark[next] == Mark::New) {
        path.push_back(e);
        self(self, next);
        path.pop_back();
      }
    }
    mark[node] = Mark::Done;
  };
  for (int node = 0; node < objects && !cycle; ++node)
    if (mark[node] == Mark::New) visit(visit, node);
  return cycle;
}

}  // namespace

std::vector<Precedence> break_cycles(int objects, std::vector<Precedence> edges,
                                     std::vector<Precedence>* dropped) {
  // Self-loops and duplicates say nothing.
  std::vector<Precedence> unique;
  for (const Precedence& e : edges)
    if (e.before != e.after &&
        std::none_of(unique.begin(), unique.end(), [&](const Precedence& u) {
          return u.before == e.before && u.after == e.after;
        }))
      unique.push_back(e);
  edges = std::move(unique);
  while (const auto cycle = find_cycle(objects, edges)) {
    // Least worth keeping: ObjectOnRoute first, then the one listed last.
    std::size_t drop = cycle->front();
    for (const std::size_t e : *cycle) {
      const bool weaker = edges[e].why == Precedence::Why::ObjectOnRoute &&
                          edges[drop].why == Precedence::Why::GoalOnRoute;
      const bool same = edges[e].why == edges[drop].why;
      if (weaker || (same && e > drop)) drop = e;
    }
    if (dropped) dropped->push_back(edges[drop]);
    edges.erase(edges.begin() + static_cast<std::ptrdiff_t>(drop));
  }
  return edges;
}

bool respects(int objects, const std::vector<Precedence>& precedences, const std::vector<int>& order) {
  if (static_cast<int>(order.size()) != objects) return false;
  std::vector<int> position(static_cast<std::size_t>(objects), -1);
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (order[k] < 0 || order[k] >= objects || position[order[k]] >= 0) return false;
    position[order[k]] = static_cast<int>(k);
  }
  return std::all_of(precedences.begin(), precedences.end(), [&](const Precedence& p) {
    return position[p.before] < position[p.after];
  });
}

double order_travel(const PlacementProblem& problem, const std::vector<int>& order) {
  double travel = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int i = order[k];
    travel += (k == 0 ? problem.reach_from_start[i] : problem.reach_after[order[k - 1]][i]) +
              problem.carry[i];
  }
  return travel;
}

std::optional<EnumeratedBest> best_order_by_enumeration(const PlacementProblem& problem,
                                                        const std::vector<Precedence>& precedences) {
  if (problem.objects > 9) return std::nullopt;
  std::vector<int> order(static_cast<std::size_t>(problem.objects));
  for (int i = 0; i < problem.objects; ++i) order[i] = i;
  std::optional<EnumeratedBest> best;
  do {
    if (!respects(problem.objects, precedences, order)) continue;
    const double travel = order_travel(problem, order);
    if (!best) best = EnumeratedBest{travel, 0};
    best->travel = std::min(best->travel, travel);
    ++best->orders;
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

PlacementOrder choose_order(const PlacementProblem& problem) {
  const int n = problem.objects;
  PlacementOrder result;
  result.kept = break_cycles(n, problem.precedences, &result.dropped);
  if (n == 0) return result;
  // Objects that must be placed before object i, as a bit mask.
  std::vector<unsigned> required(static_cast<std::size_t>(n), 0u);
  for (const Precedence& p : result.kept) required[p.after] |= 1u << p.before;

  if (n > kExactPlacementLimit) {
    // Greedy: the available object nearest to where the agent is.
    unsigned placed = 0;
    int last = -1;
    while (static_cast<int>(result.order.size()) < n) {
      int best = -1;
      double best_cost = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i) {
        if ((placed >> i & 1u) || (required[i] & ~placed)) continue;
        const double cost =
            (last < 0 ? problem.reach_from_start[i] : problem.reach_after[last][i]) + problem.carry[i];
        if (cost < best_cost) best = i, best_cost = cost;
      }
      result.order.push_back(best);  // the kept graph is acyclic: some object is available
      placed |= 1u << best;
      last = best;
    }
    result.travel = order_travel(problem, result.order);
    result.exact = false;
    return result;
  }

  // cost[mask][last]: least travel placing exactly `mask`, `last` placed last (Held-Karp with
  // precedences: an object may join a mask only when the mask holds all it requires).
  const std::size_t masks = std::size_t{1} << n;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(masks * static_cast<std::size_t>(n), inf);
  std::vector<int> parent(masks * static_cast<std::size_t>(n), -1);
  const auto at = [n](std::size_t mask, int last) { return mask * static_cast<std::size_t>(n) + last; };
  for (int i = 0; i < n; ++i)
    if (required[i] == 0) cost[at(1u << i, i)] = problem.reach_from_start[i] + problem.carry[i];
  for (std::size_t mask = 1; mask < masks; ++mask)
    for (int last = 0; last < n; ++last) {
      const double here = cost[at(mask, last)];
      if (here == inf) continue;
      for (int next = 0; next < n; ++next) {
        if ((mask >> next & 1u) || (required[next] & ~mask)) continue;
        const std::size_t grown = mask | (std::size_t{1} << next);
        const double c = here + problem.reach_after[last][next] + problem.carry[next];
        if (c < cost[at(grown, next)]) {
          cost[at(grown, next)] = c;
          parent[at(grown, next)] = last;
        }
      }
    }
  int last = 0;
  for (int i = 1; i < n; ++i)
    if (cost[at(masks - 1, i)] < cost[at(masks - 1, last)]) last = i;
  for (std::size_t mask = masks - 1; last >= 0;) {
    result.order.push_back(last);
    const int previous = parent[at(mask, last)];
    mask &= ~(std::size_t{1} << last);
    last = previous;
  }
  std::reverse(result.order.begin(), result.order.end());
  result.travel = order_travel(problem, result.order);
  return result;
}

}  // namespace segman
