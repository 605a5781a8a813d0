#include "planner/phase2/search_dump.hpp"

#include "scene/input_error.hpp"

#include <cmath>
#include <fstream>

namespace segman {

namespace {

using nlohmann::json;

json point(const Vec2& p) { return json::array({p.x(), p.y()}); }

json points(const std::vector<Vec2>& ps) {
  json out = json::array();
  for (const Vec2& p : ps) out.push_back(point(p));
  return out;
}

json polygon_set(const std::vector<PolygonWithHoles2>& regions) {
  json out = json::array();
  for (const PolygonWithHoles2& region : regions) {
    json holes = json::array();
    for (const Polygon2& hole : region.holes) holes.push_back(points(hole));
    out.push_back({{"outer", points(region.outer)}, {"holes", std::move(holes)}});
  }
  return out;
}

json window(const LogWindow& w) { return {{"min", point(w.min)}, {"max", point(w.max)}}; }

json log_areas(const LogAreasRecord& log) {
  return {{"object", log.object}, {"window", window(log.window)}, {"red", log.red},
          {"green", log.green},   {"blue", log.blue},             {"score", log.score}};
}

json candidate(const CandidateRecord& c) {
  json out = {{"subgoal", point(c.subgoal)}, {"feasible", c.feasible}, {"child", c.child}};
  if (c.feasible) {
    out["placed"] = point(c.placed);
    out["score"] = c.score;
  } else {
    out["reason"] = c.reason;
  }
  return out;
}

json relocation(const RelocationRecord& r) {
  json out = {{"expansion", r.expansion}, {"object", r.object}, {"reachable", r.reachable}};
  if (r.log) {
    const json areas = log_areas(*r.log);
    for (const char* key : {"window", "red", "green", "blue", "score"}) out[key] = areas[key];
  }
  if (r.polygons)
    out["polygons"] = {{"red", polygon_set(r.polygons->red)},
                       {"green", polygon_set(r.polygons->green)},
                       {"blue", polygon_set(r.polygons->blue)}};
  json candidates = json::array();
  for (const CandidateRecord& c : r.candidates) candidates.push_back(candidate(c));
  out["candidates"] = std::move(candidates);
  return out;
}

json node(const NodeRecord& n) {
  json logs = json::array();
  for (const LogAreasRecord& log : n.logs) logs.push_back(log_areas(log));
  json relocations = json::array();
  for (const RelocationRecord& r : n.relocations) relocations.push_back(relocation(r));
  json out = {{"id", n.id},
              {"parent", n.parent},
              {"tree", n.tree},
              {"subset", n.subset},
              {"depth", n.depth},
              {"visits", n.visits},
              {"status", n.status},
              {"pnp_count", n.pnp_count},
              {"moved_object", n.moved_object},
              {"agent", point(n.agent)},
              {"positions", points(n.positions)},
              {"configuration_score", n.configuration_score},
              {"reachable_objects", n.reachable_objects},
              {"reachable_other_objects", n.reachable_other_objects},
              {"subset_weight", n.subset_weight},
              {"score", n.score},
              {"logs", std::move(logs)},
              {"relocations", std::move(relocations)}};
  if (!n.moved_object.empty()) out["moved_to"] = point(n.moved_to);
  return out;
}

json matrix(const std::vector<std::vector<double>>& rows) {
  json out = json::array();
  for (const auto& row : rows) {
    json r = json::array();
    // JSON has no infinity: an empty segment's distances are written as null.
    for (double v : row) r.push_back(std::isfinite(v) ? json(v) : json(nullptr));
    out.push_back(std::move(r));
  }
  return out;
}

json round(const SearchRoundRecord& r) {
  json eliminations = json::array();
  for (const EliminationRecord& e : r.eliminations)
    eliminations.push_back(
        {{"subset", e.subset}, {"survived", e.survived}, {"path_points", e.path_points}});
  json trees = json::array();
  for (const TreeRecord& t : r.trees)
    trees.push_back({{"id", t.id},
                     {"subset", t.subset},
                     {"batch", t.batch},
                     {"cluster", t.cluster},
                     {"removal_path", points(t.removal_path)},
                     {"segment", points(t.segment)},
                     {"initial_positions", points(t.initial_positions)}});
  json clusterings = json::array();
  for (const ClusteringRecord& c : r.clusterings)
    clusterings.push_back({{"batch", c.batch},
                           {"trees", c.trees},
                           {"dtw", matrix(c.dtw)},
                           {"normalised", matrix(c.normalised)},
                           {"clusters", c.clusters},
                           {"cluster_sizes", c.cluster_sizes}});
  json nodes = json::array();
  for (const NodeRecord& n : r.nodes) nodes.push_back(node(n));
  const SearchEffort& e = r.effort;
  const json effort = {{"eliminations", e.eliminations},
                       {"elimination_s", e.elimination_s},
                       {"pick_plans", e.pick_plans},
                       {"pick_plan_s", e.pick_plan_s},
                       {"relocations", e.relocations},
                       {"relocation_s", e.relocation_s},
                       {"termination_checks", e.termination_checks},
                       {"termination_s", e.termination_s},
                       {"log_s", e.log_s}};
  return {{"round", r.round},
          {"blockage_type", r.blockage_type},
          {"blocked", r.blocked},
          {"agent_start", point(r.agent_start)},
          {"outcome", r.outcome},
          {"reason", r.reason},
          {"expansions", r.expansions},
          {"seconds", r.seconds},
          {"solution_node", r.solution_node},
          {"selections", r.selections},
          {"effort", effort},
          {"eliminations", std::move(eliminations)},
          {"trees", std::move(trees)},
          {"clusterings", std::move(clusterings)},
          {"nodes", std::move(nodes)}};
}

}  // namespace

LogAreasRecord log_areas_record(const std::string& object, const LocalOccupancyGrid& log) {
  LogAreasRecord record;
  record.object = object;
  record.window = log.window();
  record.red = log.area(LogColour::Red);
  record.green = log.area(LogColour::Green);
  record.blue = log.area(LogColour::Blue);
  record.score = log.configuration_score();
  return record;
}

LogPolygons log_polygons(const LocalOccupancyGrid& log) {
  return {log.polygons(LogColour::Red), log.polygons(LogColour::Green),
          log.polygons(LogColour::Blue)};
}

nlohmann::json to_json(const SearchTrace& trace) {
  json rounds = json::array();
  for (const SearchRoundRecord& r : trace.rounds) rounds.push_back(round(r));
  return {{"format", "segman-search-trace"},
          {"format_version", 1},
          {"task", trace.task},
          {"seed", trace.seed},
          {"rounds", std::move(rounds)}};
}

void save_search_trace(const SearchTrace& trace, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw InputError(file.string(), "", "cannot open the search dump for writing");
  out << to_json(trace).dump(1) << '\n';
  if (!out) throw InputError(file.string(), "", "cannot write the search dump");
}

}  // namespace segman
