#include "benchmark/ompl_log.hpp"

#include "benchmark/planner_variant.hpp"
#include "parameter_table/parameter_table.hpp"

#include "benchmark/csv.hpp"
#include "manipulation_plan/plan_json.hpp"
#include "manipulation_plan/polyline.hpp"
#include "planner/planner.hpp"
#include "scene/input_error.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <set>

namespace segman::benchmark {

namespace fs = std::filesystem;

namespace {

/// How many characters of a commit the version line shows (git's short form).
constexpr std::size_t kShortCommit = 7;

/// `text` as one whitespace-free word: the parser reads the host, the experiment name and the
/// version as the last word of their lines.
std::string word(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
    out += keep ? c : '_';
  }
  return out.empty() ? "unknown" : out;
}

/// `text` on one line: every value the parser reads is one line of the file.
std::string flat(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  return out;
}

template <typename T>
std::optional<T> field(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) return std::nullopt;
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // a manifest's odd field only leaves that fact out of the log
  }
}

std::string session_commit(const nlohmann::json& session) {
  std::string commit = field<std::string>(session, "git_commit").value_or("unknown");
  if (field<bool>(session, "git_dirty").value_or(false)) commit += "-dirty";
  return commit;
}

/// Calls `visit` on every session of a manifest, a merged folder's sources' included, in order.
void for_each_session(const nlohmann::json& manifest,
                      const std::function<void(const nlohmann::json&)>& visit, int depth = 0) {
  if (!manifest.is_object() || depth > 2) return;
  if (manifest.contains("merged_from") && manifest["merged_from"].is_array()) {
    for (const auto& source : manifest["merged_from"])
      if (source.is_object() && source.contains("manifest"))
        for_each_session(source["manifest"], visit, depth + 1);
    return;
  }
  visit(manifest);
  if (manifest.contains("resumes") && manifest["resumes"].is_array())
    for (const auto& resume : manifest["resumes"]) visit(resume);
}

/// The manifest that describes the protocol: the folder's own, or a merged folder's first source's.
const nlohmann::json* protocol_manifest(const nlohmann::json& manifest, int depth = 0) {
  if (!manifest.is_object() || depth > 2) return nullptr;
  if (!manifest.contains("merged_from")) return &manifest;
  const auto& sources = manifest["merged_from"];
  if (!sources.is_array() || sources.empty() || !sources[0].is_object() ||
      !sources[0].contains("manifest"))
    return nullptr;
  return protocol_manifest(sources[0]["manifest"], depth + 1);
}

std::string number(double value, const char* format) {
  return fmt::format(fmt::runtime(format), value);
}

/// The value of each property of ompl_run_properties() for one run, in that order.
std::vector<std::string> run_values(const OmplRun& run) {
  const RunRecord& r = run.record;
  std::vector<std::string> values{
      number(r.time_s, "{:.6f}"),
      r.status == RunStatus::Solved ? "1" : "0",
      std::to_string(static_cast<int>(r.status)),
      r.pnp ? std::to_string(*r.pnp) : "",
      number(r.peak_rss_mib, "{:.1f}"),
      run.solution_length_m ? number(*run.solution_length_m, "{:.4f}") : "",
      number(r.wall_s, "{:.6f}"),
      std::to_string(r.run.seed),
      std::to_string(r.run.repeat),
      r.object_path_m ? number(*r.object_path_m, "{:.4f}") : "",
      r.obstacle_path_m ? number(*r.obstacle_path_m, "{:.4f}") : "",
      r.agent_path_ratio ? number(*r.agent_path_ratio, "{:.4f}") : "",
      r.shortening_s ? number(*r.shortening_s, "{:.6f}") : ""};
  for (std::string& text : run_profile_texts(r.profile)) values.push_back(std::move(text));
  values.push_back(r.wall_clearance_m ? number(*r.wall_clearance_m, "{:.6f}") : "");
  values.push_back(r.body_clearance_m ? number(*r.body_clearance_m, "{:.6f}") : "");
  values.push_back(r.duration_s ? number(*r.duration_s, "{:.4f}") : "");
  return values;
}

