#include "benchmark/manifest.hpp"

#include "scene/input_file.hpp"

#include "benchmark/csv.hpp"
#include "benchmark/sha256.hpp"
#include "manipulation_plan/validator.hpp"
#include "parameter_table/parameter_table.hpp"
#include "scene/input_error.hpp"
#include "world/world_parameters.hpp"

#include <CGAL/version.h>
#include <Eigen/Core>
#include <box2d/box2d.h>
#include <nlopt.h>
#include <ompl/config.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <thread>

#ifndef SEGMAN_SOURCE_DIR
#error "SEGMAN_SOURCE_DIR must name the source tree (lib/benchmark/CMakeLists.txt)"
#endif

namespace segman::benchmark {

namespace {

constexpr int kManifestVersion = 2;
constexpr const char* kCheckout = "checkout";
constexpr const char* kRunFolder = "run_folder";

/// The versions of the libraries the planners are built on.
nlohmann::ordered_json library_versions() {
  int major = 0, minor = 0, bugfix = 0;
  nlopt_version(&major, &minor, &bugfix);
  // Debian's OMPL 1.5 leaves OMPL_VERSION empty; the numbers are set.
  return {{"ompl", std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                       std::to_string(OMPL_PATCH_VERSION)},
          {"box2d", std::to_string(b2_version.major) + "." + std::to_string(b2_version.minor) + "." +
                        std::to_string(b2_version.revision)},
          {"cgal", CGAL_VERSION_STR},
          {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                        "." + std::to_string(EIGEN_MINOR_VERSION)},
          {"nlopt", std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix)},
          {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                std::to_string(NLOHMANN_JSON_VERSION_PATCH)}};
}

/// `file` under the checkout: relative to it; else relative to the run folder.
std::pair<std::string, std::string> portable_path(const std::filesystem::path& file,
                                                  const std::filesystem::path& run_dir) {
  namespace fs = std::filesystem;
  const fs::path absolute = fs::weakly_canonical(fs::absolute(file));
  const fs::path checkout = fs::weakly_canonical(fs::path(SEGMAN_SOURCE_DIR));
  const fs::path inside = absolute.lexically_relative(checkout);
  if (!inside.empty() && *inside.begin() != "..") return {inside.generic_string(), kCheckout};
  const fs::path from_run = absolute.lexically_relative(fs::weakly_canonical(fs::absolute(run_dir)));
  return {from_run.generic_string(), kRunFolder};
}

/// A command-line argument as the manifest keeps it: an absolute path (alone, or the value of
/// `--name=VALUE`) as portable_path writes it, the working folder standing for the run folder;
/// where the checkout or a run folder lies is the machine's, not the run's.
std::string portable_argument(const std::string& argument) {
  const std::size_t equals = argument.rfind("--", 0) == 0 ? argument.find('=') : std::string::npos;
  const std::string prefix = equals == std::string::npos ? "" : argument.substr(0, equals + 1);
  const std::filesystem::path value = argument.substr(prefix.size());
  if (!value.is_absolute()) return argument;
  return prefix + portable_path(value, std::filesystem::current_path()).first;
}

/// Where a recorded scene file (or working folder) is now (portable_path's inverse; a format 1 absolute path as is).
std::filesystem::path resolve_recorded(const std::string& recorded, const std::string& root,
                                       const std::filesystem::path& run_dir) {
  namespace fs = std::filesystem;
  fs::path file = recorded;
  if (file.is_relative()) {
    file = root == kCheckout ? fs::path(SEGMAN_SOURCE_DIR) / recorded : run_dir / recorded;
    file = file.lexically_normal();
  }
  // A run folder in another clone, or moved: the same trailing path near it.
  return fs::exists(file) ? file : locate_moved_file(recorded, run_dir);
}
constexpr const char* kSeedRule = "seed = base seed + repeat, repeat = 0 .. repeats-1";

/// The first line printed by `command`, or "" when it fails.
std::string command_output(const std::string& command) {
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return "";
  std::array<char, 256> buffer{};
  std::string out;
  if (std::fgets(buffer.data(), buffer.size(), pipe)) out = buffer.data();
  while (std::fgets(buffer.data(), buffer.size(), pipe)) {
  }
  const int status = ::pclose(pipe);
  if (status != 0) return "";
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string read_cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
  }
  return "unknown";
}

std::string joined(const std::vector<std::string>& argv) {
  std::string line;
  for (const auto& a : argv) {
    const bool plain = !a.empty() && a.find_first_of(" \t'\"\\$`*?;&|<>()") == std::string::npos;
    if (!line.empty()) line += ' ';
    line += plain ? a : "'" + a + "'";
  }
  return line;
}

