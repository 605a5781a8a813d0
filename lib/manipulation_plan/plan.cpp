#include "manipulation_plan/plan.hpp"

#include "manipulation_plan/polyline.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <utility>

namespace segman {

Plan transform_plan(const Scene& scene, const Plan& plan, const PlaneTransform& t) {
  Plan out = plan;
  for (Segment& segment : out.segments) {
    segment.offset = transform_direction(scene, t, segment.offset);
    for (Vec2& p : segment.agent_path) p = transform_point(scene, t, p);
  }
  return out;
}

int Plan::pnp_count() const {
  return static_cast<int>(std::count_if(segments.begin(), segments.end(), [](const Segment& s) {
    return s.kind == Segment::Kind::Transfer;
  }));
}

void Plan::append(Segment segment) {
  const bool both_transits = !segments.empty() && segment.kind == Segment::Kind::Transit &&
                             segments.back().kind == Segment::Kind::Transit;
  if (!both_transits) {
    segments.push_back(std::move(segment));
    return;
  }
  // Two transits in a row are one agent motion: join the polylines, dropping the shared point
  // (consecutive segments share their end/start point) so that no zero-length step appears.
  std::vector<Vec2>& path = segments.back().agent_path;
  auto first = segment.agent_path.begin();
  if (!path.empty() && first != segment.agent_path.end() && *first == path.back()) ++first;
  path.insert(path.end(), std::make_move_iterator(first),
              std::make_move_iterator(segment.agent_path.end()));
}

std::vector<Configuration> configurations_along(const Scene& scene, const Plan& plan) {
  std::vector<Configuration> configurations{scene.initial_configuration()};
  configurations.reserve(plan.segments.size() + 1);
  for (const Segment& segment : plan.segments) {
    Configuration next = configurations.back();
    if (!segment.agent_path.empty()) next.agent = segment.agent_path.back();
    const int body = segment.kind == Segment::Kind::Transfer ? scene.body_index(segment.object) : -1;
    if (body >= 0) next.bodies[body] = next.agent + segment.offset;
    configurations.push_back(std::move(next));
  }
  return configurations;
}

PlanLengths plan_lengths(const Scene& scene, const Plan& plan) {
  PlanLengths lengths;
  for (const Segment& segment : plan.segments) {
    const double length = path_length(segment.agent_path);
    lengths.agent_m += length;
    if (segment.kind != Segment::Kind::Transfer) continue;
    (segment.object == scene.goal_object ? lengths.object_m : lengths.obstacle_m) += length;
  }
  return lengths;
}

bool same_planner(const std::string& a, const std::string& b) {
  const auto key = [](const std::string& name) {
    std::string k;
    for (const char c : name)
      if (c != '-') k += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return k;
  };
  return key(a) == key(b);
}

}  // namespace segman
