// External planners through the protocol (lib/benchmark/external_planner.hpp): their plans are
// validated like the built-in planners', and hostile ones (tests/data/external/) each end as one
// row with its status and a one-line reason, leaving no process behind.
#include "bench_process.hpp"

#include "benchmark/external_planner.hpp"
#include "benchmark/run_record.hpp"

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>

using namespace segman::benchmark;
using namespace segman::benchmark::testing;

namespace {

const std::string kData = "tests/data/external/";

std::map<std::string, RunRecord> rows_by_planner(const fs::path& run_dir) {
  std::map<std::string, RunRecord> rows;
  for (auto& r : read_runs_csv(run_dir / "runs.csv").records) rows[r.run.planner] = r;
  return rows;
}

std::map<std::string, RunRecord> rows_by_task(const fs::path& run_dir) {
  std::map<std::string, RunRecord> rows;
  for (auto& r : read_runs_csv(run_dir / "runs.csv").records) rows[r.run.task] = r;
  return rows;
}

/// Whether process `pid` is gone (or a zombie: it runs no more).
bool process_gone(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return true;
  const auto paren = text.rfind(')');
  return paren != std::string::npos && paren + 2 < text.size() && text[paren + 2] == 'Z';
}

/// Waits (a few seconds at most) for `pid` to be gone: SIGKILL is immediate, its reaping by init
/// is not.
bool becomes_gone(pid_t pid) {
  for (int i = 0; i < 50 && !process_gone(pid); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  return process_gone(pid);
}

pid_t read_pid(const fs::path& file) {
  std::ifstream in(file);
  pid_t pid = 0;
  in >> pid;
  return pid;
}

void write_json(const fs::path& file, const nlohmann::json& json) { std::ofstream(file) << json.dump(2); }

}  // namespace

TEST_CASE("external planner: a claimed plan is validated like a built-in planner's", "[benchmark][external]") {
  TempDir tmp;
  const fs::path out = tmp / "run";
  // The stored plan solves corner; on wall-easy it is a plan for another scene.
  const BenchResult r = run_bench(
      {"--tasks", "corner,wall-easy", "--planner",
       "exec:replay=" + kData + "replay.sh tests/data/hostile/plan-for-corner.json", "--repeats", "1",
       "--timeout", "30", "--jobs", "2", "--no-plots", "--out", out.string()},
      tmp.path());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::map<std::string, RunRecord> rows;
  for (auto& row : read_runs_csv(out / "runs.csv").records) rows[row.run.task] = row;
  REQUIRE(rows.size() == 2);
  CHECK(rows["corner"].status == RunStatus::Solved);
  CHECK(rows["corner"].reason.empty());
  CHECK(rows["corner"].pnp.has_value());
  CHECK(rows["corner"].agent_path_m.has_value());
  CHECK(fs::is_regular_file(out / rows["corner"].plan_file));
  CHECK(rows["wall-easy"].status == RunStatus::Invalid);
  CHECK_THAT(rows["wall-easy"].reason, Catch::Contains("runner's re-validation: plan rejected"));
  // Rows like any other: the table and the OMPL logs name the planner.
  CHECK_THAT(read_text(out / "table.md"), Catch::Contains("replay"));
  CHECK_THAT(read_text(out / "logs/ompl/corner.log"), Catch::Contains("replay"));
  // The manifest records the definition, so that a resume runs the same command.
  const auto manifest = nlohmann::json::parse(read_text(out / "manifest.json"));
  REQUIRE(manifest["external_planners"].size() == 1);
  CHECK(manifest["external_planners"][0]["name"] == "replay");
  CHECK(manifest["external_planners"][0]["command"] ==
        kData + "replay.sh tests/data/hostile/plan-for-corner.json");
  // The working folder (the checkout, where the test runs) relative to the checkout: a committed
  // manifest names no machine's absolute path.
  CHECK(manifest["external_planners"][0]["working_dir"] == ".");
  CHECK(manifest["external_planners"][0]["working_dir_root"] == "checkout");
  CHECK(manifest["external_planners"][0]["scene_format"] == "json");
}

TEST_CASE("external planner: --scene-format rai gives it the rai file export-rai writes", "[benchmark][external][rai]") {
  TempDir tmp;
  const fs::path out = tmp / "run";
  // The script gives up, naming the scene file it got and that file's first line. Corner can be
  // written as rai; the multi-object scene's goal objects do not pair with their goals by number
  // as rai files pair them (rai_export.hpp), so its planner gets the JSON.
  const std::string unpaired = "scenes/multi-object/grid-000.json";
  const BenchResult r = run_bench({"--tasks", "corner," + unpaired, "--planner",
                                   "exec:which=" + kData + "which-scene.sh", "--scene-format", "rai",
                                   "--repeats", "1", "--timeout", "30", "--jobs", "1", "--no-plots",
                                   "--out", out.string()},
                                  tmp.path());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  auto rows = rows_by_task(out);
  REQUIRE(rows.size() == 2);
  CHECK(rows["corner"].status == RunStatus::Failed);
  CHECK(rows["corner"].reason == "corner.g: # corner (Corner, no-obstacle), written by segman_bench export-rai");
  CHECK(fs::is_regular_file(out / "rai" / "corner.g"));
  std::string task;
  for (const auto& [name, row] : rows)
    if (name != "corner") task = name;
  INFO(task);
  CHECK(rows[task].status == RunStatus::Failed);
  CHECK(rows[task].reason == "grid-000.json: {");
  const auto manifest = nlohmann::json::parse(read_text(out / "manifest.json"));
  CHECK(manifest["external_planners"][0]["scene_format"] == "rai");

  // The same from a planners file; a format it does not know is a one-line error.
  write_json(tmp / "planners.json",
             {{"planners", {{{"name", "which"}, {"command", (fs::current_path() / kData / "which-scene.sh").string()},
                             {"scene_format", "rai"}}}}});
  const BenchResult f = run_bench({"--tasks", "wall", "--planners", (tmp / "planners.json").string(), "--planner",
                                   "which", "--repeats", "1", "--jobs", "1", "--no-plots", "--out",
                                   (tmp / "run2").string()},
                                  tmp.path());
  INFO(f.err);
  REQUIRE(f.exit_code == 0);
  const auto row = read_runs_csv(tmp / "run2" / "runs.csv").records;
  REQUIRE(row.size() == 1);
  CHECK(row[0].reason == "wall.g: # wall (Wall, no-obstacle), written by segman_bench export-rai");
  write_json(tmp / "bad.json", {{"planners", {{{"name", "x"}, {"command", "true"}, {"scene_format", "urdf"}}}}});
  const BenchResult bad = run_bench({"--tasks", "corner", "--planners", (tmp / "bad.json").string(), "--planner", "x"},
                                    tmp.path());
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("planners[0].scene_format: 'urdf' is not a scene format (json or rai)"));
  const BenchResult alone = run_bench({"--tasks", "corner", "--planner", "segman", "--scene-format", "rai"}, tmp.path());
  CHECK(alone.exit_code == 2);
  CHECK_THAT(alone.err, Catch::Contains("--scene-format: applies to the exec:NAME=COMMAND planner"));
}

