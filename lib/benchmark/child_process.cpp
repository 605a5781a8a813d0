#include "benchmark/child_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <system_error>

extern char** environ;

namespace segman::benchmark {

std::string describe_signal(int signal) {
  const char* abbrev = sigabbrev_np(signal);
  const char* text = sigdescr_np(signal);
  std::string name = abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(signal);
  if (text) name += std::string(" (") + text + ")";
  return name;
}

ChildProcess ChildProcess::spawn(const std::vector<std::string>& argv,
                                 const std::filesystem::path& log_file,
                                 const sigset_t& signal_mask, const SpawnExtras& extras) {
  // Everything the child needs is prepared before fork: between fork and exec only
  // async-signal-safe calls are allowed.
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int log = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw std::system_error(errno, std::generic_category(), "open " + log_file.string());
  const pid_t parent = ::getpid();
  // The environment: the runner's, with the extras' variables added or replaced.
  std::vector<std::string> environment;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    const std::string key = entry.substr(0, entry.find('=') + 1);
    bool replaced = false;
    for (const auto& extra : extras.environment) replaced = replaced || extra.rfind(key, 0) == 0;
    if (!replaced) environment.push_back(entry);
  }
  environment.insert(environment.end(), extras.environment.begin(), extras.environment.end());
  std::vector<char*> envp;
  for (auto& e : environment) envp.push_back(e.data());
  envp.push_back(nullptr);

  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(log);
    throw std::system_error(error, std::generic_category(), "fork");
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the runner died before prctl took effect
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, STDIN_FILENO);
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGCHLD, SIGXFSZ})
      ::sigaction(s, &default_action, nullptr);
    ::sigprocmask(SIG_SETMASK, &signal_mask, nullptr);
    if (extras.max_file_bytes > 0) {
      const rlimit limit{extras.max_file_bytes, extras.max_file_bytes};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    if (!extras.working_dir.empty() && ::chdir(extras.working_dir.c_str()) != 0) {
      static constexpr char kNoFolder[] = "segman_bench runner: cannot enter the working folder\n";
      [[maybe_unused]] const auto ignored = ::write(STDERR_FILENO, kNoFolder, sizeof kNoFolder - 1);
      ::_exit(127);
    }
    ::execve(args[0], args.data(), envp.data());
    static constexpr char kExecFailed[] = "segman_bench runner: exec failed\n";
    [[maybe_unused]] const auto ignored = ::write(STDERR_FILENO, kExecFailed, sizeof kExecFailed - 1);
    ::_exit(127);
  }
  // Also set the group from the parent, so that signal_group works even before the child ran.
  ::setpgid(pid, pid);
  ::close(log);
  return ChildProcess(pid);
}

void ChildProcess::signal_group(int signal) const { ::kill(-pid_, signal); }

std::optional<ChildExit> ChildProcess::try_reap() {
  int status = 0;
  rusage usage{};
  const pid_t done = ::wait4(pid_, &status, WNOHANG, &usage);
  if (done != pid_) return std::nullopt;
  ChildExit exit;
  exit.signaled = WIFSIGNALED(status);
  exit.signal = exit.signaled ? WTERMSIG(status) : 0;
  exit.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 0;
  exit.peak_rss_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
  return exit;
}

}  // namespace segman::benchmark
