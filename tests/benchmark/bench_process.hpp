// Runs the built segman_bench (SEGMAN_BENCH_EXE) from the tests: the protocol is tested end to
// end, through its command line, as a researcher runs it.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace segman::benchmark::testing {

namespace fs = std::filesystem;

/// A fresh empty folder under the system temp dir, removed with its contents at scope exit.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "segman-bench-test-XXXXXX").string();
    REQUIRE(::mkdtemp(pattern.data()) != nullptr);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// segman_bench started in the background with stdout/stderr captured in files.
class BenchProcess {
 public:
  BenchProcess(const std::vector<std::string>& args, const fs::path& capture_dir)
      : out_(capture_dir / "stdout.txt"), err_(capture_dir / "stderr.txt") {
    // The shipped command line plus the diagnostic planners (tests/support/diagnostic_main.cpp).
    REQUIRE(fs::is_regular_file(SEGMAN_BENCH_DIAGNOSTICS_EXE));
    std::vector<std::string> argv{SEGMAN_BENCH_DIAGNOSTICS_EXE};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> c_argv;
    for (auto& a : argv) c_argv.push_back(a.data());
    c_argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int error = posix_spawn(&pid_, c_argv[0], &actions, nullptr, c_argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    REQUIRE(error == 0);
  }
  ~BenchProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }
  BenchProcess(const BenchProcess&) = delete;
  BenchProcess& operator=(const BenchProcess&) = delete;

  void signal(int s) const { ::kill(pid_, s); }
  /// Waits for the exit; returns the exit code, or 128 + signal when killed by a signal.
  int wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  std::string out() const { return read_text(out_); }
  std::string err() const { return read_text(err_); }

 private:
  fs::path out_, err_;
  pid_t pid_ = -1;
};

struct BenchResult {
  int exit_code;
  std::string out, err;
};

/// Runs segman_bench to completion.
inline BenchResult run_bench(const std::vector<std::string>& args, const fs::path& capture_dir) {
  BenchProcess p(args, capture_dir);
  const int code = p.wait();
  return {code, p.out(), p.err()};
}

/// Number of lines of a file (0 if it does not exist).
inline int line_count(const fs::path& file) {
  const std::string text = read_text(file);
  int lines = 0;
  for (const char c : text) lines += c == '\n';
  return lines;
}

}  // namespace segman::benchmark::testing
