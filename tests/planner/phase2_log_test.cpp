// Local occupancy grids (paper IV-B.3): exact areas of hand-made windows, S_x, subgoal
// candidates.
#include "planner/phase2/local_occupancy_grid.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace segman;

namespace {

/// Area of the regular n-gon of circumradius r: n/2 r^2 sin(2 pi / n).
double ngon_area(int n, double r) { return 0.5 * n * r * r * std::sin(2.0 * std::numbers::pi / n); }

double total_area(const std::vector<PolygonWithHoles2>& regions) {
  double a = 0.0;
  for (const auto& r : regions) a += area(r);
  return a;
}

bool in_rectangle(const Vec2& p, const Vec2& min, const Vec2& max) {
  return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
}

const Vec2 kFloorMin(-2.05, -2.05), kFloorMax(2.05, 2.05);

// The hand-made window of the analytic test: 3.1 m square around the origin.
//   red : wall [-1.5,-0.9]x[-1,1] (1.2), object o now at [0.3,0.7]^2 (0.16), a wall crossing
//         the window's top edge [-0.2,0.2]x[1.45,1.65] (0.04 inside), a box outside (0);
//   blue: o's initial footprint [0.3,0.7]x[0,0.4] (0.16, of which 0.04 under o's red
//         footprint), the agent's start disc r = 0.3 centred on the wall's right edge (the left
//         half is under the wall), path discs r = 0.2 at (1,-0.8) twice (one disc after the
//         union) and at (1.55,0.8) on the window's right edge (half inside).
struct AnalyticWindow {
  Phase2Parameters params;
  LogWindow window = LogWindow::around({0, 0}, params.log_window_side(), kFloorMin, kFloorMax);
  std::vector<RoundedBox> occupied = {
      RoundedBox{{-1.2, 0.0}, {0.6, 2.0}, 0.0},  // wall
      RoundedBox{{0.5, 0.5}, {0.4, 0.4}, 0.0},   // object o, current position
      RoundedBox{{0.0, 1.55}, {0.4, 0.2}, 0.0},  // wall across the window edge
      RoundedBox{{1.9, 1.9}, {0.2, 0.2}, 0.0},   // outside the window
  };
  LogBlueSources sources{{RoundedBox{{0.5, 0.2}, {0.4, 0.4}, 0.0}},
                         Vec2(-0.9, -0.5),
                         {{1.0, -0.8}, {1.0, -0.8}, {1.55, 0.8}},
                         0.2};
  int n = params.disc_segments;  // 32: a multiple of 4, so the axis cuts halve the discs
  double red = 1.2 + 0.16 + 0.04;
  double blue = (0.16 - 0.04) + 0.5 * ngon_area(n, 0.3) + ngon_area(n, 0.2) + 0.5 * ngon_area(n, 0.2);
  double green = 3.1 * 3.1 - red - blue;
};

}  // namespace

TEST_CASE("disc and box polygons have their analytic areas", "[phase2][log]") {
  CHECK(signed_area(disc_polygon({1, 2}, 0.3, 32)) == Approx(ngon_area(32, 0.3)).margin(1e-12));
  CHECK(signed_area(disc_polygon({0, 0}, 1.0, 4)) == Approx(2.0).margin(1e-12));
  const RoundedBox box{{0.3, -0.2}, {0.6, 0.4}, 0.05};
  CHECK(signed_area(footprint_polygon(box, 0)) == Approx(0.24).margin(1e-12));
  // Core (0.5 x 0.3) + side strips 2 r (0.5 + 0.3) + the 16-gon of radius r.
  const double rounded = 0.5 * 0.3 + 2 * 0.05 * (0.5 + 0.3) + ngon_area(16, 0.05);
  CHECK(signed_area(footprint_polygon(box, 4)) == Approx(rounded).margin(1e-12));
  CHECK(footprint_polygon(box, 4).size() == 20);
  CHECK_THROWS_AS(disc_polygon({0, 0}, 1.0, 2), std::invalid_argument);
}

TEST_CASE("LOG areas of a hand-made window are exact", "[phase2][log]") {
  const AnalyticWindow w;
  REQUIRE(w.window.area() == Approx(9.61).margin(1e-12));
  const LogBlueRegion blue(w.sources, w.params);
  // Unclipped union: footprint + full start disc + two distinct path discs.
  CHECK(blue.area() == Approx(0.16 + ngon_area(w.n, 0.3) + 2 * ngon_area(w.n, 0.2)).margin(1e-9));

  const LocalOccupancyGrid log(w.window, w.occupied, blue, w.params);
  CHECK(log.area(LogColour::Red) == Approx(w.red).margin(1e-9));
  CHECK(log.area(LogColour::Blue) == Approx(w.blue).margin(1e-9));
  CHECK(log.area(LogColour::Green) == Approx(w.green).margin(1e-9));

  // S_x = w green + 2 w blue, w = 0.0022 / 0.0107 per m^2.
  const double weight = 0.0022 / 0.0107;
  CHECK(log.configuration_score() == Approx(weight * w.green + 2 * weight * w.blue).epsilon(1e-12));

  // The same LOG from a blue region clipped once to the window.
  const LogBlueRegion clipped = blue.clipped_to(w.window);
  REQUIRE(clipped.clip_window());
  // Clipping removes the outer half of the edge disc only (red is subtracted per LOG).
  CHECK(clipped.area() ==
        Approx(0.16 + ngon_area(w.n, 0.3) + ngon_area(w.n, 0.2) + 0.5 * ngon_area(w.n, 0.2))
            .margin(1e-9));
  const LocalOccupancyGrid cached(w.window, w.occupied, clipped, w.params);
  CHECK(cached.area(LogColour::Blue) == Approx(w.blue).margin(1e-9));
  CHECK(cached.area(LogColour::Green) == Approx(w.green).margin(1e-9));
}

