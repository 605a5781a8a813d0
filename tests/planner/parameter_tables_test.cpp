// Parameter structs as data (parameter_table/parameter_table.hpp): every struct's field table
// round-trips through JSON with every field changed, its defaults lie in their ranges, and a bad
// override is refused naming its dotted key.
#include "manipulation_plan/validator.hpp"
#include "motion/bottlenecks.hpp"
#include "motion/rrt_parameters.hpp"
#include "motion/shortest_path.hpp"
#include "optimization/komo_parameters.hpp"
#include "parameter_table/parameter_table.hpp"
#include "planner/baselines/hmap_planner.hpp"
#include "planner/baselines/levit_planner.hpp"
#include "planner/phase2/phase2_parameters.hpp"
#include "planner/plan_shortening.hpp"
#include "planner/planner.hpp"
#include "planner/segman_parameters.hpp"
#include "world/world_parameters.hpp"

#include <catch2/catch.hpp>

using namespace segman;

namespace {

/// Moves every field to another admissible value (bool flipped, the next choice, a number
/// nudged within its range) and counts the fields.
class ChangeEveryField final : public ParameterVisitor {
 public:
  int fields = 0;
  void field(const char*, double& value, const ParameterInfo& info) override {
    ++fields;
    value = other(value, info.range, 0.5);
  }
  void field(const char*, int& value, const ParameterInfo& info) override {
    ++fields;
    value = static_cast<int>(other(value, info.range, 1.0));
  }
  void field(const char*, long& value, const ParameterInfo& info) override {
    ++fields;
    value = static_cast<long>(other(static_cast<double>(value), info.range, 1.0));
  }
  void field(const char*, bool& value, const ParameterInfo&) override {
    ++fields;
    value = !value;
  }
  void list(const char*, double* values, std::size_t n, const ParameterInfo& info) override {
    ++fields;
    for (std::size_t i = 0; i < n; ++i) values[i] = other(values[i], info.range, 0.5);
  }
  void list(const char*, int* values, std::size_t n, const ParameterInfo& info) override {
    ++fields;
    for (std::size_t i = 0; i < n; ++i) values[i] = static_cast<int>(other(values[i], info.range, 1.0));
  }
  void choice(const char*, int& value, const ChoiceNames& names, const ParameterInfo&) override {
    ++fields;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].second == value) {
        value = names[(i + 1) % names.size()].second;
        return;
      }
  }
  void begin_group(const char*, const char*) override {}
  void end_group() override {}

 private:
  static double other(double value, const ParameterRange& range, double step) {
    for (double candidate : {value + step, value - step, value * 0.5, (range.min + value) / 2})
      if (candidate != value && range.contains(candidate)) return candidate;
    FAIL("no other admissible value than " << value);
    return value;
  }
};

template <typename P>
void check_round_trip(const char* name) {
  INFO(name);
  const P defaults{};
  CHECK_NOTHROW(check_parameter_ranges(defaults));
  P changed = defaults;
  ChangeEveryField change;
  visit_parameters(changed, change);
  CHECK(change.fields > 0);
  const nlohmann::ordered_json written = parameters_to_json(changed);
  // Every leaf differs from the defaults' ...
  const auto before = flatten_to_dotted_keys(nlohmann::json(parameters_to_json(defaults)));
  const auto after = flatten_to_dotted_keys(nlohmann::json(written));
  REQUIRE(before.size() == after.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    INFO(after[i].first);
    CHECK(before[i].second != after[i].second);
  }
  // ... and reading the JSON into the defaults gives the changed struct back.
  P read = defaults;
  apply_parameters(read, nlohmann::json(written));
  CHECK(parameters_to_json(read) == written);
  // The described form holds the same values.
  const auto described = flatten_to_dotted_keys(nlohmann::json(parameters_to_json(changed, true)));
  CHECK(described.size() > after.size());
}

}  // namespace

