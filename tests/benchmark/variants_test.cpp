// Planner variants and parameters on the command line (benchmark/planner_variant.hpp): a bad
// --set or --params is one line naming the key, exit 2; a variant equal to the defaults plans as
// the default planner, seed by seed; a variant is a planner of its own in runs.csv, the manifest
// and the OMPL logs; --resume refuses a folder whose scenes changed; --reproduce reruns one.
#include "bench_process.hpp"

#include "benchmark/planner_variant.hpp"
#include "benchmark/run_record.hpp"
#include "benchmark/single_run.hpp"
#include "manipulation_plan/plan_json.hpp"
#include "scene/input_error.hpp"
#include "world/scene_check.hpp"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>

using namespace segman;
using namespace segman::benchmark;
using namespace segman::benchmark::testing;

namespace {

/// The error of a run that must fail on its input: exit 2 and exactly one line.
std::string bad_input_line(const BenchResult& result) {
  CHECK(result.exit_code == 2);
  CHECK(std::count(result.err.begin(), result.err.end(), '\n') == 1);
  return result.err;
}

/// A plan's JSON without what differs between two runs of the same plan (who, how long).
nlohmann::json plan_content(const Plan& plan) {
  nlohmann::json j = plan_to_json(plan);
  j.erase("planner");
  j.erase("planning_time_s");
  return j;
}

}  // namespace

TEST_CASE("variants: a bad --set or --params is one line naming the key, exit 2",
          "[benchmark][parameters]") {
  TempDir tmp;
  const auto single = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{"--scene", "corner"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_bench(args, tmp.path());
  };
  std::string err = bad_input_line(single({"--set", "komo.no_such_field=1"}));
  CHECK_THAT(err, Catch::Contains("--set: komo.no_such_field: unknown parameter"));
  err = bad_input_line(single({"--set", "komo.max_evaluations=abc"}));
  CHECK_THAT(err, Catch::Contains("komo.max_evaluations: must be an integer"));
  err = bad_input_line(single({"--set", "phase2.reselection_discount=2"}));
  CHECK_THAT(err, Catch::Contains("phase2.reselection_discount: '2' is out of range ((0, 1])"));
  err = bad_input_line(single({"--set", "komo.solver"}));
  CHECK_THAT(err, Catch::Contains("is not KEY=VALUE"));
  err = bad_input_line(single({"--planner", "x=segman[komo.solver=newton]"}));
  CHECK_THAT(err, Catch::Contains("komo.solver: must be one of al, slsqp"));

  const fs::path file = tmp / "params.json";
  std::ofstream(file) << R"({"komo": {"solver": "slsqp"}, "phase2.max_expansions": -1})";
  err = bad_input_line(single({"--params", file.string()}));
  CHECK_THAT(err, Catch::Contains(file.string() + ": phase2.max_expansions: '-1' is out of range"));

  // The protocol checks before it creates its folder.
  err = bad_input_line(run_bench({"--tasks", "corner", "--set", "shortening.nope=true", "--out",
                                  (tmp / "run").string()},
                                 tmp.path()));
  CHECK_THAT(err, Catch::Contains("shortening.nope: unknown parameter"));
  CHECK_FALSE(fs::exists(tmp / "run"));
}

TEST_CASE("variants: a variant equal to the defaults gives the default planner's plans",
          "[benchmark][parameters]") {
  // Overrides that restate defaults (of SeGMan, of the optimizer, of Phase II, of shortening).
  const auto variants = parse_planner_list(
      "segman,same=segman[komo.solver=al,max_restarts=8,phase2.log_scoring=occupancy,"
      "subgoal_policy=adaptive,shortening.enabled=true]");
  REQUIRE(variants.size() == 2);
  ConfiguredPlanner plain = configure_planner(variants[0]);
  ConfiguredPlanner same = configure_planner(variants[1]);
  CHECK(plain.parameters == same.parameters);
  for (const char* task : {"corner", "two-blocks"}) {
    const Scene scene = load_task_scene(fs::path("scenes") / (std::string(task) + ".json"));
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      INFO(task << " seed " << seed);
      const SingleRunResult a = plan_once(scene, *plain.planner, "segman", seed, 0.0, plain.shortening);
      const SingleRunResult b = plan_once(scene, *same.planner, "same", seed, 0.0, same.shortening);
      REQUIRE(a.status == RunStatus::Solved);
      REQUIRE(b.status == RunStatus::Solved);
      CHECK(plan_content(*a.plan) == plan_content(*b.plan));
    }
  }
  // A real override changes the parameters.
  CHECK(configure_planner(parse_planner_list("s=segman[komo.solver=slsqp]").front()).parameters !=
        plain.parameters);
}

