// The run profile's clocks (time_breakdown/time_breakdown.hpp): a scoped timer adds its scope's time, an
// inner timer of a clock already open adds nothing, and a reset starts from zero.
#include "time_breakdown/time_breakdown.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

using namespace segman;

namespace {

void wait_briefly() { std::this_thread::sleep_for(std::chrono::milliseconds(2)); }

}  // namespace

TEST_CASE("run profile: a timer adds its scope, a nested one of the same clock does not",
          "[profile]") {
  reset_time_breakdown();
  {
    const ScopedTimer outer(&TimeBreakdown::rrt_s);
    {
      // plan_agent_path's timer around plan_path's: counted once, by the outer one.
      const ScopedTimer inner(&TimeBreakdown::rrt_s);
      wait_briefly();
    }
    CHECK(time_breakdown().rrt_s == 0.0);
    {
      // Another clock is its own: it adds while the first is open.
      const ScopedTimer other(&TimeBreakdown::optimizer_s);
      wait_briefly();
    }
    CHECK(time_breakdown().optimizer_s > 0.0);
  }
  const double once = time_breakdown().rrt_s;
  CHECK(once >= time_breakdown().optimizer_s);
  { const ScopedTimer again(&TimeBreakdown::rrt_s); }
  CHECK(time_breakdown().rrt_s >= once);  // the clock was closed: a new timer adds again
  CHECK(time_breakdown().validation_s == 0.0);

  reset_time_breakdown();
  CHECK(time_breakdown().rrt_s == 0.0);
  CHECK(time_breakdown().optimizer_s == 0.0);
  CHECK(time_breakdown().solver_runs == 0);
}

TEST_CASE("run profile: each thread has its own", "[profile]") {
  reset_time_breakdown();
  time_breakdown().solver_runs = 3;
  int other = -1;
  std::thread([&other] { other = time_breakdown().solver_runs; }).join();
  CHECK(other == 0);
  CHECK(time_breakdown().solver_runs == 3);
}
