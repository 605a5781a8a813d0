#include "benchmark/manifest.hpp"

#include "scene/input_file.hpp"

#include "benchmark/csv.hpp"
#include "scene/input_error.hpp"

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

constexpr int kManifestVersion = 1;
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

std::vector<RunSpec> ProtocolConfig::run_list() const {
  return make_run_list(task_names(), planners, repeats, base_seed, shard);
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

Manifest::Manifest(const ProtocolConfig& protocol, const Session& session) : protocol_(protocol) {
  nlohmann::ordered_json tasks = nlohmann::ordered_json::array();
  for (const auto& t : protocol.tasks)
    tasks.push_back({{"task", t.task}, {"scene_file", t.scene_file.string()}});
  json_ = {{"format_version", kManifestVersion},
           {"seed", protocol.base_seed},
           {"seed_rule", kSeedRule},
           {"repeats", protocol.repeats},
           {"timeout_s", protocol.timeout_s},
           {"shard", protocol.shard.to_string()},
           {"plan_shortening", protocol.plan_shortening},
           {"clearance_m", protocol.clearance_m},
           {"planners", protocol.planners},
           {"tasks", tasks},
           {"runs", protocol.run_list().size()}};
  if (!protocol.external_planners.empty()) {
    auto& external = json_["external_planners"] = nlohmann::ordered_json::array();
    for (const auto& planner : protocol.external_planners) external.push_back(planner.to_json());
  }
  json_.update(session_json(session));
  json_["resumes"] = nlohmann::ordered_json::array();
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
    if (m.json_.at("format_version").get<int>() != kManifestVersion)
      throw InputError(path.string(), "format_version", "unsupported");
    ProtocolConfig& p = m.protocol_;
    for (const auto& t : m.json_.at("tasks"))
      p.tasks.push_back({t.at("task").get<std::string>(),
                         locate_moved_file(t.at("scene_file").get<std::string>(), path.parent_path())});
    p.planners = m.json_.at("planners").get<std::vector<std::string>>();
    p.repeats = m.json_.at("repeats").get<int>();
    p.base_seed = m.json_.at("seed").get<std::uint64_t>();
    p.timeout_s = m.json_.at("timeout_s").get<double>();
    p.shard = Shard::parse(m.json_.at("shard").get<std::string>());
    p.plan_shortening = m.json_.value("plan_shortening", false);
    if (m.json_.contains("external_planners"))
      for (std::size_t i = 0; i < m.json_["external_planners"].size(); ++i)
        p.external_planners.push_back(ExternalPlanner::from_json(
            m.json_["external_planners"][i], path.string(), "external_planners[" + std::to_string(i) + "]"));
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