TEST_CASE("LOG polygons cover their areas; green has the red and blue holes", "[phase2][log]") {
  const AnalyticWindow w;
  const LocalOccupancyGrid log(w.window, w.occupied, LogBlueRegion(w.sources, w.params), w.params);
  CHECK(total_area(log.polygons(LogColour::Red)) == Approx(w.red).margin(1e-9));
  CHECK(total_area(log.polygons(LogColour::Blue)) == Approx(w.blue).margin(1e-9));
  const auto green = log.polygons(LogColour::Green);
  CHECK(total_area(green) == Approx(w.green).margin(1e-9));
  std::size_t holes = 0;
  for (const auto& region : green) holes += region.holes.size();
  CHECK(holes >= 2);  // e.g. the object's red/blue footprint and the free path disc
  for (const auto& region : green) CHECK(signed_area(region.outer) > 0.0);
}

TEST_CASE("rounded red boxes and the floor clip", "[phase2][log]") {
  Phase2Parameters params;
  params.start_disc_radius = 0.0;  // no blue at all
  params.corner_segments_per_quarter = 4;
  const LogBlueRegion no_blue(LogBlueSources{}, params);
  CHECK(no_blue.area() == 0.0);

  // Window around (1.8, 0): x clipped by the floor at 2.05 -> [0.25, 2.05] x [-1.55, 1.55].
  const LogWindow window = LogWindow::around({1.8, 0}, params.log_window_side(), kFloorMin, kFloorMax);
  CHECK(window.area() == Approx(1.8 * 3.1).margin(1e-12));
  const RoundedBox box{{1.0, 0.0}, {0.6, 0.4}, 0.05};                // inside: rounded polygon
  const RoundedBox crossing{{2.0, 1.0}, {0.2, 0.4}, 0.02};           // crosses x = 2.05
  const LocalOccupancyGrid log(window, {box, crossing}, no_blue, params);
  const double rounded = 0.5 * 0.3 + 2 * 0.05 * (0.5 + 0.3) + ngon_area(16, 0.05);
  // Crossing box: x in [1.9, 2.05] kept; its two right rounded corners are cut away, the left
  // ones stay: 0.15 x 0.4 minus two corner gaps of (r^2 - quarter 4-segment arc).
  const double r = 0.02;
  const double corner_gap = r * r - 0.25 * ngon_area(16, r);
  CHECK(log.area(LogColour::Red) == Approx(rounded + 0.15 * 0.4 - 2 * corner_gap).margin(1e-9));
  CHECK(log.area(LogColour::Blue) == 0.0);
  CHECK(log.area(LogColour::Green) == Approx(window.area() - log.area(LogColour::Red)).margin(1e-9));

  const LogWindow outside = LogWindow::around({5, 5}, 1.0, kFloorMin, kFloorMax);
  CHECK(outside.empty());
  const LocalOccupancyGrid empty(outside, {box}, no_blue, params);
  CHECK(empty.area(LogColour::Green) == 0.0);
  CHECK(empty.configuration_score() == 0.0);
}

TEST_CASE("subgoal candidates lie in green, uniformly, deterministically", "[phase2][log]") {
  const AnalyticWindow w;
  const LocalOccupancyGrid log(w.window, w.occupied, LogBlueRegion(w.sources, w.params), w.params);
  std::mt19937_64 rng(7);
  const std::vector<Vec2> candidates = log.sample_green(300, rng);
  REQUIRE(candidates.size() == 300);
  // Independent of CGAL: outside every red box and blue footprint, outside the discs' inscribed
  // circles (the 32-gons contain them), inside the window.
  const double shrink = std::cos(std::numbers::pi / w.n);
  for (const Vec2& p : candidates) {
    CHECK(log.in_green(p));
    CHECK(w.window.contains(p));
    for (const RoundedBox& box : w.occupied)
      CHECK_FALSE(in_rectangle(p, box.center - 0.5 * box.size, box.center + 0.5 * box.size));
    CHECK_FALSE(in_rectangle(p, {0.3, 0.0}, {0.7, 0.4}));
    CHECK((p - w.sources.agent_start).norm() > 0.3 * shrink);
    CHECK((p - Vec2(1.0, -0.8)).norm() > 0.2 * shrink);
    CHECK((p - Vec2(1.55, 0.8)).norm() > 0.2 * shrink);
  }
  std::mt19937_64 same(7), other(8);
  CHECK(log.sample_green(300, same) == candidates);
  CHECK(log.sample_green(300, other) != candidates);
  CHECK_FALSE(log.in_green({-1.0, 0.0}));  // in the wall
  CHECK_FALSE(log.in_green({0.5, 0.1}));   // in o's initial footprint (blue)
  CHECK_FALSE(log.in_green({3.0, 0.0}));   // outside the window
  CHECK(log.in_green({0.0, -1.2}));
}

