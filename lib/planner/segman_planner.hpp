// SeGMan (paper section IV): Phase I (hybrid manipulation with adaptive subgoal selection) and,
// where Phase I is blocked by movable obstacles, Phase II (guided forward search for obstacle
// removal), after which Phase I continues from the configuration Phase II reached.
#pragma once

#include "planner/phase2/search_dump.hpp"
#include "planner/planner.hpp"
#include "planner/segman_parameters.hpp"

#include <filesystem>
#include <random>

namespace segman {

class SegmanPlanner final : public Planner {
 public:
  explicit SegmanPlanner(SegmanParameters params = {}) : params_(std::move(params)) {}
  std::string name() const override { return "segman"; }
  PlanningOutcome solve(const Scene& scene, std::uint64_t seed, const Deadline& deadline) override;
  nlohmann::ordered_json parameters_json(bool describe = false) const override;
  MultiObjectParameters multi_object_parameters() const override { return params_.multi_object; }

  const SegmanParameters& parameters() const { return params_; }

  /// After every solve(), write the Phase II search trace (search_dump.hpp) to `file`, LOG
  /// polygons of the expanded nodes included (`--dump-search FILE`). Empty: no dump (default).
  void set_search_dump(std::filesystem::path file) { search_dump_ = std::move(file); }
  /// The Phase II rounds of the last solve() (recorded whether or not a dump is written; the
  /// LOG polygons only with a dump).
  const SearchTrace& search_trace() const { return trace_; }
  /// The attempts the last solve() made (SegmanParameters::max_restarts).
  int attempts() const { return attempts_; }

 private:
  /// Attempts until one does not fail before the deadline (SegmanParameters::max_restarts).
  PlanningOutcome plan(const Scene& scene, std::uint64_t seed, const Deadline& deadline);
  /// One attempt from the initial state: Phase I and Phase II in blockage rounds, then merging.
  PlanningOutcome plan_once(const Scene& scene, std::uint64_t seed, std::mt19937_64& rng,
                            const Deadline& deadline);

  SegmanParameters params_;
  std::filesystem::path search_dump_;
  SearchTrace trace_;
  int attempts_ = 0;
};

}  // namespace segman
