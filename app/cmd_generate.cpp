// `segman_bench generate`: procedural scene families written as a suite folder (scene files and
// index.json) that `--suite DIR` runs like the 15 tasks. The families and knobs are documented in
// lib/generator/generator_parameters.hpp and docs/generator.md.
#include "commands.hpp"
#include "generator/families.hpp"
#include "generator/suite.hpp"
#include "scene/input_error.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <iostream>
#include <memory>

#include <unistd.h>

namespace segman::app {

namespace {

using generator::Range;

/// "A" or "A-B" (A <= B is checked with the other knobs).
template <class T>
Range<T> parse_range(const std::string& text, const std::string& flag) {
  const auto number = [&](const std::string& s) -> T {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || errno != 0 || !(v >= 0.0) || v > 1e9 ||
        (std::is_integral_v<T> && v != static_cast<double>(static_cast<long long>(v))))
      throw InputError(flag, "", fmt::format("'{}' is not a {} (expected N or MIN-MAX)", s.substr(0, 40),
                                             std::is_integral_v<T> ? "whole number" : "number"));
    return static_cast<T>(v);
  };
  const std::size_t dash = text.find('-');
  if (dash == std::string::npos) return {number(text), number(text)};
  return {number(text.substr(0, dash)), number(text.substr(dash + 1))};
}

struct GenerateOptions {
  std::string family = "grid", out, movables, wall_density, rooms, clutter, prefix, goals, rotate;
  int count = 10;
  std::uint64_t seed = 1;
  int jobs = 1, cells = 0, goal_distance = 0, attempts = 0, solver_budget = 0, min_manipulations = -1;
  double cell_size = 0.0, agent_radius = 0.0, object_side = 0.0, box_side = 0.0;
};

generator::GenerationParameters parameters(const GenerateOptions& o) {
  const generator::Family family = o.family == "rooms"     ? generator::Family::Rooms
                                   : o.family == "large"   ? generator::Family::Large
                                   : o.family == "bays"    ? generator::Family::Bays
                                   : o.family == "maze"    ? generator::Family::Maze
                                   : o.family == "pockets" ? generator::Family::Pockets
                                   : o.family == "clutter" ? generator::Family::Clutter
                                                           : generator::Family::Grid;
  generator::GenerationParameters p = generator::default_parameters(family);
  p.count = o.count;
  p.seed = o.seed;
  p.name_prefix = o.prefix;
  if (o.cells) p.lattice.cells = o.cells;
  if (o.cell_size > 0.0) p.lattice.cell_size = o.cell_size;
  if (o.agent_radius > 0.0) p.lattice.agent_radius = o.agent_radius;
  if (o.object_side > 0.0) p.lattice.object_side = o.object_side;
  if (o.box_side > 0.0) p.lattice.box_side = o.box_side;
  if (!o.movables.empty()) p.movables = parse_range<int>(o.movables, "--movables");
  if (!o.wall_density.empty()) {
    const auto density = parse_range<double>(o.wall_density, "--wall-density");
    (family == generator::Family::Bays ? p.bays.wall_share : p.grid.wall_density) = density;
  }
  if (!o.rooms.empty()) p.rooms.rooms_per_side = parse_range<int>(o.rooms, "--rooms");
  if (!o.clutter.empty()) {
    const auto clutter = parse_range<double>(o.clutter, "--clutter");
    (family == generator::Family::Pockets   ? p.pockets.centre_clutter
     : family == generator::Family::Clutter ? p.clutter.density
                                            : p.rooms.clutter) = clutter;
  }
  if (!o.rotate.empty()) {
    char* end = nullptr;
    p.rotate_degrees = std::strtod(o.rotate.c_str(), &end);
    if (end != o.rotate.c_str() + o.rotate.size() || o.rotate.empty())
      throw InputError("--rotate", "", fmt::format("'{}' is not a number of degrees", o.rotate.substr(0, 40)));
  }
  if (o.min_manipulations >= 0) p.min_manipulations = o.min_manipulations;
  if (o.goal_distance) p.min_goal_distance = o.goal_distance;
  if (!o.goals.empty()) p.goals = parse_range<int>(o.goals, "--goals");
  if (o.attempts) p.attempts = o.attempts;
  if (o.solver_budget) p.solver_budget = o.solver_budget;
  try {
    generator::check_parameters(p);
  } catch (const std::invalid_argument& e) {
    const std::string text = e.what();
    const std::size_t colon = text.find(": ");
    throw InputError(text.substr(0, colon), "", text.substr(colon + 2));
  }
  return p;
}

int run_generate(const GenerateOptions& o) {
  const generator::GenerationParameters p = parameters(o);
  const bool interactive = ::isatty(STDERR_FILENO) == 1;
  const generator::SuiteOutcome outcome =
      generator::write_suite(o.out, p, [&](int i, const std::string& task) {
        if (interactive)
          std::cerr << fmt::format("\rsegman_bench: generate: {}/{} {}", i + 1, p.count, task) << std::flush;
      }, o.jobs);
  if (interactive) std::cerr << "\n";
  if (!outcome.complete()) {
    std::cerr << fmt::format(
        "segman_bench: generate: no certified scene {} of {} within {} candidates (most refused: {}); "
        "{} scenes written to {}\n",
        outcome.failed_index, generator::family_name(p.family), p.attempts, outcome.why,
        outcome.written.size(), o.out);
    return kExitNegative;
  }
  std::cout << fmt::format("{} {} scenes (seed {}) -> {} (index.json)\n", outcome.written.size(),
                           generator::family_name(p.family), p.seed, o.out);
  return kExitOk;
}

}  // namespace

