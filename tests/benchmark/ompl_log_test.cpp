// The OMPL benchmark logs of a run folder (benchmark/ompl_log.hpp): their text, OMPL's own parser
// (ompl_benchmark_statistics, Debian's ompl-demos) building a database from a real protocol's
// logs, and `segman_bench table` on folders that are not run folders.
//
// The tests that need ompl_benchmark_statistics or sqlite3 print "SKIPPED: ..." and return when
// the tool is absent; CTest reports them as skipped (tests/CMakeLists.txt).
#include "bench_process.hpp"

#include "benchmark/ompl_log.hpp"
#include "benchmark/protocol.hpp"
#include "benchmark/run_record.hpp"
#include "manipulation_plan/plan_json.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

using namespace segman::benchmark;
using namespace segman::benchmark::testing;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// The lines of a planner's block: from its name line to its closing ".".
std::vector<std::string> planner_block(const std::vector<std::string>& log, const std::string& planner) {
  const auto start = std::find(log.begin(), log.end(), planner);
  REQUIRE(start != log.end());
  const auto end = std::find(start, log.end(), ".");
  REQUIRE(end != log.end());
  return {start, end};
}

RunRecord record(const std::string& task, const std::string& planner, int repeat, RunStatus status) {
  RunRecord r;
  r.run = {task, planner, repeat, static_cast<std::uint64_t>(1 + repeat)};
  r.paper_name = task == "corner" ? "Corner" : "Wall";
  r.category = "no-obstacle";
  r.status = status;
  r.time_s = 0.25 * (repeat + 1);
  r.wall_s = 0.5 * (repeat + 1);
  if (status == RunStatus::Solved || status == RunStatus::Invalid) r.pnp = 2;
  r.peak_rss_mib = 12.5;
  if (status != RunStatus::Solved) r.reason = "no";
  return r;
}

/// The full path of `program` on PATH, or "" when it is not there.
std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