TEST_CASE("external planner: hostile planners each get a status and a one-line reason", "[benchmark][external]") {
  TempDir tmp;
  const fs::path out = tmp / "run";
  const fs::path source = fs::current_path();
  // The planners file lives elsewhere: its working_dir is relative to it.
  write_json(tmp / "planners.json",
             {{"planners",
               {{{"name", "hang"},
                 {"command", kData + "hang.sh"},
                 {"working_dir", fs::relative(source, tmp.path()).string()},
                 {"environment", {{"PID_FILE", (tmp / "hang.pid").string()}}}},
                {{"name", "crash"}, {"command", (source / kData / "crash.sh").string()}},
                {{"name", "garbage"}, {"command", (source / kData / "garbage.sh").string()}},
                {{"name", "big"}, {"command", (source / kData / "big.sh").string()}},
                {{"name", "leave-child"},
                 {"command", (source / kData / "leave-child.sh").string()},
                 {"description", "exits 1 and leaves a sleep running"},
                 {"environment", {{"PID_FILE", (tmp / "child.pid").string()}}}}}}});
  const BenchResult r = run_bench({"--tasks", "corner", "--planners", (tmp / "planners.json").string(),
                                   "--planner", "hang,crash,garbage,big,leave-child", "--repeats", "1",
                                   "--timeout", "2", "--jobs", "2", "--no-plots", "--out", out.string()},
                                  tmp.path());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  auto rows = rows_by_planner(out);
  REQUIRE(rows.size() == 5);
  for (const auto& [planner, row] : rows) {
    INFO(planner << ": " << row.reason);
    CHECK(row.reason.find('\n') == std::string::npos);
    CHECK(!row.reason.empty());
  }
  CHECK(rows["hang"].status == RunStatus::Timeout);
  CHECK(rows["crash"].status == RunStatus::Crashed);
  // Killed by SIGSEGV, seen as the signal or as the shell's exit code 128 + 11.
  CHECK_THAT(rows["crash"].reason, Catch::Contains("SIGSEGV"));
  CHECK_THAT(read_text(out / "logs" / (rows["crash"].run.stem() + ".log")), Catch::Contains("about to crash"));
  CHECK(rows["garbage"].status == RunStatus::Invalid);
  CHECK_THAT(rows["garbage"].reason, Catch::Contains("unreadable plan"));
  CHECK(rows["big"].status == RunStatus::Invalid);
  CHECK_THAT(rows["big"].reason, Catch::Contains("unreadable plan"));
  // The file size cap stopped the writer at 64 MiB of the 1 GB.
  CHECK(fs::file_size(out / rows["big"].plan_file) == ExternalPlannerParameters{}.max_file_bytes);
  CHECK(rows["leave-child"].status == RunStatus::Failed);
  CHECK(rows["leave-child"].reason == "no plan, but my helper keeps running");
  // Nothing is left running: the hang that ignored SIGTERM, the helper left behind.
  for (const char* file : {"hang.pid", "child.pid"}) {
    INFO(file);
    const pid_t pid = read_pid(tmp / file);
    REQUIRE(pid > 0);
    CHECK(becomes_gone(pid));
  }
  // Each run's output is in its log.
  CHECK_THAT(read_text(out / "logs" / (rows["big"].run.stem() + ".log")), Catch::Contains("wrote what I could"));
  // The folder is consistent: the tables rebuild from runs.csv.
  const BenchResult table = run_bench({"table", out.string()}, tmp.path());
  CHECK(table.exit_code == 0);
}