TEST_CASE("candidates are uniform over the green area", "[phase2][log]") {
  // Green = the right half of the window (a wall covers the left half): a quarter of the
  // window, the upper right, should get half of the samples.
  Phase2Parameters params;
  params.start_disc_radius = 0.0;
  const LogWindow window = LogWindow::around({0, 0}, 2.0, kFloorMin, kFloorMax);
  const LocalOccupancyGrid log(window, {RoundedBox{{-0.5, 0}, {1.0, 2.0}, 0.0}},
                               LogBlueRegion(LogBlueSources{}, params), params);
  CHECK(log.area(LogColour::Green) == Approx(2.0).margin(1e-12));
  std::mt19937_64 rng(11);
  const auto samples = log.sample_green(4000, rng);
  REQUIRE(samples.size() == 4000);
  int upper = 0;
  for (const Vec2& p : samples) {
    CHECK(p.x() > 0.0);
    upper += p.y() > 0.0;
  }
  CHECK(upper / 4000.0 == Approx(0.5).margin(0.03));  // binomial sd 0.008
}

TEST_CASE("no green, no candidates; reference candidate count", "[phase2][log]") {
  Phase2Parameters params;
  params.start_disc_radius = 0.0;
  const LogWindow window = LogWindow::around({0, 0}, 1.0, kFloorMin, kFloorMax);
  const LocalOccupancyGrid full(window, {RoundedBox{{0, 0}, {2.0, 2.0}, 0.0}},
                                LogBlueRegion(LogBlueSources{}, params), params);
  CHECK(full.area(LogColour::Green) == Approx(0.0).margin(1e-12));
  std::mt19937_64 rng(1);
  CHECK(full.sample_green(10, rng).empty());
  // 6.42 m^2 of green = 600 reference cells of 0.0107 m^2, every 6th kept: 100.
  CHECK(reference_candidate_count(6.42, params) == 100);
  CHECK(reference_candidate_count(0.0, params) == 0);
}

TEST_CASE("occupied footprints and the o_set configuration score", "[phase2][log]") {
  Scene scene;
  scene.walls = {{"w0", RoundedBox{{0, 1.5}, {1.0, 0.2}, 0.0}}};
  scene.bodies = {
      {"obj", Vec2(0, 0), {{"obj", RoundedBox{{0, 0}, {0.3, 0.3}, 0.0}}}},
      {"obj1", Vec2(1, 0),
       {{"obj1", RoundedBox{{0, 0}, {0.2, 0.2}, 0.0}},
        {"obj1_s1", RoundedBox{{0.0, 0.3}, {0.1, 0.4}, 0.0}}}},
  };
  Configuration x;
  x.bodies = {Vec2(-1, -1), Vec2(0.5, 0.5)};
  const auto all = occupied_footprints(scene, x);
  REQUIRE(all.size() == 4);
  CHECK(all[1].center == Vec2(-1, -1));
  CHECK(all[3].center == Vec2(0.5, 0.8));  // a child part moves with its body
  const auto without_goal = occupied_footprints(scene, x, segman::body_bit(0));
  REQUIRE(without_goal.size() == 3);
  CHECK(without_goal[1].center == Vec2(0.5, 0.5));
  x.bodies.pop_back();
  CHECK_THROWS_AS(occupied_footprints(scene, x), std::invalid_argument);

  // S_x of o_set = mean of its objects' LOG scores.
  Phase2Parameters params;
  params.start_disc_radius = 0.0;
  const LogBlueRegion no_blue(LogBlueSources{}, params);
  const LocalOccupancyGrid free(LogWindow::around({0, 0}, 1.0, kFloorMin, kFloorMax), {}, no_blue, params);
  const LocalOccupancyGrid half(LogWindow::around({0, 0}, 1.0, kFloorMin, kFloorMax),
                                {RoundedBox{{-0.25, 0}, {0.5, 1.0}, 0.0}}, no_blue, params);
  const double weight = 0.0022 / 0.0107;
  CHECK(free.configuration_score() == Approx(weight * 1.0));
  CHECK(half.configuration_score() == Approx(weight * 0.5));
  CHECK(object_set_configuration_score({free, half}) == Approx(weight * 0.75));
  CHECK_THROWS_AS(object_set_configuration_score({}), std::invalid_argument);
}