/// Runs a shell command; its exit code, and its stdout+stderr in `output`.
int run_command(const std::string& command, std::string& output) {
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  REQUIRE(pipe != nullptr);
  output.clear();
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

TEST_CASE("OMPL log: one experiment per task, every run a row whatever its status", "[benchmark]") {
  TempDir dir;
  const fs::path run_dir = dir / "run";
  fs::create_directories(run_dir / "plans");
  // A solved run with its plan (two transits of 3 m and 4 m: solution length 7 m), one without.
  segman::Plan plan;
  plan.task = "corner";
  plan.planner = "segman";
  plan.segments.push_back({segman::Segment::Kind::Transit, "", segman::Vec2::Zero(),
                           {segman::Vec2(0, 0), segman::Vec2(3, 0)}});
  plan.segments.push_back({segman::Segment::Kind::Transfer, "obj", segman::Vec2(0.3, 0),
                           {segman::Vec2(3, 0), segman::Vec2(3, 4)}});
  segman::save_plan(plan, run_dir / "plans" / "corner-segman-r0-s1.json");
  std::vector<RunRecord> records{record("wall", "segman", 0, RunStatus::Solved),
                                 record("corner", "hmap", 2, RunStatus::Invalid),
                                 record("corner", "segman", 1, RunStatus::Failed),
                                 record("corner", "segman", 0, RunStatus::Solved),
                                 record("corner", "hmap", 0, RunStatus::Timeout),
                                 record("corner", "hmap", 1, RunStatus::Crashed)};
  records[3].plan_file = "plans/corner-segman-r0-s1.json";
  // A solved run of a runs.csv with the path columns: the log takes them from there.
  records[0].agent_path_m = 5.5;
  records[0].object_path_m = 2.0;
  records[0].obstacle_path_m = 1.25;
  records[0].agent_path_bound_m = 5.0;
  records[0].agent_path_ratio = 1.1;
  records[0].shortening_s = 0.002;
  records[0].profile = segman::TimeBreakdown{0.125, 0.0625, 0.03125, 0.004, 9, 7};
  write_runs_csv(run_dir / "runs.csv", records);
  const std::string corner_scene = (fs::path(SEGMAN_SCENES_DIR) / "corner.json").string();
  nlohmann::json manifest = nlohmann::json::parse(R"({"format_version": 1, "seed": 1,
      "seed_rule": "seed = base seed + repeat", "repeats": 3, "timeout_s": 1000.0, "shard": "1/1",
      "planners": ["segman", "hmap"], "runs": 12,
      "git_commit": "0123456789abcdef0123456789abcdef01234567", "git_dirty": false,
      "compiler": "GNU 12.2.0", "build_type": "Release",
      "machine": {"hostname": "test host", "cores": 2, "cpu_model": "Test CPU"},
      "start_time": "2026-01-02T03:04:05+0000", "resumes": [
        {"git_commit": "fedcba9876543210fedcba9876543210fedcba98", "git_dirty": true}]})");
  manifest["tasks"] = {{{"task", "corner"}, {"scene_file", corner_scene}},
                       {{"task", "wall"}, {"scene_file", (fs::path(SEGMAN_SCENES_DIR) / "wall.json").string()}}};
  { std::ofstream(run_dir / "manifest.json") << manifest.dump(); }
  build_tables({run_dir}, std::nullopt, "");

  REQUIRE(fs::is_regular_file(run_dir / "logs" / "ompl" / "wall.log"));
  const auto log = lines_of(read_text(run_dir / "logs" / "ompl" / "corner.log"));
  REQUIRE(log.size() > 20);
  CHECK(log[0] == "segman-bench version 0123456");
  CHECK(log[1] == "Experiment corner");
  CHECK(log[2] == "Running on test_host");  // one word: the parser takes the last one
  CHECK(log[3] == "Starting at 2026-01-02T03:04:05+0000");
  CHECK(log[4] == "<<<|");
  const auto has = [&log](const std::string& line) {
    return std::find(log.begin(), log.end(), line) != log.end();
  };
  CHECK(has("scene file = " + corner_scene));
  CHECK(has("commit = 0123456789abcdef0123456789abcdef01234567"));
  CHECK(has("CPU model = Test CPU"));
  CHECK(has("1 is the random seed"));
  CHECK(has("1000 seconds per run"));
  CHECK(has("inf MB per run"));
  CHECK(has("3 runs per planner"));
  CHECK(has("1 enum type"));
  CHECK(has("status|solved|failed|timeout|crashed|invalid"));
  CHECK(has("2 planners"));
  // The manifest's planner order, not the order the rows were written in.
  CHECK(std::find(log.begin(), log.end(), "segman") < std::find(log.begin(), log.end(), "hmap"));
  CHECK(log.back() == ".");

  const auto segman = planner_block(log, "segman");
  const auto properties = std::find(segman.begin(), segman.end(), "26 properties for each run");
  REQUIRE(properties != segman.end());
  CHECK(std::vector<std::string>(properties + 1, properties + 27) ==
        std::vector<std::string>{"time REAL", "solved BOOLEAN", "status ENUM", "pnp INTEGER",
                                 "memory REAL", "solution length REAL", "wall time REAL",
                                 "seed INTEGER", "repeat INTEGER", "object path length REAL",
                                 "obstacle path length REAL", "path length ratio REAL",
                                 "simplification time REAL", "optimizer time REAL",
                                 "rrt time REAL", "validation time REAL", "validator time REAL",
                                 "solver runs INTEGER", "feasible solver runs INTEGER",
                                 "refused penetrating carries INTEGER",
                                 "refused without free grasp INTEGER",
                                 "refused unreachable grasps INTEGER",
                                 "contact exits INTEGER", "wall clearance REAL",
                                 "body clearance REAL", "execution duration REAL"});
  CHECK(std::find(segman.begin(), properties,
                  "commit = 0123456789abcdef0123456789abcdef01234567, "
                  "fedcba9876543210fedcba9876543210fedcba98-dirty") != properties);
  REQUIRE(properties[27] == "2 runs");
  // Runs in repeat order; status is the enum's index; empty fields where there is no value. The
  // solved run's row has no path columns: its solution length is its plan file's, 3 + 4 m.
  CHECK(properties[28] == "0.250000; 1; 0; 2; 12.5; 7.0000; 0.500000; 1; 0; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ");
  CHECK(properties[29] == "0.500000; 0; 1; ; 12.5; ; 1.000000; 2; 1; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ");

  const auto hmap = planner_block(log, "hmap");
  const auto runs = std::find(hmap.begin(), hmap.end(), "3 runs");
  REQUIRE(hmap.end() - runs == 4);
  CHECK(runs[1] == "0.250000; 0; 2; ; 12.5; ; 0.500000; 1; 0; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ");   // timeout
  CHECK(runs[2] == "0.500000; 0; 3; ; 12.5; ; 1.000000; 2; 1; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ");   // crashed
  CHECK(runs[3] == "0.750000; 0; 4; 2; 12.5; ; 1.500000; 3; 2; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ; ");  // invalid: no length

  // The run with path columns (Wall), from runs.csv as written and read back.
  const auto wall = lines_of(read_text(run_dir / "logs" / "ompl" / "wall.log"));
  CHECK(std::find(wall.begin(), wall.end(),
                  "0.250000; 1; 0; 2; 12.5; 5.5000; 0.500000; 1; 0; 2.0000; 1.2500; 1.1000; 0.002000; "
                  "0.125000; 0.062500; 0.031250; 0.004000; 9; 7; 0; 0; 0; 0; ; ; ; ") !=
        wall.end());
}