TEST_CASE("parameter tables: every struct round-trips through JSON, every field changed",
          "[parameters]") {
  check_round_trip<KomoParameters>("KomoParameters");
  check_round_trip<RrtParameters>("RrtParameters");
  check_round_trip<ShortestPathParameters>("ShortestPathParameters");
  check_round_trip<BottleneckParameters>("BottleneckParameters");
  check_round_trip<WorldParameters>("WorldParameters");
  check_round_trip<ValidatorTolerances>("ValidatorTolerances");
  check_round_trip<Phase2Parameters>("Phase2Parameters");
  check_round_trip<SegmanParameters>("SegmanParameters");
  check_round_trip<HmapParameters>("HmapParameters");
  check_round_trip<LevitParameters>("LevitParameters");
  check_round_trip<PlanShorteningParameters>("PlanShorteningParameters");
  check_round_trip<MultiObjectParameters>("MultiObjectParameters");
}

TEST_CASE("parameter tables: a bad override names its dotted key", "[parameters]") {
  SegmanParameters p;
  const auto refused = [&p](const nlohmann::json& overrides, const std::string& key,
                            const std::string& problem) {
    try {
      apply_parameters(p, overrides);
      FAIL("accepted " << overrides.dump());
    } catch (const ParameterError& e) {
      CHECK(e.key() == key);
      CHECK_THAT(e.what(), Catch::Contains(problem));
    }
  };
  refused({{"komo", {{"no_such_field", 1}}}}, "komo.no_such_field", "unknown parameter");
  refused({{"komo", {{"max_evaluations", 1.5}}}}, "komo.max_evaluations", "must be an integer");
  refused({{"komo", {{"solver", "newton"}}}}, "komo.solver", "one of al, slsqp");
  refused({{"phase2", {{"reselection_discount", 0.0}}}}, "phase2.reselection_discount", "out of range");
  refused({{"subgoal_spacing", {0.1, 0.2}}}, "subgoal_spacing", "a list of 3 numbers");
  refused({{"komo", 3}}, "komo", "must be an object");
  // A refused override leaves the struct as it was.
  CHECK(parameters_to_json(p) == parameters_to_json(SegmanParameters{}));
  apply_parameters(p, nest_dotted_keys({{"komo.solver", "slsqp"}, {"max_restarts", 0}}));
  CHECK(p.komo.solver == KomoParameters::Solver::Slsqp);
  CHECK(p.max_restarts == 0);
}

TEST_CASE("parameter tables: --set values and dotted keys", "[parameters]") {
  CHECK(parse_set_value("slsqp") == nlohmann::json("slsqp"));
  CHECK(parse_set_value("3") == nlohmann::json(3));
  CHECK(parse_set_value("1e-3") == nlohmann::json(1e-3));
  CHECK(parse_set_value("false") == nlohmann::json(false));
  CHECK(parse_set_value("[0.5,0.2,0.1]") == nlohmann::json({0.5, 0.2, 0.1}));
  const nlohmann::json nested = nest_dotted_keys({{"a.b", 1}, {"a", {{"c", 2}}}});
  CHECK(nested == nlohmann::json({{"a", {{"b", 1}, {"c", 2}}}}));
  CHECK_THROWS_AS(nest_dotted_keys({{"a.", 1}}), ParameterError);
  CHECK_THROWS_AS(nest_dotted_keys({{"a", 1}, {"a.b", 2}}), ParameterError);
}

TEST_CASE("parameter tables: the multi-object scheme is set through each planner's parameters",
          "[parameters]") {
  // The order search is every planner's (goal_object_sequence.hpp): SeGMan's own parameters,
  // the baselines' through their SeGMan primitives.
  const auto& registry = PlannerRegistry::instance();
  CHECK(registry.make("segman")->multi_object_parameters().backtrack);
  const auto segman = registry.make("segman", nest_dotted_keys({{"multi_object.backtrack", false},
                                                               {"multi_object.placement_time_share", 0.5}}));
  CHECK_FALSE(segman->multi_object_parameters().backtrack);
  CHECK(segman->multi_object_parameters().placement_time_share == 0.5);
  CHECK(registry.make("hmap", nest_dotted_keys({{"phase1.multi_object.placements_per_object", 5}}))
            ->multi_object_parameters()
            .placements_per_object == 5);
  CHECK(registry.make("levit-random", nest_dotted_keys({{"primitives.multi_object.backtrack", false}}))
            ->multi_object_parameters()
            .backtrack == false);
  CHECK_THROWS_AS(registry.make("segman", nest_dotted_keys({{"multi_object.placement_time_share", 0.0}})),
                  ParameterError);
}