nlohmann::ordered_json session_json(const Session& s) {
  return {{"command_line", joined(s.argv)},
          {"argv", s.argv},
          {"jobs", s.jobs},
          {"git_commit", s.git_commit},
          {"git_dirty", s.git_dirty},
          {"compiler", s.compiler},
          {"build_type", s.build_type},
          {"machine", {{"hostname", s.hostname}, {"cores", s.cores}, {"cpu_model", s.cpu_model}}},
          {"start_time", s.start_time},
          {"end_time", s.end_time},
          {"interrupted", s.interrupted}};
}

}  // namespace

std::vector<std::string> ProtocolConfig::task_names() const {
  std::vector<std::string> names;
  for (const auto& t : tasks) names.push_back(t.task);
  return names;
}

std::vector<std::string> ProtocolConfig::planner_names() const {
  std::vector<std::string> names;
  for (const auto& v : variants) names.push_back(v.name);
  for (const auto& e : external_planners) names.push_back(e.name);
  return names;
}

std::vector<RunSpec> ProtocolConfig::run_list() const {
  return make_run_list(task_names(), planner_names(), repeats, base_seed, shard);
}

std::string local_time_now(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  std::array<char, 32> text{};
  std::strftime(text.data(), text.size(), format, &local);
  return text.data();
}

Session Session::starting_now(std::vector<std::string> argv, int jobs) {
  Session s;
  s.argv = std::move(argv);
  // The executable by its name: where it lies is the machine's, not the run's.
  if (!s.argv.empty()) s.argv.front() = std::filesystem::path(s.argv.front()).filename().string();
  for (std::size_t i = 1; i < s.argv.size(); ++i) s.argv[i] = portable_argument(s.argv[i]);
  s.jobs = jobs;
  const std::string git = std::string("git -C '") + SEGMAN_SOURCE_DIR + "' ";
  if (const auto commit = command_output(git + "rev-parse HEAD 2>/dev/null"); !commit.empty()) {
    s.git_commit = commit;
    s.git_dirty = !command_output(git + "status --porcelain --untracked-files=no 2>/dev/null").empty();
  }
  s.compiler = SEGMAN_COMPILER;
  s.build_type = SEGMAN_BUILD_TYPE;
  std::array<char, 256> host{};
  s.hostname = ::gethostname(host.data(), host.size() - 1) == 0 ? host.data() : "unknown";
  s.cores = static_cast<int>(std::thread::hardware_concurrency());
  s.cpu_model = read_cpu_model();
  s.start_time = iso_time_now();
  return s;
}

Manifest::Manifest(const ProtocolConfig& protocol, const Session& session,
                   const std::filesystem::path& run_dir)
    : protocol_(protocol) {
  nlohmann::ordered_json tasks = nlohmann::ordered_json::array();
  for (auto& t : protocol_.tasks) {
    if (t.sha256.empty()) t.sha256 = sha256_of_file(t.scene_file);
    const auto [path, root] = portable_path(t.scene_file, run_dir);
    tasks.push_back({{"task", t.task}, {"scene_file", path}, {"scene_root", root}, {"sha256", t.sha256}});
  }
  nlohmann::ordered_json variants = nlohmann::ordered_json::array();
  bool all_shorten = true;
  for (const auto& v : protocol_.variants) {
    const ConfiguredPlanner made = configure_planner(v);
    all_shorten = all_shorten && made.shortening.enabled;
    variants.push_back({{"name", v.name},
                        {"planner", v.base},
                        {"overrides", v.overrides},
                        {"parameters", made.parameters}});
  }
  json_ = {{"format_version", kManifestVersion},
           {"seed", protocol.base_seed},
           {"seed_rule", kSeedRule},
           {"repeats", protocol.repeats},
           {"timeout_s", protocol.timeout_s},
           {"shard", protocol.shard.to_string()},
           {"plan_shortening", all_shorten},
           {"clearance_m", protocol.clearance_m},
           {"planners", protocol_.planner_names()},
           {"planner_variants", variants},
           {"tasks", tasks},
           {"rules",
            {{"validator_tolerances", parameters_to_json(ValidatorTolerances{})},
             {"world", parameters_to_json(WorldParameters{})}}},
           {"runs", protocol.run_list().size()}};
  if (!protocol.external_planners.empty()) {
    auto& external = json_["external_planners"] = nlohmann::ordered_json::array();
    for (const auto& planner : protocol.external_planners) {
      // The working folder as the scene files: relative to the checkout or to the run folder, so
      // that a committed manifest names no machine's absolute path.
      nlohmann::ordered_json entry = planner.to_json();
      const auto [path, root] = portable_path(planner.working_dir, run_dir);
      entry["working_dir"] = path;
      entry["working_dir_root"] = root;
      external.push_back(std::move(entry));
    }
  }
  json_.update(session_json(session));
  json_["build"] = {{"compiler", SEGMAN_COMPILER},
                    {"build_type", SEGMAN_BUILD_TYPE},
                    {"cxx_flags", SEGMAN_CXX_FLAGS},
                    {"libraries", library_versions()}};
  json_["resumes"] = nlohmann::ordered_json::array();
}