void add_generate_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<GenerateOptions>();
  const generator::GenerationParameters grid = generator::default_parameters(generator::Family::Grid);
  CLI::App* sub = app.add_subcommand(
      "generate",
      "write a suite of procedurally generated, certified scenes (scene files and index.json) "
      "that --suite DIR runs; call once per family to put several families in one folder");
  sub->add_option("--family", o->family,
                  "grid (random wall cells), rooms (rooms joined by doorways), large (the grid family "
                  "on 25 x 25 cells); the tight families, certified as a whole puzzle with goals "
                  "leaning to dead ends: bays (a two-cell hall with one-cell dead-end bays), maze "
                  "(one-cell corridors with a few loops and halls), pockets (goals stacked in "
                  "dead-end pockets, deepest first); clutter (continuous, not on a lattice: turned "
                  "barriers with narrow gates, the movables in the gates, turned boxes, discs and "
                  "polygons strewn off a witness plan the validator accepts, written to "
                  "OUT/witnesses/)")
      ->check(CLI::IsMember({"grid", "rooms", "large", "bays", "maze", "pockets", "clutter"}))
      ->capture_default_str();
  sub->add_option("--count", o->count, "scenes to make")->capture_default_str();
  sub->add_option("--seed", o->seed, "suite seed: the same seed and knobs make the same scenes")
      ->capture_default_str();
  sub->add_option("--out", o->out, "the suite folder (created; index.json is extended)")->required();
  sub->add_option("--jobs", o->jobs,
                  "scenes made at once (threads); the suite is the same whatever this is")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  sub->add_option("--prefix", o->prefix, "scene names <prefix>-<index> (default: the family)");
  sub->add_option("--movables", o->movables,
                  "boxes that must be moved, N or MIN-MAX spread evenly over the scenes "
                  "(default 0-6; rooms, bays, maze, pockets 0-4; clutter at most 9)");
  sub->add_option("--wall-density", o->wall_density,
                  fmt::format("grid, large, bays: share of wall cells, N or MIN-MAX drawn per scene "
                              "(default {}-{}; bays {}-{})", grid.grid.wall_density.min, grid.grid.wall_density.max,
                              grid.bays.wall_share.min, grid.bays.wall_share.max));
  sub->add_option("--rooms", o->rooms, fmt::format("rooms: rooms per side, N or MIN-MAX (default {}-{})",
                                                   grid.rooms.rooms_per_side.min, grid.rooms.rooms_per_side.max));
  sub->add_option("--clutter", o->clutter, fmt::format("rooms, pockets: share of wall cells inside rooms "
                                                       "or the centre (default {}-{}; pockets {}-{}); "
                                                       "clutter: share of the interior covered by free "
                                                       "clutter, drawn per scene (default {}-{})",
                                                       grid.rooms.clutter.min, grid.rooms.clutter.max,
                                                       grid.pockets.centre_clutter.min, grid.pockets.centre_clutter.max,
                                                       grid.clutter.density.min, grid.clutter.density.max));
  sub->add_option("--rotate", o->rotate,
                  "degrees: turn every scene (and a clutter scene's witness) counter-clockwise about "
                  "the arena's centre, as `transform --rotate` does (default 0)");
  sub->add_option("--cells", o->cells, "cells per side (default 13; large 25)");
  sub->add_option("--cell-size", o->cell_size, fmt::format("cell side, m (default {})", grid.lattice.cell_size));
  sub->add_option("--agent-radius", o->agent_radius,
                  fmt::format("m (default {})", grid.lattice.agent_radius));
  sub->add_option("--object-side", o->object_side,
                  fmt::format("goal object side, m (default {})", grid.lattice.object_side));
  sub->add_option("--box-side", o->box_side, fmt::format("box side, m (default {})", grid.lattice.box_side));
  sub->add_option("--goal-distance", o->goal_distance,
                  "cells from the goal object to the goal at least, walls only (default 4; large 10; bays, maze, pockets 3)");
  sub->add_option("--goals", o->goals,
                  "goal objects per scene, each with its own goal, N or MIN-MAX spread evenly over the "
                  "scenes (default 1; at most 12): the further ones "
                  "on free cells, each solvable alone (bays, maze, pockets: all together), placed so "
                  "that one's route crosses another's where the layout allows");
  sub->add_option("--min-manipulations", o->min_manipulations,
                  "difficulty: the certificate's fewest pushes and pulls at least this many (default 0)");
  sub->add_option("--attempts", o->attempts,
                  fmt::format("candidate scenes per scene before giving up (default {})", grid.attempts));
  sub->add_option("--solver-budget", o->solver_budget,
                  fmt::format("states the cell puzzle certificate may expand (default {}; bays, maze, pockets {})",
                              grid.solver_budget, generator::default_parameters(generator::Family::Bays).solver_budget));
  sub->callback([&action, o] { action = [o] { return run_generate(*o); }; });
}

}  // namespace segman::app