/// The "common properties" of a planner: how its runs were made, the same in every log.
std::vector<std::string> planner_settings(const std::string& planner, const OmplRunFacts& facts) {
  std::vector<std::string> lines;
  const auto configuration = facts.planners.find(planner);
  const bool known = configuration != facts.planners.end();
  const std::string base = known ? configuration->second.base : planner;
  const std::string description = PlannerRegistry::instance().description(base);
  if (!description.empty()) lines.push_back("description = " + flat(description));
  if (known && base != planner) lines.push_back("variant of = " + flat(base));
  std::string commits;
  for (const auto& c : facts.commits) commits += (commits.empty() ? "" : ", ") + c;
  lines.push_back("commit = " + (commits.empty() ? facts.commit : commits));
  if (!known)
    lines.push_back("parameters = the defaults of its parameter structs at that commit");
  if (facts.timeout_s) lines.push_back(fmt::format("timeout = {} s", *facts.timeout_s));
  if (!facts.seed_rule.empty()) lines.push_back("seed rule = " + flat(facts.seed_rule));
  std::string selection = "--planner " + flat(planner);
  if (known && !configuration->second.arguments.empty()) {
    selection.clear();
    for (const auto& a : configuration->second.arguments)
      selection += (selection.empty() ? "" : " ") + flat(a);
  }
  lines.push_back(fmt::format("replay = segman_bench --scene TASK --seed SEED {}{}", selection,
                              facts.timeout_s ? fmt::format(" --timeout {}", *facts.timeout_s) : ""));
  // Every parameter value the runs were made with, one property each.
  if (known)
    for (const auto& [key, value] : configuration->second.parameters)
      lines.push_back(flat(key) + " = " + flat(value));
  return lines;
}

}  // namespace

OmplRunFacts ompl_run_facts(const nlohmann::json& manifest) {
  OmplRunFacts facts;
  for_each_session(manifest, [&facts](const nlohmann::json& session) {
    const std::string commit = session_commit(session);
    if (std::find(facts.commits.begin(), facts.commits.end(), commit) == facts.commits.end())
      facts.commits.push_back(commit);
  });
  const nlohmann::json* m = protocol_manifest(manifest);
  if (!m) return facts;
  facts.commit = session_commit(*m);
  if (m->contains("machine")) {
    const auto& machine = (*m)["machine"];
    facts.hostname = field<std::string>(machine, "hostname").value_or(facts.hostname);
    facts.cpu_model = field<std::string>(machine, "cpu_model").value_or("");
    facts.cores = field<int>(machine, "cores").value_or(0);
  }
  facts.start_time = field<std::string>(*m, "start_time").value_or(facts.start_time);
  facts.timeout_s = field<double>(*m, "timeout_s");
  facts.repeats = field<int>(*m, "repeats");
  facts.base_seed = field<std::uint64_t>(*m, "seed");
  facts.seed_rule = field<std::string>(*m, "seed_rule").value_or("");
  facts.compiler = field<std::string>(*m, "compiler").value_or("");
  facts.build_type = field<std::string>(*m, "build_type").value_or("");
  facts.command_line = field<std::string>(*m, "command_line").value_or("");
  if (m->contains("tasks") && (*m)["tasks"].is_array())
    for (const auto& t : (*m)["tasks"]) {
      const auto task = field<std::string>(t, "task");
      const auto file = field<std::string>(t, "scene_file");
      if (task && file) facts.scene_files.emplace_back(*task, *file);
    }
  if (const auto variants = m->find("planner_variants");
      variants != m->end() && variants->is_array()) {
    for (const auto& v : *variants) {
      const auto name = field<std::string>(v, "name");
      const auto base = field<std::string>(v, "planner");
      if (!name || !base) continue;
      OmplRunFacts::PlannerConfiguration configuration;
      configuration.base = *base;
      if (v.contains("parameters"))
        for (const auto& [key, value] : flatten_to_dotted_keys(v["parameters"]))
          configuration.parameters.emplace_back(key, value.is_string() ? value.get<std::string>()
                                                                       : value.dump());
      configuration.arguments = variant_arguments(
          {*name, *base, v.value("overrides", nlohmann::json::object())});
      facts.planners[*name] = std::move(configuration);
    }
  }
  return facts;
}

