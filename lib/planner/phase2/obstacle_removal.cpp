#include "planner/phase2/obstacle_removal.hpp"

#include "motion/reachability_grid.hpp"
#include "optimization/grasp.hpp"
#include "optimization/pick_and_place.hpp"
#include "manipulation_plan/validator.hpp"
#include "planner/phase1/pick_plan.hpp"
#include "planner/regrasp_route.hpp"
#include "planner/phase2/local_occupancy_grid.hpp"
#include "planner/phase2/node_score.hpp"
#include "planner/phase2/object_set_selection.hpp"
#include "planner/regrasp_placement.hpp"
#include "planner/relocation.hpp"
#include "time_breakdown/time_breakdown.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <optional>

namespace segman {

namespace {

/// Whether the agent can reach an object of o_set in a node's configuration (S_r), and how.
struct Reach {
  bool reachable = false;
  /// The pick plan's transit to the grasp; empty when the agent already touches the object
  /// (it just released it there, or Phase I left it against it).
  std::vector<Vec2> transit;
};

/// One tree of the forest: an obstacle subset that survived preliminary elimination.
struct SearchTree {
  int id = 0;
  int survivor = 0;  ///< index into ObjectSetSelection::survivors() (and its scores)
  ObjectSet subset;
  /// The blue sources of the tree's LOGs (paper IV-B.3), whole (for the candidate windows
  /// around the objects' current positions) and clipped to each object's scoring window.
  LogBlueRegion blue;
  std::vector<LogBlueRegion> scoring_blue;
  std::vector<Vec2> initial_positions;  ///< of the subset's objects: the scoring windows' centres
  int reached_depth = 0;  ///< 1 + the largest depth of an expanded node (0: none expanded)
  int open_nodes = 0;
};

/// A node n = (x, o_set) of the forest (paper IV-B.1).
struct SearchNode {
  int id = 0;
  int parent = -1;
  int tree = 0;
  int depth = 0;
  int visits = 1;  ///< V_n (*ref* nodes start with one visit)
  ManipulationState state;
  int moved_object = -1;  ///< the body whose relocation made this node (-1: a root)
  double configuration_score = 0.0;  ///< S_x
  std::vector<LogAreasRecord> logs;  ///< the scoring LOGs behind S_x
  std::vector<std::optional<Reach>> reach;  ///< per object of o_set, computed on demand
  bool open = true;      ///< still selectable (not dropped)
  bool checked = false;  ///< termination already tested in this configuration
  PathClearance clearance = PathClearance::Blocked;  ///< the test's answer
  /// Whether its relocations leave the goal object a regrasp-aware route (leaves_a_route), once
  /// asked.
  std::optional<bool> leaves_a_route;
  std::string status = "open";
  double score = 0.0;          ///< at the last selection
  double subset_weight = 0.0;  ///< S_o at the last selection
  std::vector<RelocationRecord> relocations;
};

std::string names_of(const Scene& scene, const ObjectSet& subset) {
  std::string out = "{";
  for (std::size_t i = 0; i < subset.size(); ++i)
    out += (i ? ", " : "") + scene.bodies[subset[i]].name;
  return out + "}";
}

std::vector<std::string> name_list(const Scene& scene, const ObjectSet& subset) {
  std::vector<std::string> out;
  for (int body : subset) out.push_back(scene.bodies[body].name);
  return out;
}

std::vector<std::vector<double>> rows_of(const Eigen::MatrixXd& m) {
  std::vector<std::vector<double>> rows(m.rows(), std::vector<double>(m.cols()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) rows[i][j] = m(i, j);
  return rows;
}

/// One run of the forest search (the state ObstacleRemoval::run needs for one call).
class ForwardSearch {
 public:
  ForwardSearch(const Scene& scene, World& world, const SegmanParameters& params,
                std::mt19937_64& rng, const Deadline& deadline, bool pictures,
                const ManipulationState& start, const Blockage& blocked, SearchRoundRecord& record)
      : scene_(scene),
        world_(world),
        p2_(params.phase2),
        rng_(rng),
        deadline_(deadline),
        pictures_(pictures),
        start_(start),
        query_(world, blocked, params),
        selection_(query_, scene.movable_obstacle_indices(), start.configuration, params.phase2),
        reach_params_(reachability_parameters(params)),
        relocation_komo_(params.komo),
        record_(record),
        max_expansions_(blocked.phase_one_could_go_on ? params.phase2.stuck_carry_expansions
                                                      : params.phase2.max_expansions),
        params_(params),
        object_way_blocked_(blocked.path != BlockedPath::AgentToGoalObject) {
    relocation_komo_.pick_and_place_retries = p2_.relocation_retries;
  }

  ObstacleRemovalOutcome run();

 private:
  using Status = ObstacleRemovalOutcome::Status;

  /// The outcome, the World put in its state's configuration and the forest recorded.
  ObstacleRemovalOutcome finish(Status status, std::string reason, const SearchNode* solution);
  NodeRecord to_record(const SearchNode& node) const;
  /// The next batch of subsets, as new trees with their roots. False when none was added.
  bool add_batch();
  void add_tree(int survivor);
  /// Every tree reached the depth threshold or has no open node left (paper IV-B.1).
  bool batch_due() const;
  /// The open node of best score over the forest, scores refreshed (paper IV-B.4).
  std::optional<int> select();
  NodeStats stats(const SearchNode& node) const;
  /// S_x and its LOGs in the node's configuration (the World must be in it).
  void score_configuration(SearchNode& node);
  /// reach[k] of the node, computed in its configuration if unknown (the World must be in it).
  const Reach& reach(SearchNode& node, int k);
  void expand(SearchNode& node, int expansion);
  /// Relocations of the k-th object of the node's subset (paper IV-B.5); returns the kept
  /// children's count.
  int relocate(SearchNode& node, int body, const std::vector<Vec2>& transit,
               RelocationRecord& record);
  /// A node none of whose objects is reachable, in a type 1 blockage, where the goal object
  /// alone stands between the agent and one of them: the goal object is relocated instead (its
  /// children keep the subset), and Phase I carries it on from where it is put. Returns the kept
  /// children's count (0 also when the goal object is not what is in the way).
  int set_goal_object_aside(SearchNode& node, int expansion);
  /// The termination test (IV-B.1) of a node not tested before: does its configuration have the
  /// blocked path? Roots are the configuration Phase I found blocked and are never clear. When
  /// true, clearing_ is the node that does: this one, or a sibling made by route_children.
  bool clears_path(SearchNode& node);
  /// The children of `node`'s parent made by relocating node's moved obstacle along routes
  /// (route_relocations), once per parent and obstacle; returns their ids.
  std::vector<int> route_children(const SearchNode& node);
  int clearing_ = -1;
  /// Whether the node's relocations leave the goal object a regrasp-aware route, the movable
  /// obstacles the node did not move left out (RegraspRouteParameters::phase2_termination);
  /// true where the lattice cannot tell (no route even with every movable obstacle left out).
  /// Puts the World in the node's configuration; the answer is kept in the node.
  bool leaves_a_route(SearchNode& node);
  /// Whether the termination test asks for a route (computed on first use, the World left in
  /// `base`'s configuration).
  bool routes_tell(const ManipulationState& base);
  /// The movable obstacles `config` has where the search started: left out of route searches.
  BodyMask unmoved_obstacles(const Configuration& config) const;
  /// Relocations of `body` from `base` along routes of its own (regrasp_route.hpp) to the
  /// nearest places that leave the goal object a route (RegraspRouteParameters::
  /// relocation_routes): the states reached, several pick-and-places each.
  std::vector<ManipulationState> route_relocations(const ManipulationState& base, int body);
  /// One pick-and-place of `body` from `base` towards `subgoal`, soft positionDiff, committed
  /// through the validator on a copy of `base`; the attempt is recorded in `record`.
  std::optional<ManipulationState> try_relocation(const ManipulationState& base, int body,
                                                  const Vec2& subgoal, RelocationRecord& record);
  /// The child of `parent` in `state` (made by relocating `moved_object`), scored: S_x and the
  /// reachability of the subset's objects (S_r, the reference multiplier).
  SearchNode make_child(const SearchNode& parent, int moved_object, ManipulationState state);
  /// The subgoals tried for `body` (Phase2Parameters::candidate_oversampling); the World must be
  /// in the configuration the relocation starts from.
  std::vector<Vec2> subgoal_candidates(const LocalOccupancyGrid& log, int body);
  void log_clusters() const;

  const Scene& scene_;
  World& world_;
  const Phase2Parameters& p2_;
  std::mt19937_64& rng_;
  const Deadline& deadline_;
  bool pictures_;
  const ManipulationState& start_;
  BlockedPathQuery query_;
  ObjectSetSelection selection_;
  SegmanParameters reach_params_;
  KomoParameters relocation_komo_;
  SearchRoundRecord& record_;
  std::vector<SearchTree> trees_;
  std::deque<SearchNode> nodes_;  ///< by id; a deque so that references survive new nodes
  int max_expansions_;
  const SegmanParameters& params_;
  std::optional<bool> route_tells_;  ///< the lattice has a route with every obstacle left out
  bool object_way_blocked_;  ///< type 1, or a stuck carry
  /// (parent node, body) pairs whose relocations along routes were made (route_children).
  std::vector<std::pair<int, int>> routed_;
};

ObstacleRemovalOutcome ForwardSearch::run() {
  world_.set_configuration(start_.configuration);
  if (scene_.movable_obstacles.empty())
    return finish(Status::Failed, "no movable obstacles", nullptr);
  if (!add_batch()) {
    if (deadline_.expired())
      return finish(Status::Timeout, "deadline expired in preliminary elimination", nullptr);
    return finish(Status::Failed, "no obstacle subset clears the path when removed", nullptr);
  }
  int expansion = 0;
  while (expansion < max_expansions_) {
    if (deadline_.expired()) return finish(Status::Timeout, "deadline expired in Phase II", nullptr);
    if (batch_due() && !selection_.exhausted()) add_batch();
    const std::optional<int> selected = select();
    if (!selected) {
      if (!selection_.exhausted()) {
        add_batch();
        continue;
      }
      return finish(Status::Failed, "every node of the forest was dropped", nullptr);
    }
    SearchNode& node = nodes_[*selected];
    SearchTree& tree = trees_[node.tree];
    record_.selections.push_back(node.id);
    const NodeStats s = stats(node);
    spdlog::debug(
        "phase II: selected node {} {} depth {} visits {} S_x {:.4f} S_r {} S_o {:.4f} score "
        "{:.4f}",
        node.id, names_of(scene_, tree.subset), node.depth, node.visits, node.configuration_score,
        s.reachable_objects + 1, s.subset_weight, node.score);

    // Termination (IV-B.1). A root's configuration is the one Phase I just found blocked.
    if (clears_path(node)) return finish(Status::Cleared, "", &nodes_[clearing_]);
    if (deadline_.expired()) return finish(Status::Timeout, "deadline expired in Phase II", nullptr);
    const std::size_t first_child = nodes_.size();
    world_.set_configuration(node.state.configuration);
    expand(node, expansion);
    ++expansion;
    record_.expansions = expansion;
    // The visit and the subset's re-selection discount (*ref* select_node: prev_node.visit += 1,
    // the weight of prev_node's pair *= 0.8).
    ++node.visits;
    selection_.discount(tree.survivor);
    // The paper ends the search "when a node is found" whose configuration has the path: a new
    // child is checked now, not only once it wins a selection, best configuration score first.
    if (p2_.check_new_children) {
      std::vector<std::size_t> children;
      for (std::size_t id = first_child; id < nodes_.size(); ++id) children.push_back(id);
      std::stable_sort(children.begin(), children.end(), [&](std::size_t a, std::size_t b) {
        return nodes_[a].configuration_score > nodes_[b].configuration_score;
      });
      for (std::size_t id : children) {
        if (deadline_.expired()) break;
        if (clears_path(nodes_[id])) return finish(Status::Cleared, "", &nodes_[clearing_]);
      }
    }
  }
  return finish(Status::Failed,
                "expansion limit (" + std::to_string(max_expansions_) + ") reached", nullptr);
}

bool ForwardSearch::clears_path(SearchNode& node) {
  if (node.checked) return false;
  node.checked = true;
  if (node.depth == 0) return false;
  clearing_ = node.id;
  world_.set_configuration(node.state.configuration);
  {
    ScopedTimer timer(record_.effort.termination_s);
    ++record_.effort.termination_checks;
    node.clearance = query_.clearance(node.state.configuration.agent, rng_, deadline_);
  }
  if (node.clearance == PathClearance::Blocked) return false;
  if (!leaves_a_route(node)) {
    node.clearance = PathClearance::Blocked;
    // The relocation cleared the object's path but left it no route: its siblings carried along
    // routes of the moved obstacle's own, to places that leave the goal object one.
    for (const int id : route_children(node))
      if (clears_path(nodes_[id])) {
        clearing_ = id;
        return true;
      }
    return false;
  }
  clearing_ = node.id;
  spdlog::debug("phase II: node {} clears the path{} ({} PnP)", node.id,
                node.clearance == PathClearance::RoomAtStuckPlaces
                    ? " through the stuck places, no obstacle crowding them"
                    : "",
                node.state.plan.pnp_count() - start_.plan.pnp_count());
  return true;
}

bool ForwardSearch::routes_tell(const ManipulationState& base) {
  const RegraspRouteParameters& route_params = params_.regrasp_route;
  if (!route_params.enabled || !route_params.phase2_termination) return false;
  // Only where the object's way is what is blocked (type 1, or a stuck carry): where the agent
  // cannot reach the goal object (type 0), the paper's termination test stands; the rounds that
  // follow judge the object's way.
  if (!object_way_blocked_) return false;
  if (!route_tells_) {
    const BodyMask obstacles = body_mask(scene_.movable_obstacle_indices());
    world_.set_configuration(start_.configuration);
    route_tells_ = find_any_regrasp_route(world_, scene_.goal_object_index(),
                                      start_.configuration.agent, scene_.goal.center,
                                      route_params, [this] { return deadline_.expired(); },
                                      obstacles)
                       .found;
    world_.set_configuration(base.configuration);
    if (!*route_tells_)
      spdlog::debug("phase II: no regrasp-aware route even with every obstacle left out; "
                    "termination does not ask for one");
  }
  return *route_tells_;
}

BodyMask ForwardSearch::unmoved_obstacles(const Configuration& config) const {
  BodyMask unmoved = 0;
  for (const int b : scene_.movable_obstacle_indices())
    if ((config.bodies[b] - start_.configuration.bodies[b]).norm() < 1e-9) unmoved |= body_bit(b);
  return unmoved;
}

bool ForwardSearch::leaves_a_route(SearchNode& node) {
  if (node.leaves_a_route) return *node.leaves_a_route;
  ScopedTimer timer(record_.effort.termination_s);
  if (!routes_tell(node.state)) return true;
  world_.set_configuration(node.state.configuration);
  const RegraspRoute route = find_any_regrasp_route(
      world_, scene_.goal_object_index(), node.state.configuration.agent, scene_.goal.center,
      params_.regrasp_route, [this] { return deadline_.expired(); },
      unmoved_obstacles(node.state.configuration));
  spdlog::debug("phase II: node {}'s relocations leave the goal object {} ({}; {} states, {} "
                "places flooded)",
                node.id, route.found ? "a regrasp-aware route" : "no regrasp-aware route",
                route.found ? "found" : route.failure, route.expansions, route.places_flooded);
  // The agent cut off from the goal object is the next round's type-0 blockage, which the
  // paper's test leaves to Phase I: it says nothing of the object's way (a large generated
  // scene spent its whole cutoff rejecting such nodes).
  node.leaves_a_route = route.found || route.no_side_reached;
  return *node.leaves_a_route;
}

std::vector<ManipulationState> ForwardSearch::route_relocations(const ManipulationState& base,
                                                                int body) {
  const RegraspRouteParameters& rp = params_.regrasp_route;
  std::vector<ManipulationState> moved;
  if (rp.relocation_routes <= 0 || !routes_tell(base)) return moved;
  ScopedTimer timer(record_.effort.relocation_s);
  const int object = scene_.goal_object_index();
  const Vec2 from = base.configuration.bodies[body];
  // The goal object's routes leave out the obstacles not moved yet, but for this one.
  const BodyMask unmoved = unmoved_obstacles(base.configuration) & ~body_bit(body);
  const auto stop = [this] { return deadline_.expired(); };
  CachedReachability reachability(params_.reachability_cell);
  std::vector<Vec2> found;  // the places of earlier routes: the next one must end elsewhere
  for (int r = 0; r < rp.relocation_routes && !deadline_.expired(); ++r) {
    std::vector<Vec2> tested;
    const PlaceTest leaves_object_a_route = [&](const Vec2& place, const Vec2& agent) {
      if ((place - from).norm() < 2.0 * scene_.agent.radius) return false;
      for (const Vec2& p : found)
        if ((place - p).norm() < rp.relocation_test_spacing) return false;
      for (const Vec2& p : tested)
        if ((place - p).norm() < rp.relocation_test_spacing) return false;
      tested.push_back(place);
      world_.set_body_position(body, place);
      const bool routed = find_any_regrasp_route(world_, object, agent, scene_.goal.center, rp, stop,
                                             unmoved)
                              .found;
      world_.set_body_position(body, from);
      return routed;
    };
    world_.set_configuration(base.configuration);
    // Every test used: the search ends there (it would otherwise expand every state).
    const auto stop_or_tested = [&] {
      return deadline_.expired() || static_cast<int>(tested.size()) >= rp.relocation_tests;
    };
    const RegraspRoute route = route_to_a_place(world_, body, base.configuration.agent,
                                                leaves_object_a_route, rp, stop_or_tested,
                                                unmoved);
    if (!route.found) {
      spdlog::debug("phase II: no route of '{}' to a place that leaves the goal object a route "
                    "({}; {} places tested)",
                    scene_.bodies[body].name, route.failure, tested.size());
      break;
    }
    const Vec2 place = route.legs.back().object_path.back();
    found.push_back(place);
    ManipulationState state = base;
    const TransitScreen screen = [&](const Vec2& a, const Vec2& b) {
      return reachability.grid(world_).may_connect(a, b);
    };
    ++record_.effort.relocations;
    if (follow_regrasp_route(world_, scene_, state, body, route, params_, rng_, deadline_, screen)
            .reached) {
      spdlog::debug("phase II: '{}' carried along a route of {} leg(s) to ({:.3f}, {:.3f})",
                    scene_.bodies[body].name, route.legs.size(), place.x(), place.y());
      moved.push_back(std::move(state));
    }
    world_.set_configuration(base.configuration);
  }
  return moved;
}

std::vector<int> ForwardSearch::route_children(const SearchNode& node) {
  std::vector<int> ids;
  if (node.parent < 0 || node.moved_object < 0 || deadline_.expired()) return ids;
  const std::pair<int, int> key{node.parent, node.moved_object};
  if (std::find(routed_.begin(), routed_.end(), key) != routed_.end()) return ids;
  routed_.push_back(key);
  std::vector<ManipulationState> moved =
      route_relocations(nodes_[node.parent].state, node.moved_object);
  for (ManipulationState& state : moved) {
    SearchNode child = make_child(nodes_[node.parent], node.moved_object, std::move(state));
    child.id = static_cast<int>(nodes_.size());
    ++trees_[child.tree].open_nodes;
    ids.push_back(child.id);
    nodes_.push_back(std::move(child));
  }
  return ids;
}

ObstacleRemovalOutcome ForwardSearch::finish(Status status, std::string reason,
                                             const SearchNode* solution) {
  ObstacleRemovalOutcome outcome;
  outcome.status = status;
  outcome.reason = reason;
  outcome.expansions = record_.expansions;
  if (solution) {
    nodes_[solution->id].status = "solution";
    outcome.state = solution->state;
    outcome.relocations = solution->state.plan.pnp_count() - start_.plan.pnp_count();
    outcome.room_at_stuck_places = solution->clearance == PathClearance::RoomAtStuckPlaces;
    record_.solution_node = solution->id;
  } else {
    outcome.state = start_;
  }
  world_.set_configuration(outcome.state.configuration);

  record_.outcome = to_string(status);
  record_.reason = std::move(reason);
  for (const SearchNode& node : nodes_) record_.nodes.push_back(to_record(node));
  spdlog::debug("phase II: {} after {} expansions, {} nodes, {} trees{}{}", record_.outcome,
                record_.expansions, nodes_.size(), trees_.size(),
                record_.reason.empty() ? "" : ": ", record_.reason);
  return outcome;
}

NodeRecord ForwardSearch::to_record(const SearchNode& node) const {
  const SearchTree& tree = trees_[node.tree];
  NodeRecord r;
  r.id = node.id;
  r.parent = node.parent;
  r.tree = node.tree;
  r.subset = name_list(scene_, tree.subset);
  r.depth = node.depth;
  r.visits = node.visits;
  r.status = node.status;
  r.pnp_count = node.state.plan.pnp_count();
  if (node.moved_object >= 0) {
    r.moved_object = scene_.bodies[node.moved_object].name;
    r.moved_to = node.state.configuration.bodies[node.moved_object];
  }
  r.agent = node.state.configuration.agent;
  for (int body : tree.subset) r.positions.push_back(node.state.configuration.bodies[body]);
  const NodeStats s = stats(node);
  r.configuration_score = node.configuration_score;
  const bool any_known = std::any_of(node.reach.begin(), node.reach.end(),
                                     [](const std::optional<Reach>& r) { return r.has_value(); });
  r.reachable_objects = any_known ? s.reachable_objects : -1;
  r.reachable_other_objects = s.reachable_other_objects;
  r.subset_weight = node.subset_weight;
  r.score = node.score;
  r.logs = node.logs;
  r.relocations = node.relocations;
  return r;
}

bool ForwardSearch::add_batch() {
  world_.set_configuration(start_.configuration);
  const std::size_t before = selection_.survivors().size();
  EliminationBatch batch;
  {
    ScopedTimer timer(record_.effort.elimination_s);
    batch = selection_.next_batch(rng_, deadline_);
  }
  record_.effort.eliminations += static_cast<int>(batch.tried.size());
  for (std::size_t i = 0; i < batch.tried.size(); ++i) {
    record_.eliminations.push_back(
        {name_list(scene_, batch.tried[i]), batch.survived[i], batch.path_points[i]});
    spdlog::debug("phase II: preliminary elimination of {}: {}", names_of(scene_, batch.tried[i]),
                  batch.survived[i] ? "survives" : "eliminated (still blocked)");
  }
  if (batch.survivors == 0) return false;
  for (std::size_t i = before; i < selection_.survivors().size(); ++i)
    add_tree(static_cast<int>(i));

  // The trees' clusters and the clustering record (over every tree so far).
  const SubsetClusters& clusters = selection_.clusters();
  ClusteringRecord clustering;
  clustering.batch = batch.batch;
  for (const SearchTree& tree : trees_) clustering.trees.push_back(tree.id);
  clustering.dtw = rows_of(selection_.distances());
  clustering.normalised = rows_of(selection_.normalised_distances());
  clustering.clusters = clusters.members;
  clustering.cluster_sizes = clusters.sizes;
  record_.clusterings.push_back(std::move(clustering));
  for (std::size_t t = 0; t < record_.trees.size(); ++t)
    record_.trees[t].cluster = clusters.cluster_of[t];
  for (std::size_t t = 0; t < trees_.size(); ++t) record_.trees[t].segment = selection_.segments()[t];
  log_clusters();
  return true;
}

void ForwardSearch::add_tree(int survivor) {
  const SurvivingSubset& s = selection_.survivors()[survivor];
  LogBlueSources sources;
  for (int body : s.subset)
    for (const NamedBox& part : scene_.bodies[body].parts)
      sources.initial_footprints.push_back(part_at(part, start_.configuration.bodies[body]));
  // *ref* paints the 0.3 m start disc at the removal path's first point (the agent for type 0,
  // the goal object for type 1); see LogBlueSources::agent_start.
  sources.agent_start = s.removal_path.front();
  sources.removal_path = s.removal_path;
  sources.path_disc_radius = scene_.agent.radius;

  SearchTree tree{static_cast<int>(trees_.size()), survivor, s.subset,
                  LogBlueRegion(sources, p2_), {}, {}, 0, 0};
  for (int body : s.subset) {
    const Vec2& centre = start_.configuration.bodies[body];
    tree.initial_positions.push_back(centre);
    tree.scoring_blue.push_back(tree.blue.clipped_to(
        LogWindow::around(centre, p2_.log_window_side(), scene_.arena_min, scene_.arena_max)));
  }
  trees_.push_back(std::move(tree));
  record_.trees.push_back({trees_.back().id, name_list(scene_, s.subset), s.batch, 0,
                           s.removal_path, {}, trees_.back().initial_positions});

  SearchNode root;
  root.id = static_cast<int>(nodes_.size());
  root.tree = trees_.back().id;
  root.state = start_;
  root.reach.resize(s.subset.size());
  world_.set_configuration(root.state.configuration);
  score_configuration(root);
  // Eq. 2's S_r needs the root's reachability; the reference score gives roots multiplier 1.
  if (p2_.node_score_variant == NodeScoreVariant::Paper)
    for (std::size_t k = 0; k < s.subset.size(); ++k) reach(root, static_cast<int>(k));
  ++trees_.back().open_nodes;
  nodes_.push_back(std::move(root));
}

void ForwardSearch::log_clusters() const {
  if (!spdlog::should_log(spdlog::level::debug)) return;
  const SubsetClusters& clusters = selection_.clusters();
  const std::vector<SurvivingSubset>& survivors = selection_.survivors();
  for (int c = 0; c < clusters.cluster_count(); ++c) {
    std::string members;
    for (int i : clusters.members[c]) members += names_of(scene_, survivors[i].subset) + " ";
    spdlog::debug("phase II: cluster {} (|C| = {}): {}", c, clusters.sizes[c], members);
  }
  for (std::size_t i = 0; i < survivors.size(); ++i) {
    std::string row;
    for (std::size_t j = 0; j < survivors.size(); ++j)
      row += fmt::format(" {:.3f} ({:.3f})", selection_.distances()(i, j),
                         selection_.normalised_distances()(i, j));
    spdlog::debug("phase II: DTW (normalised) {} ({} segment points):{}",
                  names_of(scene_, survivors[i].subset), selection_.segments()[i].size(), row);
  }
  for (std::size_t i = 0; i < survivors.size(); ++i)
    spdlog::debug("phase II: S_o {} = {:.4f}", names_of(scene_, survivors[i].subset),
                  selection_.scores().weight(static_cast<int>(i)));
}

bool ForwardSearch::batch_due() const {
  for (const SearchTree& tree : trees_)
    if (tree.open_nodes > 0 && tree.reached_depth < p2_.tree_depth_threshold) return false;
  return true;
}

NodeStats ForwardSearch::stats(const SearchNode& node) const {
  const SearchTree& tree = trees_[node.tree];
  NodeStats s;
  s.object_set_size = static_cast<int>(tree.subset.size());
  s.visits = node.visits;
  s.configuration_score = node.configuration_score;
  // The reference multiplier counts the objects a relocation of o_set left reachable besides
  // the one moved. A node that set the goal object aside has moved none of o_set yet: it counts
  // as a root (multiplier 1), or it would outrank, by the objects it made reachable, every
  // child that then relocates one of them, and be re-selected instead of them.
  const bool moved_one_of_subset =
      std::find(tree.subset.begin(), tree.subset.end(), node.moved_object) != tree.subset.end();
  for (std::size_t k = 0; k < tree.subset.size(); ++k) {
    if (!node.reach[k] || !node.reach[k]->reachable) continue;
    ++s.reachable_objects;
    if (moved_one_of_subset && tree.subset[k] != node.moved_object) ++s.reachable_other_objects;
  }
  s.cluster_ratio = selection_.scores().cluster_ratio(tree.survivor);
  s.subset_weight = selection_.scores().weight(tree.survivor);
  return s;
}

std::optional<int> ForwardSearch::select() {
  std::vector<double> scores;
  std::vector<int> ids;
  for (SearchNode& node : nodes_) {
    if (!node.open) continue;
    const NodeStats s = stats(node);
    node.score = node_score(s, p2_);
    node.subset_weight = s.subset_weight;
    scores.push_back(node.score);
    ids.push_back(node.id);
  }
  const std::optional<std::size_t> best = select_best(scores);
  if (!best) return std::nullopt;
  return ids[*best];
}

void ForwardSearch::score_configuration(SearchNode& node) {
  if (p2_.log_scoring == LogScoring::Uniform) {  // the ablation: no LOG ranks the nodes
    node.logs.clear();
    node.configuration_score = 1.0;
    return;
  }
  ScopedTimer timer(record_.effort.log_s);
  const SearchTree& tree = trees_[node.tree];
  // *ref*'s LOG scenes draw neither the agent nor the goal object (occupied_footprints).
  const BodyMask goal_object = body_bit(scene_.goal_object_index());
  std::vector<LocalOccupancyGrid> logs;
  node.logs.clear();
  for (std::size_t k = 0; k < tree.subset.size(); ++k) {
    logs.push_back(make_local_occupancy_grid(scene_, node.state.configuration,
                                             tree.initial_positions[k], tree.scoring_blue[k], p2_,
                                             goal_object));
    node.logs.push_back(log_areas_record(scene_.bodies[tree.subset[k]].name, logs.back()));
  }
  node.configuration_score = object_set_configuration_score(logs);
}

const Reach& ForwardSearch::reach(SearchNode& node, int k) {
  std::optional<Reach>& known = node.reach[k];
  if (known) return *known;
  const int body = trees_[node.tree].subset[k];
  // The agent touches the body already (it just released it, or Phase I left it there): a
  // grasp needs no transit. Touching as the validator means it for the start of a transfer.
  const double gap =
      world_.disc_body_distance(node.state.configuration.agent, scene_.agent.radius, body).distance;
  if (body == node.moved_object || std::abs(gap) <= ValidatorTolerances{}.touch) {
    known = Reach{true, {}};
    return *known;
  }
  PickPlan pick;
  {
    ScopedTimer timer(record_.effort.pick_plan_s);
    ++record_.effort.pick_plans;
    pick = find_pick_plan_if_approachable(world_, node.state.configuration.agent, body,
                                          reach_params_, rng_, deadline_);
  }
  // A plan cut short by the deadline says nothing; it is not cached as unreachable.
  if (!pick.found && deadline_.expired()) {
    static const Reach unknown{};
    return unknown;
  }
  known = Reach{pick.found, pick.agent_path};
  spdlog::debug("phase II: node {}: '{}' {}", node.id, scene_.bodies[body].name,
                pick.found ? "reachable" : "not reachable (" + pick.reason + ")");
  return *known;
}

void ForwardSearch::expand(SearchNode& node, int expansion) {
  SearchTree& tree = trees_[node.tree];
  bool any_reachable = false;
  int kept = 0;
  for (std::size_t k = 0; k < tree.subset.size(); ++k) {
    if (deadline_.expired()) return;
    world_.set_configuration(node.state.configuration);
    RelocationRecord record;
    record.expansion = expansion;
    record.object = scene_.bodies[tree.subset[k]].name;
    record.reachable = reach(node, static_cast<int>(k)).reachable;
    if (record.reachable) {
      any_reachable = true;
      const std::vector<Vec2> transit = reach(node, static_cast<int>(k)).transit;
      kept += relocate(node, tree.subset[k], transit, record);
    }
    node.relocations.push_back(std::move(record));
  }
  if (!any_reachable && !deadline_.expired()) {
    const int aside = set_goal_object_aside(node, expansion);
    any_reachable = aside > 0;
    kept += aside;
  }
  tree.reached_depth = std::max(tree.reached_depth, node.depth + 1);
  if (!any_reachable && !deadline_.expired()) {
    // Nothing of o_set can be moved from here (*ref*: "Node REMOVED").
    node.open = false;
    node.status = "dropped";
    --tree.open_nodes;
    spdlog::debug("phase II: node {} dropped: no object of {} is reachable", node.id,
                  names_of(scene_, tree.subset));
    return;
  }
  node.status = "expanded";
  spdlog::debug("phase II: node {} expanded, {} children kept", node.id, kept);
}

int ForwardSearch::set_goal_object_aside(SearchNode& node, int expansion) {
  const int goal_object = scene_.goal_object_index();
  if (query_.path() != BlockedPath::GoalObjectToGoal || node.moved_object == goal_object) return 0;
  world_.set_configuration(node.state.configuration);
  const Vec2 agent = node.state.configuration.agent;
  const double radius = scene_.agent.radius;
  const double tolerance = reach_params_.komo.penetration_tolerance;
  // Is an object of o_set reachable once the goal object is out of the way? The agent disc at the
  // middle of each of its sides, free of everything but the goal object, in the agent's component
  // of the lattice without it.
  const ReachabilityGrid without_goal_object(world_, body_bit(goal_object),
                                             reach_params_.reachability_cell);
  bool behind_goal_object = false;
  for (const int body : trees_[node.tree].subset) {
    const BodyBounds bounds = body_frame_bounds(world_, body);
    for (int axis = 0; axis < 2 && !behind_goal_object; ++axis)
      for (const double sign : {-1.0, 1.0}) {
        const Vec2 side = side_middle(bounds, axis, sign, radius);
        if (world_.disc_collides(side, radius, body_bit(goal_object), tolerance)) continue;
        if (without_goal_object.may_connect(agent, side)) behind_goal_object = true;
      }
  }
  if (!behind_goal_object) return 0;
  const PickPlan pick = find_pick_plan_if_approachable(world_, agent, goal_object, reach_params_,
                                                       rng_, deadline_);
  if (!pick.found) return 0;
  spdlog::debug("phase II: node {}: the goal object is in the way of {}: setting it aside",
                node.id, names_of(scene_, trees_[node.tree].subset));
  RelocationRecord record;
  record.expansion = expansion;
  record.object = scene_.bodies[goal_object].name;
  record.reachable = true;
  const int kept = relocate(node, goal_object, pick.agent_path, record);
  node.relocations.push_back(std::move(record));
  return kept;
}

int ForwardSearch::relocate(SearchNode& node, int body, const std::vector<Vec2>& transit,
                            RelocationRecord& record) {
  SearchTree& tree = trees_[node.tree];
  // The agent goes to the object first: the pick plan's transit, through the validator.
  ManipulationState base = node.state;
  if (!transit.empty()) {
    if (const std::string rejected = commit_transit(base, scene_, transit); !rejected.empty()) {
      spdlog::debug("phase II: transit to '{}' rejected by the validator: {}", record.object,
                    rejected);
      record.reachable = false;
      return 0;
    }
  }
  world_.set_configuration(base.configuration);
  // Subgoal candidates: the green region of the LOG around the object's current position
  // (IV-B.3), with every body drawn red (a subgoal on top of the goal object cannot be reached).
  std::vector<Vec2> candidates;
  {
    ScopedTimer timer(record_.effort.log_s);
    const LocalOccupancyGrid log(
        LogWindow::around(base.configuration.bodies[body], p2_.candidate_log_window_side(),
                          scene_.arena_min, scene_.arena_max),
        occupied_footprints(scene_, base.configuration), tree.blue, p2_);
    record.log = log_areas_record(record.object, log);
    if (pictures_) record.polygons = log_polygons(log);
    candidates = subgoal_candidates(log, body);
  }

  std::vector<SearchNode> children;
  std::vector<int> child_candidate;  // candidate index of each child
  for (const Vec2& subgoal : candidates) {
    if (deadline_.expired()) break;
    std::optional<ManipulationState> moved = try_relocation(base, body, subgoal, record);
    if (!moved) continue;
    children.push_back(make_child(node, body, std::move(*moved)));
    record.candidates.back().score = children.back().score;
    child_candidate.push_back(static_cast<int>(record.candidates.size()) - 1);
  }

  // The best children_kept join the tree (*ref* generate_subnode: sorted, best sample_count).
  std::vector<int> order(children.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return children[a].score > children[b].score; });
  const int kept = std::min<int>(p2_.children_kept, static_cast<int>(children.size()));
  for (int i = 0; i < kept; ++i) {
    SearchNode& child = children[order[i]];
    child.id = static_cast<int>(nodes_.size());
    record.candidates[child_candidate[order[i]]].child = child.id;
    ++tree.open_nodes;
    nodes_.push_back(std::move(child));
  }
  spdlog::debug("phase II: node {} relocating '{}': {} candidates tried, {} feasible, {} kept",
                node.id, record.object, record.candidates.size(), children.size(), kept);
  return kept;
}

std::optional<ManipulationState> ForwardSearch::try_relocation(const ManipulationState& base,
                                                              int body, const Vec2& subgoal,
                                                              RelocationRecord& record) {
  CandidateRecord& tried = record.candidates.emplace_back();
  tried.subgoal = subgoal;
  Relocation relocation;
  {
    ScopedTimer timer(record_.effort.relocation_s);
    ++record_.effort.relocations;
    relocation = relocate_by_pick_and_place(world_, scene_, base, body, subgoal, p2_,
                                            relocation_komo_, rng_);
  }
  if (!relocation.moved) {
    tried.reason = relocation.reason;
    return std::nullopt;
  }
  tried.feasible = true;
  tried.placed = relocation.placed;
  return std::move(relocation.moved);
}

SearchNode ForwardSearch::make_child(const SearchNode& parent, int moved_object,
                                     ManipulationState state) {
  const SearchTree& tree = trees_[parent.tree];
  SearchNode child;
  child.id = -1;  // until kept
  child.parent = parent.id;
  child.tree = parent.tree;
  child.depth = parent.depth + 1;
  child.state = std::move(state);
  child.moved_object = moved_object;
  child.reach.resize(tree.subset.size());
  world_.set_configuration(child.state.configuration);
  score_configuration(child);
  for (std::size_t j = 0; j < tree.subset.size(); ++j) reach(child, static_cast<int>(j));
  child.score = node_score(stats(child), p2_);
  return child;
}

std::vector<Vec2> ForwardSearch::subgoal_candidates(const LocalOccupancyGrid& log, int body) {
  const int wanted = p2_.relocation_candidates;
  const std::vector<Vec2> drawn = log.sample_green(wanted * p2_.candidate_oversampling, rng_);
  std::vector<Vec2> fitting, others;
  for (const Vec2& p : drawn) {
    if (static_cast<int>(fitting.size()) == wanted) break;
    (world_.body_collides(body, p) ? others : fitting).push_back(p);
  }
  for (std::size_t i = 0; static_cast<int>(fitting.size()) < wanted && i < others.size(); ++i)
    fitting.push_back(others[i]);
  return fitting;
}

}  // namespace

const char* to_string(ObstacleRemovalOutcome::Status status) {
  switch (status) {
    case ObstacleRemovalOutcome::Status::Cleared: return "cleared";
    case ObstacleRemovalOutcome::Status::Timeout: return "timeout";
    case ObstacleRemovalOutcome::Status::Failed: break;
  }
  return "failed";
}

ObstacleRemoval::ObstacleRemoval(const Scene& scene, World& world, const SegmanParameters& params,
                                 std::mt19937_64& rng, const Deadline& deadline)
    : scene_(scene), world_(world), params_(params), rng_(rng), deadline_(deadline) {
  params_.phase2.validate();
}

ObstacleRemovalOutcome ObstacleRemoval::run(const ManipulationState& start, const Blockage& blocked) {
  const auto started = std::chrono::steady_clock::now();
  record_ = SearchRoundRecord{};
  record_.blockage_type = blockage_type(blocked.path);
  record_.blocked = to_string(blocked.path);
  if (!blocked.avoid.empty())
    record_.blocked += " (avoiding " + std::to_string(blocked.avoid.size()) + " stuck place(s))";
  record_.agent_start = start.configuration.agent;
  spdlog::debug("phase II: obstacle removal, {}", record_.blocked);
  ForwardSearch search(scene_, world_, params_, rng_, deadline_, record_pictures_, start, blocked,
                       record_);
  ObstacleRemovalOutcome outcome = search.run();
  record_.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return outcome;
}

}  // namespace segman