TEST_CASE("external planner: an interrupted hanging run is stopped and --resume runs it", "[benchmark][external]") {
  TempDir tmp;
  const fs::path out = tmp / "run";
  const fs::path marker = tmp / "hang-while";
  std::ofstream(marker) << "hang\n";
  write_json(tmp / "planners.json",
             {{"planners",
               {{{"name", "hang"},
                 {"command", (fs::current_path() / kData / "hang.sh").string()},
                 {"environment",
                  {{"PID_FILE", (tmp / "hang.pid").string()}, {"HANG_WHILE", marker.string()}}}}}}});
  BenchProcess runner({"--tasks", "corner", "--planners", (tmp / "planners.json").string(), "--planner",
                       "hang", "--repeats", "1", "--timeout", "60", "--jobs", "1", "--no-plots", "--out",
                       out.string()},
                      tmp.path());
  for (int i = 0; i < 600 && read_pid(tmp / "hang.pid") == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const pid_t pid = read_pid(tmp / "hang.pid");
  REQUIRE(pid > 0);
  runner.signal(SIGINT);
  CHECK(runner.wait() == 128 + SIGINT);
  CHECK(becomes_gone(pid));
  CHECK(read_runs_csv(out / "runs.csv").records.empty());

  fs::remove(marker);  // the planner now gives up at once
  const BenchResult resumed = run_bench({"--resume", out.string(), "--no-plots"}, tmp.path());
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  const auto rows = read_runs_csv(out / "runs.csv").records;
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].status == RunStatus::Failed);
  CHECK(rows[0].reason == "stopped hanging");
}

TEST_CASE("external planner: bad definitions are one-line errors, exit code 2", "[benchmark][external]") {
  TempDir tmp;
  const auto expect_error = [&](const std::vector<std::string>& args, const std::string& message) {
    const BenchResult r = run_bench(args, tmp.path());
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(message));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  };
  expect_error({"--tasks", "corner", "--planner", "exec:a/b=true"}, "may hold only letters");
  expect_error({"--tasks", "corner", "--planner", "exec:x"}, "is not exec:NAME=COMMAND");
  expect_error({"--tasks", "corner", "--planner", "exec:all=true"}, "is reserved");
  expect_error({"--tasks", "corner", "--planner", "exec:segman=true"}, "has the name of a built-in planner");
  expect_error({"--scene", "corner", "--planner", "exec:x=true"}, "runs in the protocol");
  write_json(tmp / "typo.json", {{"planners", {{{"name", "x"}, {"comand", "true"}}}}});
  expect_error({"--tasks", "corner", "--planners", (tmp / "typo.json").string(), "--planner", "x"},
               "planners[0].comand: unknown key");
  write_json(tmp / "twice.json", {{"planners", {{{"name", "x"}, {"command", "true"}},
                                                {{"name", "x"}, {"command", "false"}}}}});
  expect_error({"--tasks", "corner", "--planners", (tmp / "twice.json").string(), "--planner", "x"},
               "planners[1].name: 'x' is defined twice");
  write_json(tmp / "ok.json", {{"planners", {{{"name", "x"}, {"command", "true"}}}}});
  expect_error({"--tasks", "corner", "--planners", (tmp / "ok.json").string(), "--planner", "y"},
               "unknown planner 'y'");
}
