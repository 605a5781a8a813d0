// segman_plot's command line: pictures written, exit code 2 and one line on stderr for bad input.
#include "plot_test_support.hpp"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>

extern char** environ;

namespace fs = std::filesystem;

namespace {

/// build/segman_plot, beside build/segman_bench.
fs::path plot_exe() { return fs::path(SEGMAN_BENCH_EXE).parent_path() / "segman_plot"; }

struct Result {
  int exit_code = -1;
  std::string out, err;
};

Result run_plot(const std::vector<std::string>& args, const fs::path& capture) {
  REQUIRE(fs::is_regular_file(plot_exe()));  // build the segman_plot target first
  std::vector<std::string> argv{plot_exe().string()};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c_argv;
  for (auto& a : argv) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  const fs::path out = capture / "stdout.txt", err = capture / "stderr.txt";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, c_argv[0], &actions, nullptr, c_argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE(error == 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  const auto read = [](const fs::path& f) {
    std::ostringstream s;
    s << std::ifstream(f).rdbuf();
    return s.str();
  };
  return Result{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(out), read(err)};
}

bool one_line(const std::string& text) {
  return !text.empty() && text.find('\n') == text.size() - 1;
}

}  // namespace

TEST_CASE("segman_plot scene: writes the picture of a task by name, with DISPLAY unset") {
  ::unsetenv("DISPLAY");
  segman::plot_test::ScratchDir dir("cli_scene");
  const Result r = run_plot({"scene", "--scene", "corner", "--out", (dir.path / "c.png").string()},
                            dir.path);
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  REQUIRE(fs::exists(dir.path / "c.png"));
  const segman::plot::Image image = segman::plot::read_png(dir.path / "c.png");
  CHECK(image.width() == 410);
  const Result big = run_plot(
      {"--ppm", "50", "scene", "--scene", "corner", "--out", (dir.path / "d.png").string()},
      dir.path);
  CHECK(big.exit_code == 0);
  CHECK(segman::plot::read_png(dir.path / "d.png").width() == 205);
}

TEST_CASE("segman_plot: --help documents the subcommands") {
  segman::plot_test::ScratchDir dir("cli_help");
  const Result r = run_plot({"--help"}, dir.path);
  CHECK(r.exit_code == 0);
  for (const char* sub : {"scene", "montage", "charts", "planners", "run", "log", "forest", "animate"})
    CHECK_THAT(r.out, Catch::Contains(sub));
  // The search pictures name the trace they read and its rounds.
  for (const char* sub : {"log", "forest"}) {
    INFO("segman_plot " << sub << " --help");
    const Result help = run_plot({sub, "--help"}, dir.path);
    CHECK(help.exit_code == 0);
    CHECK_THAT(help.out, Catch::Contains("--dump-search"));
    CHECK_THAT(help.out, Catch::Contains("Phase II round"));
  }
}

TEST_CASE("segman_plot log and forest: pictures of the trace segman_bench wrote") {
  segman::plot_test::ScratchDir dir("cli_search");
  const std::string trace =
      (segman::plot_test::plot_data_dir() / "two-blocks-seed1.search.json").string();
  const std::vector<std::vector<std::string>> cases = {
      {"log", "--search", trace, "--out", (dir.path / "log.png").string()},
      {"log", "--search", trace, "--search-index", "1", "--object", "obj2", "--out",
       (dir.path / "log1.png").string()},
      {"forest", "--search", trace, "--out", (dir.path / "forest.png").string()},
      {"forest", "--search", trace, "--search-index", "1", "--out",
       (dir.path / "forest1.png").string()},
  };
  for (const auto& args : cases) {
    INFO("segman_plot " << args[0] << " ... " << args.back());
    const Result r = run_plot(args, dir.path);
    CHECK(r.exit_code == 0);
    CHECK(r.err.empty());
    REQUIRE(fs::exists(args.back()));
    CHECK(segman::plot::read_png(args.back()).width() > 400);
  }
  // A node without a LOG with polygons (node 3 was never expanded).
  const Result r = run_plot(
      {"log", "--search", trace, "--node", "3", "--out", (dir.path / "x.png").string()}, dir.path);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--node: node 3 has no LOG with polygons"));
}

TEST_CASE("segman_plot log and forest read a trace segman_bench writes now") {
  // The writer is the source of truth: a fresh trace (two-blocks solves in well under a second)
  // must read and render, not only the checked-in one.
  const fs::path bench = SEGMAN_BENCH_EXE;
  if (!fs::is_regular_file(bench)) {
    WARN("segman_bench is not built: skipped (build the segman_bench target)");
    return;
  }
  segman::plot_test::ScratchDir dir("cli_fresh_trace");
  const fs::path trace = dir.path / "trace.json";
  const std::string command = bench.string() + " --scene two-blocks --seed 1 --timeout 30 " +
                              "--dump-search " + trace.string() + " > " +
                              (dir.path / "bench.txt").string() + " 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  for (const char* sub : {"log", "forest"}) {
    INFO("segman_plot " << sub);
    const fs::path png = dir.path / (std::string(sub) + ".png");
    const Result r = run_plot({sub, "--search", trace.string(), "--out", png.string()}, dir.path);
    CHECK(r.err.empty());
    CHECK(r.exit_code == 0);
    CHECK(fs::exists(png));
  }
}

TEST_CASE("segman_plot: bad input is one line on stderr and exit code 2") {
  segman::plot_test::ScratchDir dir("cli_errors");
  dir.write("bad-plan.json", "{\"format_version\": 1}");
  dir.write("dump.json", R"({"nodes": [{"id": 0, "tree": 0, "score": 1}]})");
  const std::string out = (dir.path / "x.png").string();
  const std::vector<std::vector<std::string>> cases = {
      {"scene", "--scene", "no-such-task", "--out", out},
      {"scene", "--scene", "corner", "--plan", (dir.path / "bad-plan.json").string(), "--out", out},
      {"scene", "--scene", "corner", "--out", (dir.path / "no" / "such" / "dir.png").string()},
      {"montage", "--run", dir.path.string(), "--out", out},
      {"charts", "--run", dir.path.string(), "--out-dir", (dir.path / "c").string()},
      {"planners", "--run", dir.path.string(), "--out", out},
      {"log", "--search", (dir.path / "dump.json").string(), "--out", out},
      {"forest", "--search", (dir.path / "missing.json").string(), "--out", out},
      {"scene", "--scene", "corner"},
      {"--ppm", "0", "scene", "--scene", "corner", "--out", out},
      {"unknown-command"},
  };
  for (const auto& args : cases) {
    std::string line;
    for (const auto& a : args) line += a + " ";
    INFO("segman_plot " << line);
    const Result r = run_plot(args, dir.path);
    CHECK(r.exit_code == 2);
    CHECK(one_line(r.err));
    CHECK_THAT(r.err, Catch::StartsWith("segman_plot: "));
  }
}
