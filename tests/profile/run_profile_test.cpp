// The run profile's clocks (profile/run_profile.hpp): a scoped timer adds its scope's time, an
// inner timer of a clock already open adds nothing, and a reset starts from zero.
#include "profile/run_profile.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

using namespace segman;

namespace {

void wait_briefly() { std::this_thread::sleep_for(std::chrono::milliseconds(2)); }

}  // namespace

TEST_CASE("run profile: a timer adds its scope, a nested one of the same clock does not",
          "[profile]") {
  reset_run_profile();
  {
    const ScopedTimer outer(&RunProfile::rrt_s);
    {
      // plan_agent_path's timer around plan_path's: counted once, by the outer one.
      const ScopedTimer inner(&RunProfile::rrt_s);
      wait_briefly();
    }
    CHECK(run_profile().rrt_s == 0.0);
    {
      // Another clock is its own: it adds while the first is open.
      const ScopedTimer other(&RunProfile::optimizer_s);
      wait_briefly();
    }
    CHECK(run_profile().optimizer_s > 0.0);
  }
  const double once = run_profile().rrt_s;
  CHECK(once >= run_profile().optimizer_s);
  { const ScopedTimer again(&RunProfile::rrt_s); }
  CHECK(run_profile().rrt_s >= once);  // the clock was closed: a new timer adds again
  CHECK(run_profile().validation_s == 0.0);

  reset_run_profile();
  CHECK(run_profile().rrt_s == 0.0);
  CHECK(run_profile().optimizer_s == 0.0);
  CHECK(run_profile().solver_runs == 0);
}

TEST_CASE("run profile: each thread has its own", "[profile]") {
  reset_run_profile();
  run_profile().solver_runs = 3;
  int other = -1;
  std::thread([&other] { other = run_profile().solver_runs; }).join();
  CHECK(other == 0);
  CHECK(run_profile().solver_runs == 3);
}
