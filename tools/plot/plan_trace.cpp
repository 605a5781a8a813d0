#include "plot/plan_trace.hpp"

#include "scene/input_error.hpp"

#include <algorithm>

namespace segman::plot {

namespace {

int carried_index(const Scene& scene, const Segment& segment, std::size_t segment_index) {
  const int index = scene.body_index(segment.object);
  if (index < 0)
    throw InputError("plan", "segments[" + std::to_string(segment_index) + "].object",
                     "unknown body " + quote(segment.object) + " in task " + quote(scene.task));
  return index;
}

void append_path(std::vector<Vec2>& path, const std::vector<Vec2>& points) {
  for (const Vec2& p : points)
    if (path.empty() || path.back() != p) path.push_back(p);
}

}  // namespace

double agent_path_length(const Plan& plan) {
  double length = 0.0;
  for (const Segment& s : plan.segments)
    for (std::size_t i = 1; i < s.agent_path.size(); ++i)
      length += (s.agent_path[i] - s.agent_path[i - 1]).norm();
  return length;
}

PlanTrace trace_plan(const Scene& scene, const Plan& plan) {
  PlanTrace trace;
  trace.final_configuration = scene.initial_configuration();
  std::vector<int> goal_objects;
  for (const ObjectGoal& g : scene.object_goals()) goal_objects.push_back(scene.body_index(g.object));
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const Segment& segment = plan.segments[i];
    if (segment.agent_path.empty()) continue;
    append_path(trace.agent_path, segment.agent_path);
    trace.final_configuration.agent = segment.agent_path.back();
    if (segment.kind != Segment::Kind::Transfer) continue;
    const int body = carried_index(scene, segment, i);
    const bool goal_object =
        std::find(goal_objects.begin(), goal_objects.end(), body) != goal_objects.end();
    BodyMove move{body, goal_object, segment.agent_path.front() + segment.offset,
                  segment.agent_path.back() + segment.offset};
    trace.final_configuration.bodies[body] = move.to;
    trace.moves.push_back(move);
  }
  return trace;
}

PlanInstant plan_instant(const Scene& scene, const Plan& plan, double fraction) {
  PlanInstant instant;
  instant.configuration = scene.initial_configuration();
  double remaining = std::clamp(fraction, 0.0, 1.0) * agent_path_length(plan);
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const Segment& segment = plan.segments[i];
    if (segment.agent_path.empty()) continue;
    const bool transfer = segment.kind == Segment::Kind::Transfer;
    const int body = transfer ? carried_index(scene, segment, i) : -1;
    // Walk the segment's edges until the length left runs out.
    Vec2 agent = segment.agent_path.front();
    append_path(instant.travelled, {agent});
    bool stopped = false;
    for (std::size_t k = 1; k < segment.agent_path.size() && !stopped; ++k) {
      const Vec2 a = segment.agent_path[k - 1];
      const Vec2 b = segment.agent_path[k];
      const double edge = (b - a).norm();
      if (remaining < edge) {
        agent = a + (b - a) * (remaining / edge);
        stopped = true;
      } else {
        agent = b;
        remaining -= edge;
      }
      append_path(instant.travelled, {agent});
    }
    instant.configuration.agent = agent;
    if (transfer) instant.configuration.bodies[body] = agent + segment.offset;
    if (stopped) {
      instant.carried_body = body;
      break;
    }
  }
  return instant;
}

}  // namespace segman::plot
