// segman_bench's command line: parsing and dispatch only; the work is done in lib/. Exit codes: 0 success, 1 negative answer (not solved / plan invalid), 2 bad input.
#include "commands.hpp"
#include "scene/input_error.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <iostream>

namespace {

// Logs go to stderr so stdout stays machine-readable (one result line per run).
void configure_logging(bool verbose, const std::string& level) {
  auto logger = spdlog::stderr_color_mt("segman");
  logger->set_pattern("[%l] %v");
  spdlog::set_default_logger(logger);
  spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::from_str(level));
}

}  // namespace

namespace segman::app {

int run_command_line(int argc, char** argv) {
  CLI::App app{
      "segman_bench: SeGMan (Sequential and Guided Manipulation Planner) on the 15 tasks of the "
      "paper's Table I.",
      "segman_bench"};
  app.require_subcommand(0, 1);

  bool verbose = false;
  std::string log_level = "warn";
  app.add_flag("-v,--verbose", verbose, "debug logging (same as --log-level debug)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));

  Action action;
  add_list_option(app, action);
  add_import_rai_command(app, action);
  add_export_rai_command(app, action);
  add_inspect_command(app, action);
  add_transform_command(app, action);
  add_validate_command(app, action);
  add_generate_command(app, action);
  const auto planning = add_planning_options(app);
  add_run_option(app, action, planning);
  add_params_command(app, action, planning);
  add_protocol_options(app, action, planning);
  add_table_command(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Error& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "segman_bench: " << segman::one_line(e.what()) << " (see --help)\n";
    return kExitBadInput;
  }
  configure_logging(verbose, log_level);
  if (!action) {
    std::cerr << "segman_bench: nothing to do (see --help)\n";
    return kExitBadInput;
  }
  try {
    return action();
  } catch (const segman::InputError& e) {
    std::cerr << "segman_bench: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace segman::app
