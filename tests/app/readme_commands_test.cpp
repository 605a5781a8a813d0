// The README's runnable commands work as written: every fenced block marked `sh runnable` runs,
// line by line, with `build/` standing for this build's folder and `/tmp/` for a fresh temporary
// folder of the test's, and every line exits 0. (The README's two set-up-to-result commands are
// what CI itself runs: .ci/run.)
#include "benchmark/bench_process.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

using namespace segman::benchmark::testing;

namespace {

std::vector<std::string> runnable_blocks(const std::string& markdown) {
  static const std::regex block("```sh runnable\n([\\s\\S]*?)```");
  std::vector<std::string> blocks;
  for (auto it = std::sregex_iterator(markdown.begin(), markdown.end(), block);
       it != std::sregex_iterator(); ++it)
    blocks.push_back((*it)[1]);
  return blocks;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

}  // namespace

TEST_CASE("README: every runnable command works as written", "[app][readme]") {
  const fs::path readme = fs::path(SEGMAN_SCENES_DIR).parent_path() / "README.md";
  const auto blocks = runnable_blocks(read_text(readme));
  REQUIRE(blocks.size() >= 2);
  const std::string build_dir = fs::path(SEGMAN_BENCH_EXE).parent_path().string() + "/";
  for (const std::string& block : blocks) {
    TempDir tmp;
    std::string script = replace_all(block, "/tmp/", tmp.path().string() + "/");
    script = std::regex_replace(script, std::regex("(^|\\s)build/"), "$1" + build_dir);
    const fs::path file = tmp / "block.sh";
    { std::ofstream(file) << "set -e\ncd '" << readme.parent_path().string() << "'\n" << script; }
    const std::string command = "bash '" + file.string() + "' >'" + (tmp / "out.txt").string() +
                                "' 2>&1";
    const int status = std::system(command.c_str());
    INFO("block:\n" << block << "\noutput:\n" << read_text(tmp / "out.txt"));
    CHECK(status == 0);
  }
}
