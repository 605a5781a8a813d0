// Reading table.csv and runs.csv: quoting, line ends, partial files and malformed cells.
#include "plot/result_files.hpp"
#include "plot_test_support.hpp"
#include "scene/input_error.hpp"

#include <catch2/catch.hpp>

using namespace segman;
using namespace segman::plot;

TEST_CASE("CSV: quoted fields keep commas, quotes and line breaks, and CRLF ends lines") {
  const CsvTable t = parse_csv("a,b,c\r\n\"x,1\",\"say \"\"hi\"\"\",\"two\nlines\"\r\n,,\r\n", "t.csv");
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[0] == std::vector<std::string>{"x,1", "say \"hi\"", "two\nlines"});
  CHECK(t.rows[1] == std::vector<std::string>{"", "", ""});
  CHECK(t.column("c") == 2);
  CHECK_THROWS_WITH(t.column("d"), "t.csv: d: missing column");
}

TEST_CASE("CSV: a last line without its line break is kept when complete, dropped when cut") {
  CHECK(parse_csv("a,b\n1,2", "t.csv").rows.size() == 1);
  CHECK(parse_csv("a,b\n1,2\n3", "t.csv").rows.size() == 1);
  CHECK_THROWS_WITH(parse_csv("a,b\n1,2\n3\n", "t.csv"), "t.csv: line 3: 1 fields, the header has 2");
  CHECK_THROWS_AS(parse_csv("", "t.csv"), InputError);
}

TEST_CASE("table.csv: empty and '-' cells are no value, and a bad number names line and column") {
  segman::plot_test::ScratchDir dir("table");
  dir.write("table.csv",
            "task,paper_name,category,planner,mean_s,std_s,solved_pct,pnp_count,extra\n"
            "maze,Maze Hard,no-obstacle,Levit-Random,,-,0,,ignored\n"
            "maze,Maze Hard,no-obstacle,SeGMan,3.96,1.94,100,18.2,ignored\n");
  const auto rows = read_result_table(dir.path / "table.csv");
  REQUIRE(rows.size() == 2);
  CHECK_FALSE(rows[0].mean_s.has_value());
  CHECK_FALSE(rows[0].std_s.has_value());
  CHECK(rows[0].solved_pct == 0.0);
  CHECK(rows[1].mean_s == 3.96);
  CHECK(rows[1].pnp_count == 18.2);
  dir.write("bad.csv",
            "task,paper_name,category,planner,mean_s,std_s,solved_pct,pnp_count\n"
            "maze,Maze Hard,no-obstacle,SeGMan,fast,1.94,100,18.2\n");
  CHECK_THROWS_WITH(read_result_table(dir.path / "bad.csv"),
                    Catch::Contains("line 2: mean_s: not a number: 'fast'"));
  CHECK_THROWS_AS(read_result_table(dir.path / "missing.csv"), InputError);
}

TEST_CASE("runs.csv: columns found by name, and a missing file is no runs") {
  segman::plot_test::ScratchDir dir("runs");
  dir.write("runs.csv",
            "seed,task,paper_name,category,planner,repeat,status,time_s,pnp,plan_file\n"
            "18446744073709551615,corner,Corner,no-obstacle,segman,3,solved,0.5,2,plans/x.json\n"
            "4,corner,Corner,no-obstacle,segman,4,timeout,1000,,\n");
  const auto runs = read_runs(dir.path / "runs.csv");
  REQUIRE(runs.size() == 2);
  CHECK(runs[0].seed == 18446744073709551615ull);
  CHECK(runs[0].repeat == 3);
  CHECK(runs[0].solved());
  CHECK(runs[0].pnp == 2.0);
  CHECK(runs[0].plan_file == "plans/x.json");
  CHECK_FALSE(runs[1].solved());
  CHECK_FALSE(runs[1].pnp.has_value());
  CHECK(read_runs(dir.path / "none.csv").empty());
}
