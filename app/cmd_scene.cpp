// Scene commands: --list, import-rai, export-rai, inspect, transform.
#include "commands.hpp"
#include "planner/multi_object/placement_facts.hpp"
#include "scene/input_error.hpp"
#include "scene/scene_validation.hpp"
#include "scene/rai_export.hpp"
#include "scene/rai_import.hpp"
#include "scene/scene_json.hpp"
#include "scene/scene_transform.hpp"
#include "world/scene_check.hpp"
#include "world/world.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

namespace segman::app {

void add_list_option(CLI::App& app, Action& action) {
  app.add_flag_callback(
      "--list",
      [&action] {
        action = [] {
          for (const auto& name : task_names()) {
            const Scene scene = load_task_scene(resolve_scene(name));
            std::cout << fmt::format("{:<12} {:<12} {:<14} {} movable obstacles\n", scene.task,
                                     scene.paper_name, scene.category,
                                     scene.movable_obstacles.size());
          }
          return kExitOk;
        };
      },
      "list the tasks: file name, paper name, category, number of movable obstacles");
}

void add_import_rai_command(CLI::App& app, Action& action) {
  struct Options {
    std::string input, output, obstacles;
    RaiImportOptions rai;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("import-rai", "convert a rai .g scene to the JSON scene format");
  sub->add_option("file", opts->input, "the .g file")->required();
  sub->add_option("--agent", opts->rai.agent,
                  "frame of the disc agent (default: the frame marked agent or gripper, else ego)");
  sub->add_option("--object", opts->rai.object,
                  "frame of the goal object (default: the frame marked movable_go, else obj)");
  sub->add_option("--goal", opts->rai.goal,
                  "frame of the goal region (default: the frame marked goal, else goal)");
  sub->add_option("--obstacles", opts->obstacles,
                  "comma-separated movable obstacles the planner may move (default: the frames "
                  "marked movable_o)");
  sub->add_option("--task", opts->rai.task, "task name (default: the file's stem)");
  sub->add_option("--paper-name", opts->rai.paper_name, "name of the task in the paper");
  sub->add_option("--category", opts->rai.category, "no-obstacle or with-obstacle");
  sub->add_option("--out", opts->output, "the JSON scene to write")->required();
  sub->callback([&action, opts] {
    action = [opts] {
      opts->rai.obstacles.clear();
      std::stringstream list(opts->obstacles);
      for (std::string name; std::getline(list, name, ',');)
        if (!name.empty()) opts->rai.obstacles.push_back(name);
      const Scene scene = import_rai(opts->input, opts->rai);
      check_initial_state(scene, opts->input);
      save_scene(scene, opts->output);
      // Paths come from the command line: their control characters are escaped, as in errors.
      std::cout << fmt::format("{}: {} walls, {} bodies, {} movable obstacles -> {}\n",
                               one_line(opts->input), scene.walls.size(), scene.bodies.size(),
                               scene.movable_obstacles.size(), one_line(opts->output));
      return kExitOk;
    };
  });
}

void add_inspect_command(CLI::App& app, Action& action) {
  auto scene_arg = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("inspect", "load and check a scene, print a summary");
  sub->add_option("--scene", *scene_arg, "task name or scene file")->required();
  sub->callback([&action, scene_arg] {
    action = [scene_arg] {
      const auto path = resolve_scene(*scene_arg);
      const Scene scene = load_task_scene(path);
      const World world(scene);
      std::cout << fmt::format("{} ({}, {}) from {}\n", scene.task, scene.paper_name,
                               scene.category, one_line(path.string()));
      std::cout << fmt::format("  arena [{:.3f}, {:.3f}] x [{:.3f}, {:.3f}] m, {} walls\n",
                               scene.arena_min.x(), scene.arena_max.x(), scene.arena_min.y(),
                               scene.arena_max.y(), scene.walls.size());
      // Scene format 4's forms, when the scene has any (an axis-aligned scene prints as before).
      int turned = 0, discs = 0, polygons = 0;
      const auto count = [&](const RoundedBox& s) {
        discs += s.kind == ShapeKind::Disc;
        polygons += s.kind == ShapeKind::Polygon;
        turned += s.kind == ShapeKind::Box && s.angle != 0.0;
      };
      for (const NamedBox& w : scene.walls) count(w.box);
      for (const Body& b : scene.bodies)
        for (const NamedBox& p : b.parts) count(p.box);
      if (turned + discs + polygons > 0)
        std::cout << fmt::format("  shapes: {} turned boxes, {} discs, {} convex polygons (walls and parts)\n",
                                 turned, discs, polygons);
      std::cout << fmt::format("  agent '{}' at ({:.3f}, {:.3f}), radius {:.3f} m\n",
                               scene.agent.name, scene.agent.position.x(),
                               scene.agent.position.y(), scene.agent.radius);
      const std::vector<ObjectGoal> goals = scene.object_goals();
      for (int b = 0; b < world.body_count(); ++b) {
        const Body& body = scene.bodies[b];
        const auto goal = std::find_if(goals.begin(), goals.end(),
                                       [&](const ObjectGoal& g) { return g.object == body.name; });
        bool movable = false;
        for (const auto& m : scene.movable_obstacles) movable = movable || m == body.name;
        const std::string role = goal != goals.end() ? ", goal object (goal '" + goal->goal.name + "')"
                                 : movable           ? ", movable obstacle"
                                                     : ", fixed";
        std::cout << fmt::format("  body '{}' at ({:.3f}, {:.3f}), {} part(s){}\n", body.name,
                                 body.position.x(), body.position.y(), body.parts.size(), role);
      }
      if (goals.size() > 1)
        std::cout << fmt::format("  {} goal objects, each with its own goal\n", goals.size());
      for (const ObjectGoal& g : goals)
        std::cout << fmt::format("  goal '{}' at ({:.3f}, {:.3f}){} for '{}'\n", g.goal.name, g.goal.center.x(),
                                 g.goal.center.y(),
                                 g.goal.angle != 0.0 ? fmt::format(", turned {:.1f} deg", g.goal.angle * 180.0 / std::numbers::pi) : "",
                                 g.object);
      if (goals.size() > 1) {
        // The order every planner places them in, and the check that it is the best one.
        std::vector<int> all(goals.size());
        for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int>(k);
        const PlacementFacts facts = placement_facts(scene, all);
        const PlacementOrder order = choose_order(facts.problem);
        std::string names;
        for (const int i : order.order) names += (names.empty() ? "" : ", ") + goals[i].object;
        std::cout << fmt::format("  placement order: {} (estimated agent travel {:.2f} m; {} "
                                 "precedence(s) kept, {} dropped to break cycles)\n",
                                 names, order.travel, order.kept.size(), order.dropped.size());
        if (const auto best = best_order_by_enumeration(facts.problem, order.kept))
          std::cout << fmt::format("  best of the {} orders that respect them, by enumeration: "
                                   "{:.2f} m\n", best->orders, best->travel);
      }
      std::cout << "  initial state: collision-free\n";
      // Free of everything as the scene stands (check_initial_state already made sure that the
      // walls leave room there; a body lying on a goal has to be moved first).
      for (const ObjectGoal& g : goals)
        std::cout << fmt::format("  goal object '{}' fits at its goal now: {}\n", g.object,
                                 world.body_collides(scene.body_index(g.object), g.goal.center)
                                     ? "no (a body lies there)"
                                     : "yes");
      return kExitOk;
    };
  });
}

void add_transform_command(CLI::App& app, Action& action) {
  struct Options {
    std::string scene, output;
    double rotate = 0.0;
    bool mirror = false;
    std::vector<double> shift;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "transform", "write the same puzzle turned, mirrored or moved (every wall, body, goal and the agent)");
  sub->add_option("--scene", opts->scene, "task name or scene file")->required();
  sub->add_option("--rotate", opts->rotate, "turn by DEG degrees, counter-clockwise about the arena's centre");
  sub->add_flag("--mirror", opts->mirror, "mirror x about the arena's centre (before the turn)");
  sub->add_option("--shift", opts->shift, "move by DX,DY metres (after the turn)")->delimiter(',')->expected(2);
  sub->add_option("--out", opts->output, "the JSON scene to write")->required();
  sub->callback([&action, opts] {
    action = [opts] {
      if (!std::isfinite(opts->rotate) || std::abs(opts->rotate) > 1e6)
        throw InputError("(command line)", "--rotate", "expected a finite angle in degrees");
      for (const double d : opts->shift)
        if (!std::isfinite(d)) throw InputError("(command line)", "--shift", "expected finite numbers");
      const auto path = resolve_scene(opts->scene);
      const Scene scene = load_task_scene(path);
      PlaneTransform t;
      t.rotate_degrees = opts->rotate;
      t.mirror = opts->mirror;
      if (opts->shift.size() == 2) t.shift = Vec2(opts->shift[0], opts->shift[1]);
      const Scene moved = transform_scene(scene, t);
      // The rules of a loaded scene (arena bounds, magnitudes) and the initial state, as for any
      // scene segman_bench writes.
      validate_scene(moved, opts->output);
      check_initial_state(moved, opts->output);
      save_scene(moved, opts->output);
      std::cout << fmt::format("{} -> {} ({}) -> {}\n", one_line(path.string()), moved.task, moved.source,
                               one_line(opts->output));
      return kExitOk;
    };
  });
}

void add_export_rai_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<std::pair<std::string, std::string>>();
  CLI::App* sub = app.add_subcommand("export-rai", "write a scene as a rai .g file that import-rai reads back");
  sub->add_option("scene", opts->first, "task name or scene file")->required();
  sub->add_option("--out", opts->second, "the .g file to write")->required();
  sub->callback([&action, opts] {
    action = [opts] {
      const auto path = resolve_scene(opts->first);
      const Scene scene = load_task_scene(path);
      export_rai(scene, opts->second, path.string());
      std::cout << fmt::format("{} -> {}\n", one_line(path.string()), one_line(opts->second));
      return kExitOk;
    };
  });
}

}  // namespace segman::app