void Manifest::check_scene_hashes(const std::filesystem::path& path) const {
  for (std::size_t i = 0; i < protocol_.tasks.size(); ++i) {
    const auto& t = protocol_.tasks[i];
    if (t.sha256.empty()) continue;
    const std::string now = sha256_of_file(t.scene_file);
    if (now != t.sha256)
      throw InputError(path.string(), "tasks[" + std::to_string(i) + "].sha256",
                       "the scene of task " + quote(t.task) + " (" + quote(t.scene_file.string()) +
                           ") changed since the protocol started (SHA-256 " + now.substr(0, 12) +
                           "..., recorded " + t.sha256.substr(0, 12) + "...)");
  }
}

Manifest Manifest::load(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "", "cannot open (is this a run folder?)");
  nlohmann::ordered_json json;
  try {
    json = nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::ordered_json::exception& e) {
    throw InputError(path.string(), "", std::string("malformed manifest: ") + e.what());
  }
  return from_json(std::move(json), path);
}

Manifest Manifest::from_json(nlohmann::ordered_json json, const std::filesystem::path& path) {
  Manifest m;
  m.json_ = std::move(json);
  try {
    const int version = m.json_.at("format_version").get<int>();
    if (version != 1 && version != kManifestVersion)
      throw InputError(path.string(), "format_version", "unsupported");
    ProtocolConfig& p = m.protocol_;
    const std::filesystem::path run_dir = path.parent_path();
    for (const auto& t : m.json_.at("tasks"))
      p.tasks.push_back({t.at("task").get<std::string>(),
                         resolve_recorded(t.at("scene_file").get<std::string>(),
                                          t.value("scene_root", std::string(kCheckout)), run_dir),
                         t.value("sha256", std::string())});
    if (m.json_.contains("planner_variants")) {
      for (const auto& v : m.json_.at("planner_variants"))
        p.variants.push_back({v.at("name").get<std::string>(), v.at("planner").get<std::string>(),
                              v.value("overrides", nlohmann::json::object())});
    } else {
      // Format 1: registered planners with their defaults; shortening as "plan_shortening" says
      // (absent: written before the shortening existed, its runs were not shortened).
      const bool shortened = m.json_.value("plan_shortening", false);
      for (const auto& name : m.json_.at("planners").get<std::vector<std::string>>()) {
        PlannerVariant v{name, name};
        if (!shortened) v.overrides = {{"shortening", {{"enabled", false}}}};
        p.variants.push_back(std::move(v));
      }
    }
    p.repeats = m.json_.at("repeats").get<int>();
    p.base_seed = m.json_.at("seed").get<std::uint64_t>();
    p.timeout_s = m.json_.at("timeout_s").get<double>();
    p.shard = Shard::parse(m.json_.at("shard").get<std::string>());
    if (m.json_.contains("external_planners"))
      for (std::size_t i = 0; i < m.json_["external_planners"].size(); ++i) {
        nlohmann::json entry = m.json_["external_planners"][i];
        // Absent in manifests that recorded the working folder as an absolute path.
        const std::string root = entry.value("working_dir_root", std::string(kCheckout));
        entry.erase("working_dir_root");
        ExternalPlanner planner =
            ExternalPlanner::from_json(entry, path.string(), "external_planners[" + std::to_string(i) + "]");
        planner.working_dir = resolve_recorded(planner.working_dir.string(), root, run_dir);
        p.external_planners.push_back(std::move(planner));
      }
    p.clearance_m = m.json_.value("clearance_m", 0.0);
    if (!m.json_.contains("resumes")) m.json_["resumes"] = nlohmann::ordered_json::array();
  } catch (const nlohmann::ordered_json::exception& e) {
    throw InputError(path.string(), "", std::string("malformed manifest: ") + e.what());
  }
  return m;
}

void Manifest::add_resume(const Session& session) { json_["resumes"].push_back(session_json(session)); }

void Manifest::end_session(const std::string& end_time, bool interrupted) {
  nlohmann::ordered_json& latest = json_["resumes"].empty() ? json_ : json_["resumes"].back();
  latest["end_time"] = end_time;
  latest["interrupted"] = interrupted;
}

void Manifest::save(const std::filesystem::path& path) const {
  write_file_atomically(path, json_.dump(2) + "\n");
}

}  // namespace segman::benchmark
