// A run's own process: started by fork + exec, in its own process group (a Ctrl-C at the terminal
// reaches the runner only, which then stops the runs itself), killed by the kernel if the runner
// dies (PR_SET_PDEATHSIG: a `kill -9` of the runner leaves no orphan planning on), with stdout
// and stderr going to a log file. Reaped with wait4 for its exit status and peak memory.
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace segman::benchmark {

/// How a child ended.
struct ChildExit {
  bool signaled = false;     ///< killed by a signal (then `signal` is set), else exited
  int exit_code = 0;         ///< when exited
  int signal = 0;            ///< when signaled
  double peak_rss_mib = 0.0; ///< max resident set size (wait4's ru_maxrss)
};

/// "SIGABRT (Aborted)" for a signal number.
std::string describe_signal(int signal);

/// What a child may get besides the defaults (the runner's working folder and environment, no
/// file size limit): an external planner's (external_planner.hpp).
struct SpawnExtras {
  std::filesystem::path working_dir;               ///< empty: the runner's
  std::vector<std::string> environment;            ///< "KEY=VALUE" added to (or replacing in) the runner's
  std::uint64_t max_file_bytes = 0;                ///< RLIMIT_FSIZE; 0: none
};

class ChildProcess {
 public:
  /// Starts `argv` (argv[0] is the executable path) with stdin from /dev/null and stdout+stderr
  /// appended to `log_file`; `signal_mask` is the mask the child starts with (the caller's
  /// unblocked mask, since the runner blocks the signals it waits for). Throws std::system_error
  /// when fork fails or the log cannot be opened; an exec failure shows as exit code 127.
  static ChildProcess spawn(const std::vector<std::string>& argv,
                            const std::filesystem::path& log_file, const sigset_t& signal_mask,
                            const SpawnExtras& extras = {});

  pid_t pid() const { return pid_; }
  /// Sends `signal` to the child's process group (the child and anything it started). After the
  /// child is reaped, SIGKILL to the group ends what it left running (the group outlives its
  /// leader, so its id is not reused while a member lives).
  void signal_group(int signal) const;
  /// Reaps the child if it has ended (wait4, WNOHANG); nullopt while it runs.
  std::optional<ChildExit> try_reap();

 private:
  explicit ChildProcess(pid_t pid) : pid_(pid) {}
  pid_t pid_;
};

}  // namespace segman::benchmark
