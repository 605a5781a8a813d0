#include "planner/phase1/adaptive_subgoal_selection.hpp"

#include <algorithm>

namespace segman {

SubgoalSelection select_subgoals_adaptively(int path_size, int theta,
                                            const std::function<bool(int, int)>& try_subgoal,
                                            const std::function<bool()>& should_stop) {
  SubgoalSelection out;
  const int step_max = path_size - 1;  // line 1
  if (step_max <= 0) {                 // already at the goal: nothing to place
    out.reached_goal = true;
    return out;
  }
  int step = step_max;
  int p = step_max;
  int p_prev = 0;
  int beta = 0;
  while (p_prev != step_max) {  // line 2: o_goal not at g
    if (should_stop()) {
      out.stopped = true;
      return out;
    }
    out.tried.push_back(p);             // line 3
    if (try_subgoal(p_prev, p)) {       // lines 5-6
      ++beta;                           // line 7
      p_prev = p;                       // line 8
      out.reached.push_back(p);
      if (beta >= theta) step = std::min(step * 2, step_max);  // lines 9-10
      p = std::min(p + step, step_max);                       // line 12
    } else {
      beta = 0;                          // line 15
      if (step == 1) return out;         // lines 16-17
      step = std::max(1, step / 2);      // line 19
      p = std::min(p_prev + step, step_max);  // line 20
    }
  }
  out.reached_goal = true;
  return out;
}

SubgoalSelection select_every_subgoal(int path_size,
                                      const std::function<bool(int, int)>& try_subgoal,
                                      const std::function<bool()>& should_stop) {
  SubgoalSelection out;
  for (int p = 1; p < path_size; ++p) {
    if (should_stop()) {
      out.stopped = true;
      return out;
    }
    out.tried.push_back(p);
    if (!try_subgoal(p - 1, p)) return out;
    out.reached.push_back(p);
  }
  out.reached_goal = true;
  return out;
}

}  // namespace segman