TEST_CASE("OMPL log: without a manifest the unknown facts say so", "[benchmark]") {
  TempDir dir;
  write_runs_csv(dir / "runs.csv", {record("corner", "segman", 0, RunStatus::Failed)});
  build_tables({dir.path()}, std::nullopt, "");
  const auto log = lines_of(read_text(dir / "logs" / "ompl" / "corner.log"));
  REQUIRE(log.size() > 10);
  CHECK(log[0] == "segman-bench version unknown");
  CHECK(std::find(log.begin(), log.end(), "nan seconds per run") != log.end());
  CHECK(std::find(log.begin(), log.end(), "1 planners") != log.end());
}

TEST_CASE("OMPL log: ompl_benchmark_statistics puts every run of a protocol in the database",
          "[benchmark]") {
  const std::string statistics = find_on_path("ompl_benchmark_statistics");
  const std::string sqlite = find_on_path("sqlite3");
  if (statistics.empty() || sqlite.empty()) {
    WARN("SKIPPED: " << (statistics.empty() ? "ompl_benchmark_statistics (Debian's ompl-demos)"
                                            : "sqlite3")
                     << " is not installed; tools/setup-debian.sh installs it");
    return;
  }
  TempDir tmp;
  const fs::path run = tmp / "run";
  // Every status a run can end with: solved (segman), failed, crashed, timeout, invalid.
  const BenchResult result =
      run_bench({"--tasks", "corner,wall-easy", "--planner",
                 "segman,diag-fail,diag-crash,diag-hang,diag-invalid", "--repeats", "2",
                 "--timeout", "2", "--jobs", "2", "--no-plots", "--out", run.string()},
                tmp.path());
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  const auto records = read_runs_csv(run / "runs.csv").records;
  REQUIRE(records.size() == 20);

  const fs::path db = tmp / "benchmark.db";
  std::string output;
  const int code = run_command(shell_quote(statistics) + " -d " + shell_quote(db.string()) + " " +
                                   shell_quote((run / "logs/ompl/corner.log").string()) + " " +
                                   shell_quote((run / "logs/ompl/wall-easy.log").string()),
                               output);
  INFO(output);
  REQUIRE(code == 0);
  CHECK(output.find("Traceback") == std::string::npos);

  REQUIRE(run_command(shell_quote(sqlite) + " -batch -noheader -separator '|' " +
                          shell_quote(db.string()) +
                          " 'SELECT e.name, p.name, r.repeat, r.seed, r.status, r.solved, r.time, "
                          "r.pnp FROM runs r JOIN experiments e ON r.experimentid = e.id JOIN "
                          "plannerConfigs p ON r.plannerid = p.id'",
                      output) == 0);
  using Key = std::tuple<std::string, std::string, int>;
  std::map<Key, std::vector<std::string>> rows;
  for (const auto& line : lines_of(output)) {
    std::vector<std::string> fields;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, '|');) fields.push_back(f);
    while (fields.size() < 8) fields.emplace_back();  // a trailing NULL pnp
    rows[{fields[0], fields[1], std::stoi(fields[2])}] = fields;
  }
  CHECK(rows.size() == records.size());
  std::map<RunStatus, int> statuses;
  for (const auto& r : records) {
    const auto row = rows.find({r.run.task, r.run.planner, r.run.repeat});
    INFO(r.run.task << " " << r.run.planner << " repeat " << r.run.repeat);
    REQUIRE(row != rows.end());
    const auto& f = row->second;
    CHECK(f[3] == std::to_string(r.run.seed));
    CHECK(f[4] == std::to_string(static_cast<int>(r.status)));
    CHECK(f[5] == (r.status == RunStatus::Solved ? "1" : "0"));
    CHECK(std::stod(f[6]) == Approx(r.time_s).margin(1e-6));
    CHECK(f[7] == (r.pnp ? std::to_string(*r.pnp) : ""));
    ++statuses[r.status];
  }
  CHECK(statuses.size() == 5);  // the protocol above ended runs in every way

  // The time breakdown reaches the database as columns of its own, for every run that reported
  // one (not the crashed and cut-off runs).
  const auto reported = std::count_if(records.begin(), records.end(),
                                      [](const RunRecord& r) { return r.profile.has_value(); });
  CHECK(reported > 0);
  REQUIRE(run_command(shell_quote(sqlite) + " -batch -noheader " + shell_quote(db.string()) +
                          " 'SELECT COUNT(*) FROM runs WHERE solver_runs IS NOT NULL AND "
                          "feasible_solver_runs <= solver_runs AND optimizer_time <= time AND "
                          "rrt_time IS NOT NULL AND validation_time IS NOT NULL AND "
                          "validator_time IS NOT NULL'",
                      output) == 0);
  CHECK(output == std::to_string(reported) + "\n");

  REQUIRE(run_command(shell_quote(sqlite) + " -batch -noheader -separator '|' " +
                          shell_quote(db.string()) +
                          " \"SELECT value, description FROM enums WHERE name = 'status' ORDER BY value\"",
                      output) == 0);
  CHECK(output == "0|solved\n1|failed\n2|timeout\n3|crashed\n4|invalid\n");
}