const std::vector<OmplRunProperty>& ompl_run_properties() {
  static const std::vector<OmplRunProperty> properties{
      {"time", "REAL"},         {"solved", "BOOLEAN"},        {"status", "ENUM"},
      {"pnp", "INTEGER"},       {"memory", "REAL"},           {"solution length", "REAL"},
      {"wall time", "REAL"},    {"seed", "INTEGER"},          {"repeat", "INTEGER"},
      {"object path length", "REAL"},  {"obstacle path length", "REAL"},
      {"path length ratio", "REAL"},   {"simplification time", "REAL"}};
  static const std::vector<OmplRunProperty> with_profile = [] {
    std::vector<OmplRunProperty> all = properties;
    for (const TimeBreakdownField& field : time_breakdown_fields())
      all.push_back({field.ompl_property, field.clock ? "REAL" : "INTEGER"});
    all.push_back({"wall clearance", "REAL"});
    all.push_back({"body clearance", "REAL"});
    all.push_back({"execution duration", "REAL"});
    return all;
  }();
  return with_profile;
}

std::string ompl_log_text(const std::string& experiment, const std::vector<OmplRun>& runs,
                          const std::vector<std::string>& planner_order, const OmplRunFacts& facts) {
  const OmplLogParameters parameters;
  const std::string task = runs.empty() ? experiment : runs.front().record.run.task;
  std::vector<std::string> planners = planner_order;
  std::map<std::string, std::vector<const OmplRun*>> by_planner;
  double total_s = 0.0;
  const OmplRun* first = runs.empty() ? nullptr : &runs.front();
  for (const auto& run : runs) {
    const std::string& p = run.record.run.planner;
    if (std::find(planners.begin(), planners.end(), p) == planners.end()) planners.push_back(p);
    by_planner[p].push_back(&run);
    total_s += run.record.wall_s;
  }
  planners.erase(std::remove_if(planners.begin(), planners.end(),
                                [&by_planner](const std::string& p) { return !by_planner.count(p); }),
                 planners.end());

  std::string log;
  const auto line = [&log](const std::string& text) { log += text + "\n"; };
  // The version is the short commit, with "-dirty" kept: builds of one commit compare equal.
  std::string commit = facts.commit;
  const std::string dirty = "-dirty";
  const bool is_dirty = commit.size() > dirty.size() &&
                        commit.compare(commit.size() - dirty.size(), dirty.size(), dirty) == 0;
  if (is_dirty) commit.resize(commit.size() - dirty.size());
  commit = commit.substr(0, kShortCommit) + (is_dirty ? dirty : "");
  line(fmt::format("{} version {}", parameters.library, word(commit)));
  line("Experiment " + word(experiment));
  line("Running on " + word(facts.hostname));
  line("Starting at " + flat(facts.start_time));

  line("<<<|");
  line("task = " + flat(task));
  if (first) {
    line("paper name = " + flat(first->record.paper_name));
    line("category = " + flat(first->record.category));
  }
  for (const auto& [t, file] : facts.scene_files)
    if (t == task) line("scene file = " + flat(file));
  std::string planner_list;
  for (const auto& p : planners) planner_list += (planner_list.empty() ? "" : ", ") + flat(p);
  line("planners = " + planner_list);
  if (facts.repeats) line(fmt::format("repeats = {}", *facts.repeats));
  if (!facts.seed_rule.empty()) line("seed rule = " + flat(facts.seed_rule));
  line("memory limit = none (peak RSS is measured, not limited)");
  line("commit = " + flat(facts.commit));
  if (!facts.compiler.empty()) line("compiler = " + flat(facts.compiler) + ", " + flat(facts.build_type));
  if (!facts.command_line.empty()) line("command line = " + flat(facts.command_line));
  line("status = solved: a plan the validator accepted; failed: the planner gave up; timeout: "
       "past the time limit; crashed: the run's process died; invalid: a plan the validator "
       "rejected");
  line("|>>>");
  line("<<<|");
  line("CPU model = " + flat(facts.cpu_model.empty() ? "unknown" : facts.cpu_model));
  line(fmt::format("cores = {}", facts.cores));
  line("|>>>");

  line(fmt::format("{} is the random seed", facts.base_seed.value_or(0)));
  line((facts.timeout_s ? fmt::format("{}", *facts.timeout_s) : "nan") + " seconds per run");
  line("inf MB per run");
  if (facts.repeats) line(fmt::format("{} runs per planner", *facts.repeats));
  line(fmt::format("{:.6f} seconds spent to collect the data", total_s));
  line("1 enum type");
  std::string status_enum = parameters.status_enum;
  for (const RunStatus s : {RunStatus::Solved, RunStatus::Failed, RunStatus::Timeout,
                            RunStatus::Crashed, RunStatus::Invalid}) {
    status_enum += "|";
    status_enum += to_string(s);
  }
  line(status_enum);
  line(fmt::format("{} planners", planners.size()));

  for (const auto& planner : planners) {
    std::vector<const OmplRun*> rows = by_planner[planner];
    std::stable_sort(rows.begin(), rows.end(), [](const OmplRun* a, const OmplRun* b) {
      return std::tie(a->record.run.repeat, a->record.run.seed) <
             std::tie(b->record.run.repeat, b->record.run.seed);
    });
    line(flat(planner));
    const auto settings = planner_settings(planner, facts);
    line(fmt::format("{} common properties", settings.size()));
    for (const auto& s : settings) line(s);
    line(fmt::format("{} properties for each run", ompl_run_properties().size()));
    for (const auto& p : ompl_run_properties()) line(p.name + " " + p.type);
    line(fmt::format("{} runs", rows.size()));
    for (const OmplRun* run : rows) {
      std::string values;
      for (const auto& v : run_values(*run)) values += v + "; ";
      line(values);
    }
    line(".");
  }
  return log;
}