TEST_CASE("variants: each variant is a planner of the protocol and the manifest reproduces it",
          "[benchmark][parameters][manifest]") {
  TempDir tmp;
  const fs::path scene = tmp / "corner.json";
  fs::copy_file("scenes/corner.json", scene);
  const fs::path run = tmp / "run";
  const BenchResult first =
      run_bench({"--tasks", scene.string(), "--repeats", "1", "--jobs", "1", "--no-plots",
                 "--planner", "segman,corner-slsqp=segman[komo.solver=slsqp]", "--out",
                 run.string()},
                tmp.path());
  INFO(first.err);
  REQUIRE(first.exit_code == 0);
  const auto records = read_runs_csv(run / "runs.csv").records;
  REQUIRE(records.size() == 2);
  CHECK(records[0].run.planner == "segman");
  CHECK(records[1].run.planner == "corner-slsqp");
  CHECK(records[1].status == RunStatus::Solved);

  // The manifest: every variant's parameters; scenes relative, with their hashes.
  const auto manifest = nlohmann::json::parse(read_text(run / "manifest.json"));
  const auto& variants = manifest.at("planner_variants");
  REQUIRE(variants.size() == 2);
  CHECK(variants[1].at("parameters").at("komo").at("solver") == "slsqp");
  CHECK(variants[0].at("parameters").at("komo").at("solver") == "al");
  const auto& task = manifest.at("tasks").at(0);
  CHECK(task.at("scene_file") == "../corner.json");
  CHECK(task.at("scene_root") == "run_folder");
  CHECK(task.at("sha256").get<std::string>().size() == 64);
  CHECK(manifest.at("rules").at("validator_tolerances").at("penetration") == 1e-3);
  CHECK(manifest.at("build").at("libraries").contains("ompl"));
  // No absolute path written by the benchmark: the command line's absolute paths (the scene and
  // the run folder here) are recorded relative to the working folder the run started in.
  for (const auto& t : manifest.at("tasks")) CHECK(t.at("scene_file").get<std::string>()[0] != '/');
  for (const auto& a : manifest.at("argv")) CHECK(a.get<std::string>()[0] != '/');
  CHECK_THAT(manifest.at("command_line").get<std::string>(),
             !Catch::Contains(" /") && Catch::EndsWith("/run"));

  // The OMPL log lists every parameter of each variant, and how to replay it.
  const std::string log = read_text(run / "logs" / "ompl" / "corner.log");
  CHECK_THAT(log, Catch::Contains("komo.solver = slsqp"));
  CHECK_THAT(log, Catch::Contains("komo.solver = al"));
  CHECK_THAT(log, Catch::Contains("phase2.max_expansions = 50"));
  CHECK_THAT(log, Catch::Contains("--planner corner-slsqp=segman --set komo.solver=\"slsqp\""));

  // --reproduce: the same runs into a new folder.
  const BenchResult again = run_bench(
      {"--reproduce", run.string(), "--out", (tmp / "again").string(), "--no-plots", "--jobs", "1"},
      tmp.path());
  INFO(again.err);
  REQUIRE(again.exit_code == 0);
  const auto repeated = read_runs_csv(tmp / "again" / "runs.csv").records;
  REQUIRE(repeated.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(repeated[i].run.key() == records[i].run.key());
    CHECK(repeated[i].pnp == records[i].pnp);
  }

  // A changed scene: --resume and --reproduce refuse the folder, naming the task's hash.
  std::ofstream(scene, std::ios::app) << "\n";
  std::string err = bad_input_line(run_bench({"--resume", run.string()}, tmp.path()));
  CHECK_THAT(err, Catch::Contains("tasks[0].sha256"));
  CHECK_THAT(err, Catch::Contains("changed since the protocol started"));
  err = bad_input_line(run_bench({"--reproduce", run.string(), "--out", (tmp / "third").string()},
                                 tmp.path()));
  CHECK_THAT(err, Catch::Contains("tasks[0].sha256"));
}