TEST_CASE("table CLI: a folder without runs.csv, or a malformed one, is exit 2 naming the file",
          "[benchmark]") {
  TempDir tmp;
  const fs::path folder = tmp / "folder";
  fs::create_directory(folder);
  const auto rejected = [&tmp, &folder](const std::string& what) {
    const BenchResult result = run_bench({"table", folder.string()}, tmp.path());
    INFO(what << ": " << result.err);
    CHECK(result.exit_code == 2);
    CHECK(line_count(tmp / "stderr.txt") == 1);
    CHECK_THAT(result.err, Catch::Contains((folder / "runs.csv").string()));
    CHECK(result.out.empty());
    CHECK_FALSE(fs::exists(folder / "logs"));
    return result.err;
  };
  CHECK_THAT(rejected("no runs.csv"), Catch::Contains("no runs.csv"));
  { std::ofstream(folder / "runs.csv") << ""; }
  CHECK_THAT(rejected("empty"), Catch::Contains("no header line"));
  { std::ofstream(folder / "runs.csv") << "name,value\nx,1\n"; }
  CHECK_THAT(rejected("another CSV"), Catch::Contains("missing column"));
  write_runs_csv(folder / "runs.csv", {record("corner", "segman", 0, RunStatus::Solved)});
  { std::ofstream(folder / "runs.csv", std::ios::app) << "corner,Corner,no-obstacle,segman,1,2,great,1,1,,1,,,,,,,,,,,,,,,,,,,,,\n"; }
  CHECK_THAT(rejected("a bad status"), Catch::Contains("line 3 status"));
  { std::ofstream(folder / "runs.csv", std::ios::app) << "corner,too,few\n"; }
  CHECK_THAT(rejected("a short row"), Catch::Contains("fields"));
}