std::vector<fs::path> write_ompl_logs(const fs::path& run_dir, const std::vector<RunRecord>& records,
                                      const std::vector<std::string>& task_order,
                                      const std::vector<std::string>& planner_order,
                                      const OmplRunFacts& facts) {
  std::vector<std::string> tasks = task_order;
  std::map<std::string, std::vector<OmplRun>> by_task;
  for (const auto& r : records) {
    if (std::find(tasks.begin(), tasks.end(), r.run.task) == tasks.end()) tasks.push_back(r.run.task);
    OmplRun run{r, r.agent_path_m};
    // A runs.csv older than its path columns: the agent's path from the plan file.
    if (r.status == RunStatus::Solved && !run.solution_length_m && !r.plan_file.empty()) {
      try {
        double length = 0.0;
        for (const auto& segment : load_plan(run_dir / r.plan_file).segments)
          length += path_length(segment.agent_path);
        run.solution_length_m = length;
      } catch (const InputError& e) {
        spdlog::warn("OMPL log: no solution length: {}", e.what());
      }
    }
    by_task[r.run.task].push_back(std::move(run));
  }
  const fs::path folder = run_dir / OmplLogParameters{}.folder;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw InputError(folder.string(), "", "cannot create: " + ec.message());
  std::vector<fs::path> written;
  std::set<std::string> names;
  for (const auto& task : tasks) {
    const auto runs = by_task.find(task);
    if (runs == by_task.end()) continue;
    // Two task names can map to one file name: the later one gets a suffix, no log is lost.
    std::string name = word(task);
    for (int n = 2; !names.insert(name).second; ++n) name = fmt::format("{}-{}", word(task), n);
    const fs::path file = folder / (name + ".log");
    write_file_atomically(file, ompl_log_text(name, runs->second, planner_order, facts));
    written.push_back(file);
  }
  return written;
}

}  // namespace segman::benchmark
