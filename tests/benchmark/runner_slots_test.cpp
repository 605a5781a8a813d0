// The runner keeps --jobs runs in flight: a slot freed by an ended run is filled at once, not
// when the next run ends or the progress refresh wakes the loop. Driven by a stand-in executable
// (a shell script) whose seed-1 run sleeps while the others exit at once.
#include "bench_process.hpp"

#include "benchmark/progress.hpp"
#include "benchmark/protocol_runner.hpp"
#include "benchmark/run_record.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <map>
#include <vector>

using namespace segman::benchmark;
using namespace segman::benchmark::testing;

TEST_CASE("runner: a slot freed by an ended run is filled before the runner waits again",
          "[benchmark]") {
  TempDir tmp;
  const fs::path script = tmp / "stand-in.sh";
  {
    // Arguments: --scene F --planner P --seed S ...; seed 1 sleeps, every other run ends at once
    // (without a run report: the runner records it as crashed, which is all this test needs).
    std::ofstream out(script);
    out << "#!/bin/sh\n[ \"$6\" = 1 ] && sleep 4\nexit 0\n";
  }
  fs::permissions(script, fs::perms::owner_all);
  const fs::path run_dir = tmp / "run";
  fs::create_directories(run_dir / "plans");
  fs::create_directories(run_dir / "logs");

  RunnerOptions options;
  options.executable = script;
  options.run_dir = run_dir;
  options.jobs = 2;
  options.timeout_s = 60.0;
  // With the slot left empty, each quick run would wait for this refresh: the six after the
  // first would need 6 s, and the sleeping run (4 s) would be recorded before some of them.
  options.progress_refresh_s = 1.0;
  std::map<std::string, TaskInfo> tasks{{"t", TaskInfo{"t", tmp / "t.json", {}}}};
  std::vector<RunSpec> pending;
  for (int r = 0; r < 7; ++r)
    pending.push_back(RunSpec{"t", "p", r, seed_for_repeat(1, r)});
  REQUIRE(pending.front().seed == 1);

  std::FILE* sink_null = std::fopen("/dev/null", "w");
  REQUIRE(sink_null != nullptr);
  {
    RunsCsvWriter sink(run_dir / "runs.csv");
    ProgressReporter progress(sink_null, false, 7, 0, 0);
    const RunnerSummary summary = ProtocolRunner(options, tasks).run(pending, sink, progress);
    CHECK(summary.recorded == 7);
  }
  std::fclose(sink_null);

  // The six quick runs went through the second slot while the first one slept: recorded first.
  const auto records = read_runs_csv(run_dir / "runs.csv").records;
  REQUIRE(records.size() == 7);
  CHECK(records.back().run.seed == 1);
  for (std::size_t i = 0; i + 1 < records.size(); ++i) CHECK(records[i].run.seed != 1);
}
