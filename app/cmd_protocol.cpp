// The benchmark protocol (docs/design.md): `--all | --tasks a,b | --filter REGEX | --resume DIR`,
// over the 15 tasks or a generated suite (`--suite DIR`), with --repeats, --jobs, --out, --shard
// (and the shared --seed, --timeout, --planner), and the `table DIR...` subcommand. Parsing and
// selection only; the protocol lives in lib/benchmark.
#include "benchmark/child_process.hpp"
#include "benchmark/external_planner.hpp"
#include "benchmark/ompl_log.hpp"
#include "benchmark/protocol.hpp"
#include "benchmark/protocol_parameters.hpp"
#include "benchmark/single_run.hpp"
#include "commands.hpp"
#include "plot/plot.hpp"
#include "planner/planner.hpp"
#include "scene/input_error.hpp"
#include "world/scene_check.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <regex>
#include <sstream>
#include <thread>

namespace segman::app {

namespace fs = std::filesystem;

namespace {

/// Exit code of an interrupted protocol: the shell's 128 + signal number (130 for Ctrl-C).
constexpr int kExitInterruptedBase = 128;

struct ProtocolOptions {
  bool all = false;
  std::string suite;  ///< a generated suite's folder; empty: the 15 tasks
  std::string tasks, filter, out, shard, resume, reproduce;
  std::string planners_file;  ///< --planners: external planners' definitions
  std::string scene_format;   ///< --scene-format: the scene file the exec: planner gets
  int repeats = benchmark::ProtocolParameters{}.repeats;
  int jobs = 0;  ///< 0: the number of cores
  bool no_plots = false;
};

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

template <typename T>
void reject_duplicates(const std::vector<T>& items, const std::string& flag) {
  for (std::size_t i = 0; i < items.size(); ++i)
    for (std::size_t j = i + 1; j < items.size(); ++j)
      if (items[i] == items[j]) throw InputError(flag, "", fmt::format("'{}' is listed twice", items[i]));
}

/// The tasks of --all, --tasks or --filter (or a whole --suite), with their scene files.
std::vector<benchmark::ProtocolConfig::Task> select_tasks(const ProtocolOptions& o) {
  const Catalogue catalogue = load_catalogue(o.suite);
  std::vector<std::string> names;
  if (!o.tasks.empty()) {
    names = split_list(o.tasks);
    if (names.empty()) throw InputError("--tasks", "", "no task given");
    reject_duplicates(names, "--tasks");
  } else if (!o.filter.empty()) {
    std::regex pattern;
    try {
      pattern = std::regex(o.filter, std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
      throw InputError("--filter", "", quote(o.filter) + " is not a valid regular expression");
    }
    for (const auto& task : catalogue.tasks)
      if (std::regex_search(task, pattern)) names.push_back(task);
    if (names.empty()) throw InputError("--filter", "", quote(o.filter) + " matches no task");
  } else {
    names = catalogue.tasks;  // --all, or a --suite alone
    if (names.empty()) throw InputError(o.suite.empty() ? "--all" : quote(o.suite), "", "the catalogue lists no task");
  }
  std::vector<benchmark::ProtocolConfig::Task> tasks;
  for (const auto& name : names) {
    const fs::path file = fs::absolute(resolve_scene(name, "--tasks", &catalogue));
    tasks.push_back({load_task_scene(file).task, file});
  }
  return tasks;
}

/// The external planners of --planner (names of --planners, and one `exec:NAME=COMMAND`, which
/// runs to the end of the text: its command may hold commas) go to `external`; what is left of
/// the text (built-in planners and variants, or `all`) is returned for planning_variants. With
/// `all`, every planner of --planners is taken too. `scene_format` (--scene-format, empty when
/// not given) is the exec: planner's.
std::string split_external_planners(const std::string& text, const std::string& planners_file,
                                    const std::string& scene_format,
                                    std::vector<benchmark::ExternalPlanner>& external) {
  std::vector<benchmark::ExternalPlanner> defined;
  if (!planners_file.empty()) defined = benchmark::load_planners_file(planners_file);
  std::string names_text = text;
  std::optional<benchmark::ExternalPlanner> exec;
  const auto exec_at = text.rfind("exec:", 0) == 0 ? 0 : text.find(",exec:");
  if (exec_at != std::string::npos) {
    const auto start = exec_at == 0 ? 0 : exec_at + 1;
    exec = benchmark::parse_exec_planner(text.substr(start));
    names_text = text.substr(0, exec_at);
  }
  if (!scene_format.empty()) {
    if (!exec)
      throw InputError("--scene-format", "",
                       "applies to the exec:NAME=COMMAND planner of --planner, and there is none "
                       "(a planners file sets each planner's scene_format)");
    exec->scene_format = benchmark::parse_scene_format(scene_format, "--scene-format", "");
  }
  const auto registered = PlannerRegistry::instance().names();
  std::vector<benchmark::ExternalPlanner> checked = defined;
  if (exec) checked.push_back(*exec);
  for (const auto& p : checked)
    if (std::find(registered.begin(), registered.end(), p.name) != registered.end())
      throw InputError("--planner", "", "external planner " + quote(p.name) + " has the name of a built-in planner");
  std::vector<std::string> internal;
  if (names_text == "all") {
    internal.push_back("all");
    external = defined;
  } else {
    for (const auto& p : split_list(names_text)) {
      const auto found = std::find_if(defined.begin(), defined.end(),
                                      [&p](const benchmark::ExternalPlanner& d) { return d.name == p; });
      if (found != defined.end())
        external.push_back(*found);
      else
        internal.push_back(p);
    }
  }
  if (exec) external.push_back(*exec);
  std::string rest;
  for (const auto& p : internal) rest += (rest.empty() ? "" : ",") + p;
  return rest;
}

std::vector<std::string> own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> argv;
  for (std::string arg; std::getline(in, arg, '\0');) argv.push_back(arg);
  return argv;
}

fs::path paper_table_path() {
  if (const char* env = std::getenv("SEGMAN_PAPER_TABLE"); env && *env) return env;
  return scenes_directory() / "paper" / "table1.csv";
}

benchmark::SessionOptions session_options(const ProtocolOptions& o) {
  benchmark::SessionOptions session;
  // The runs execute this very binary, even if build/segman_bench is rebuilt during a long
  // protocol: /proc/self/exe stays the runner's own image.
  session.executable = "/proc/self/exe";
  session.jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  session.argv = own_command_line();
  session.paper_table = paper_table_path();
  session.progress_stream = stderr;
  session.interactive = ::isatty(STDERR_FILENO) == 1;
  return session;
}

/// plots/ of a finished run folder: charts, montage, one plan picture per solved task. Drawing is
/// a by-product: a failure is reported and never loses or changes a result.
void write_plots(const fs::path& run_dir) {
  try {
    plot::PlotOptions options;
    options.paths.scenes_dir = scenes_directory();
    options.paths.paper_table = paper_table_path();
    const plot::RunPlots plots = plot::render_run_plots(run_dir, run_dir / "plots", options);
    for (const auto& note : plots.skipped) std::cerr << "segman_bench: plot skipped: " << note << "\n";
    std::cerr << fmt::format("segman_bench: {} plots in {} ({:.2f} s)\n", plots.written.size(),
                             (run_dir / "plots").string(), plots.seconds);
  } catch (const std::exception& e) {
    std::cerr << "segman_bench: plots not written: " << e.what() << "\n";
  }
}

int report(const benchmark::ProtocolOutcome& outcome, bool plots) {
  const std::string dir = outcome.run_dir.string();
  if (outcome.session.interrupted) {
    std::cerr << fmt::format(
        "segman_bench: interrupted by {}: {} of {} runs recorded in {}; continue with:\n"
        "  segman_bench --resume {}\n",
        benchmark::describe_signal(outcome.session.stop_signal),
        outcome.runs_recorded, outcome.runs_total, dir, dir);
    return kExitInterruptedBase + outcome.session.stop_signal;
  }
  if (plots) write_plots(outcome.run_dir);
  std::cout << fmt::format("{} of {} runs recorded in {}; table: {}\n", outcome.runs_recorded,
                           outcome.runs_total, dir, (outcome.run_dir / "table.md").string());
  return kExitOk;
}

int run_protocol(const ProtocolOptions& o, const PlanningOptions& planning) {
  const benchmark::SessionOptions session = session_options(o);
  if (!o.resume.empty()) return report(benchmark::resume_protocol(o.resume, session), !o.no_plots);
  if (!o.reproduce.empty()) {
    // The folder's exact configuration (tasks, variants, repeats, seeds, timeout, shard) into a
    // new folder; its scenes must still be the ones it ran.
    const fs::path manifest_file = fs::path(o.reproduce) / "manifest.json";
    const benchmark::Manifest recorded = benchmark::Manifest::load(manifest_file);
    recorded.check_scene_hashes(manifest_file);
    const benchmark::ProtocolConfig& config = recorded.protocol();
    const fs::path dir = o.out.empty() ? benchmark::default_run_dir(benchmark::ProtocolParameters{}.out_root, config.shard)
                                       : fs::path(o.out);
    std::cerr << fmt::format("segman_bench: reproducing {} ({} runs) -> {}\n", o.reproduce,
                             config.run_list().size(), dir.string());
    return report(benchmark::start_protocol(config, dir, session), !o.no_plots);
  }

  benchmark::ProtocolConfig config;
  config.shard = o.shard.empty() ? benchmark::Shard{} : benchmark::Shard::parse(o.shard);
  {
    PlanningOptions internal = planning;
    internal.planner = split_external_planners(planning.planner, o.planners_file, o.scene_format,
                                               config.external_planners);
    if (!internal.planner.empty() || !internal.variants_file.empty())
      config.variants = planning_variants(internal);
    if (config.variants.empty() && config.external_planners.empty())
      throw InputError("--planner", "", "no planner given");
    std::vector<std::string> names = config.planner_names();
    reject_duplicates(names, "--planner");
  }
  config.tasks = select_tasks(o);
  config.repeats = o.repeats;
  config.base_seed = planning.seed;
  config.timeout_s = planning.timeout_s;
  config.clearance_m = planning.clearance_m;
  const benchmark::ProtocolParameters defaults;
  const fs::path dir = o.out.empty() ? benchmark::default_run_dir(defaults.out_root, config.shard)
                                     : fs::path(o.out);
  std::cerr << fmt::format(
      "segman_bench: {} runs ({} tasks x {} planners x {} repeats{}), seeds {}..{}, timeout {} s, "
      "{}{} jobs -> {}\n",
      config.run_list().size(), config.tasks.size(), config.planner_names().size(), config.repeats,
      config.shard.whole() ? "" : ", shard " + config.shard.to_string(), config.base_seed,
      benchmark::seed_for_repeat(config.base_seed, config.repeats - 1), config.timeout_s,
      planning.no_shortening ? "plans not shortened, " : "", session.jobs, dir.string());
  return report(benchmark::start_protocol(config, dir, session), !o.no_plots);
}

}  // namespace

void add_protocol_options(CLI::App& app, Action& action,
                          std::shared_ptr<const PlanningOptions> planning) {
  auto o = std::make_shared<ProtocolOptions>();
  const auto select = [&action, o, planning] {
    action = [o, planning] { return run_protocol(*o, *planning); };
  };
  const std::string group = "Protocol";
  CLI::Option* all = app.add_flag_callback(
      "--all", [o, select] { o->all = true; select(); },
      "run the protocol on every task (scenes/index.json, or the --suite)");
  CLI::Option* suite = app.add_option_function<std::string>(
      "--suite", [o, select](const std::string& v) { o->suite = v; select(); },
      "take the tasks from this generated suite (its folder or index.json; segman_bench "
      "generate): alone, every task of it; with --tasks or --filter, those");
  CLI::Option* tasks = app.add_option_function<std::string>(
      "--tasks", [o, select](const std::string& v) { o->tasks = v; select(); },
      "run the protocol on these tasks (comma-separated names or scene files)");
  CLI::Option* filter = app.add_option_function<std::string>(
      "--filter", [o, select](const std::string& v) { o->filter = v; select(); },
      "run the protocol on the tasks whose name matches this regular expression");
  CLI::Option* resume = app.add_option_function<std::string>(
      "--resume", [o, select](const std::string& v) { o->resume = v; select(); },
      "continue the interrupted protocol of this run folder (its manifest.json sets the runs)");
  CLI::Option* reproduce = app.add_option_function<std::string>(
      "--reproduce", [o, select](const std::string& v) { o->reproduce = v; select(); },
      "rerun the exact configuration of this run folder (its manifest.json) into a new --out");
  CLI::Option* repeats = app.add_option("--repeats", o->repeats, "runs per task and planner")
                             ->check(CLI::PositiveNumber)
                             ->capture_default_str();
  CLI::Option* jobs =
      app.add_option("--jobs", o->jobs, "runs in parallel (default: the number of cores)")
          ->check(CLI::PositiveNumber);
  CLI::Option* out = app.add_option(
      "--out", o->out, "the new run folder (default: results/runs/<YYYYmmdd-HHMMSS>); must not exist");
  CLI::Option* shard = app.add_option(
      "--shard", o->shard, "K/N: run only the K-th of N disjoint slices of the run list");
  CLI::Option* no_plots =
      app.add_flag("--no-plots", o->no_plots, "do not draw plots/ (charts, montage, plans)");
  CLI::Option* planners_file = app.add_option(
      "--planners", o->planners_file,
      "a JSON file of external planners (name, command, description, working_dir, environment; "
      "docs/external-planners.md) whose names --planner then accepts");
  CLI::Option* scene_format = app.add_option(
      "--scene-format", o->scene_format,
      "json or rai: the scene file the exec:NAME=COMMAND planner gets (rai: a .g file written by "
      "export-rai, the JSON where the scene cannot be exported; default json)");
  for (CLI::Option* opt : {all, suite, tasks, filter, resume, reproduce, repeats, jobs, out, shard,
                           no_plots, planners_file, scene_format}) {
    opt->group(group);
    opt->excludes("--scene");
  }
  all->excludes(tasks, filter, resume);
  tasks->excludes(filter, resume);
  filter->excludes(resume);
  suite->excludes(resume);
  // A resumed protocol is the one recorded in its manifest: nothing may redefine it.
  resume->excludes(repeats, out, shard, planners_file, scene_format);
  resume->excludes(planning->seed_option, planning->timeout_option, planning->planner_option,
                   planning->no_shortening_option, planning->set_option, planning->params_option,
                   planning->variants_option, planning->clearance_option);
  // Likewise a reproduced one.
  reproduce->excludes(all, suite, tasks, filter, resume);
  reproduce->excludes(repeats, shard, scene_format);
  reproduce->excludes(planning->seed_option, planning->timeout_option, planning->planner_option,
                      planning->no_shortening_option, planning->set_option,
                      planning->params_option, planning->variants_option, planning->clearance_option);
}

void add_table_command(CLI::App& app, Action& action) {
  struct Options {
    std::vector<std::string> dirs;
    std::string out;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "table", "rebuild table.csv, table.md and the OMPL benchmark logs (logs/ompl/<task>.log) "
               "from run folders' runs.csv; several folders (shards) are merged into --out");
  sub->add_option("dirs", opts->dirs, "run folders")->required()->check(CLI::ExistingDirectory);
  sub->add_option("--out", opts->out, "folder for the merged runs.csv and tables");
  sub->callback([&action, opts] {
    action = [opts] {
      std::vector<fs::path> dirs(opts->dirs.begin(), opts->dirs.end());
      const std::optional<fs::path> out =
          opts->out.empty() ? std::nullopt : std::optional<fs::path>(opts->out);
      const benchmark::MergedRuns merged = benchmark::build_tables(dirs, out, paper_table_path());
      const fs::path where = out ? *out : dirs.front();
      if (merged.duplicates > 0)
        std::cerr << fmt::format("segman_bench: {} duplicate runs (same task, planner, repeat, "
                                 "seed) kept once\n",
                                 merged.duplicates);
      std::cout << fmt::format("{} runs from {} folder(s) -> {}, {}, {}\n", merged.records.size(),
                               dirs.size(), (where / "table.csv").string(),
                               (where / "table.md").string(),
                               (where / benchmark::OmplLogParameters{}.folder / "*.log").string());
      return kExitOk;
    };
  });
}

}  // namespace segman::app
