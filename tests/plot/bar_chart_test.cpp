// Result charts: axis ranges and ticks worked out by hand, and a chart rendered from a
// hand-made table.csv whose bars are found, one per task and planner, at the heights the
// log-scale formula of bar_chart.hpp gives.
#include "plot/bar_chart.hpp"
#include "plot/result_charts.hpp"
#include "plot/result_files.hpp"
#include "plot/text_format.hpp"
#include "plot_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace segman::plot;
using segman::plot_test::describe;
using segman::plot_test::near_colour;

namespace {

BarChart one_series(AxisScale scale, std::vector<std::optional<Bar>> bars) {
  BarChart chart;
  chart.scale = scale;
  for (std::size_t i = 0; i < bars.size(); ++i) chart.groups.push_back(std::to_string(i));
  chart.series.push_back(BarSeries{"s", Rgba::hex(0x000000), std::move(bars)});
  return chart;
}

// Three tasks, two planners; alpha did not solve task-c (empty mean).
constexpr const char* kTable =
    "task,paper_name,category,planner,mean_s,std_s,solved_pct,pnp_count\n"
    "task-a,Task A,no-obstacle,alpha,1.0,,100,3\n"
    "task-a,Task A,no-obstacle,beta,10.0,,50,6\n"
    "task-b,Task B,no-obstacle,alpha,100,,100,2.5\n"
    "task-b,Task B,no-obstacle,beta,0.5,,100,4\n"
    "task-c,Task C,with-obstacle,alpha,,,0,\n"
    "task-c,Task C,with-obstacle,beta,300,,20,8\n";

}  // namespace

TEST_CASE("value axis: log range spans the decades around every value, error ends included") {
  const BarChart chart = one_series(
      AxisScale::Logarithmic,
      {Bar{0.62, 0.08, {}, {}}, Bar{4.0, 3.53, {}, {}}, Bar{378.93, 326.51, {}, {}}, std::nullopt});
  const ValueAxis axis = value_axis(chart);
  // lowest positive end 0.54 -> 0.1; highest 378.93 + 326.51 = 705.44 -> 1000
  CHECK(axis.min == Approx(0.1));
  CHECK(axis.max == Approx(1000.0));
  const auto major = axis.major_ticks();
  REQUIRE(major.size() == 5);
  CHECK(major.front() == Approx(0.1));
  CHECK(major.back() == Approx(1000.0));
  CHECK(axis.minor_ticks().size() == 4 * 8);  // 2..9 in each of the 4 decades
  CHECK(axis.tick_label(0.1) == "0.1");
  CHECK(axis.tick_label(1000.0) == "1000");
  CHECK(axis.fraction(10.0) == Approx(0.5));  // 2 of 4 decades
  CHECK(axis.fraction(0.01) == 0.0);          // clamped
  CHECK(axis.fraction(0.0) == 0.0);
}

TEST_CASE("value axis: linear range from 0 to the nice number above the largest value") {
  const ValueAxis axis =
      value_axis(one_series(AxisScale::Linear, {Bar{18.2, {}, {}, {}}, Bar{4.7, {}, {}, {}}}));
  CHECK(axis.min == 0.0);
  CHECK(axis.max == Approx(20.0));
  // step: the nice number above 20 / 5 = 4, i.e. 5
  const std::vector<double> expected{0, 5, 10, 15, 20};
  const auto ticks = axis.major_ticks();
  REQUIRE(ticks.size() == expected.size());
  for (std::size_t i = 0; i < ticks.size(); ++i) CHECK(ticks[i] == Approx(expected[i]));
  CHECK(value_axis(one_series(AxisScale::Linear, {Bar{51.0, {}, {}, {}}})).max == Approx(100.0));
  CHECK(value_axis(one_series(AxisScale::Linear, {Bar{2.1, {}, {}, {}}})).max == Approx(2.5));
}

TEST_CASE("number formats of titles and axes") {
  CHECK(format_seconds(0.624) == "0.62 s");
  CHECK(format_seconds(46.73) == "46.7 s");
  CHECK(format_seconds(378.93) == "379 s");
  CHECK(format_seconds(0.001) == "<0.01 s");
  CHECK(format_number(2.50, 2) == "2.5");
  CHECK(format_number(100.0, 2) == "100");
  CHECK(format_number(-0.001, 2) == "0");
  CHECK(format_power_of_ten(-2) == "0.01");
  CHECK(format_power_of_ten(3) == "1000");
  CHECK(format_power_of_ten(7) == "1e7");
}

TEST_CASE("time chart of a hand-made table.csv: one bar per task and planner at its log height") {
  segman::plot_test::ScratchDir dir("chart");
  dir.write("table.csv", kTable);
  ResultData data;
  data.ours = read_result_table(dir.path / "table.csv");
  REQUIRE(data.ours.size() == 6);

  ChartStyle style;  // default geometry: 560 px high, margins 84 (top) and 62 (bottom)
  BarChart chart = time_chart(data, style);
  REQUIRE(chart.groups == std::vector<std::string>{"Task A", "Task B", "Task C"});
  REQUIRE(chart.series.size() == 2);  // alpha, beta; no paper
  CHECK(chart.series[0].label == "alpha (this run)");
  CHECK_FALSE(chart.series[0].bars[2].has_value());  // alpha did not solve task-c
  chart.y_min = 0.1;
  chart.y_max = 1000.0;

  const BarChartLayout layout(chart, style);
  REQUIRE(layout.plot_bottom() == 498.0);
  REQUIRE(layout.plot_top() == 84.0);
  // y(v) = 498 - 414 (log10 v + 1) / 4
  const auto expected_y = [](double v) { return 498.0 - 414.0 * (std::log10(v) + 1.0) / 4.0; };
  CHECK(layout.value_y(10.0) == Approx(291.0));
  CHECK(layout.value_y(1.0) == Approx(394.5));

  Renderer& renderer = segman::plot_test::shared_renderer();
  const TextStyle text;
  const Image image = renderer.render(bar_chart_picture(chart, style, text, renderer.fonts()));
  REQUIRE(image.width() == layout.width());
  REQUIRE(image.height() == 560);

  // Along a row just above the x axis, the coloured runs are the bars: alpha, beta, alpha,
  // beta, beta (alpha's task-c bar is missing), each within its own bar span.
  const int row = static_cast<int>(layout.plot_bottom()) - 3;
  struct Run {
    int series, first, last;
  };
  std::vector<Run> runs;
  for (int x = static_cast<int>(layout.plot_left()) + 2; x < static_cast<int>(layout.plot_right());
       ++x) {
    int series = -1;
    for (int s = 0; s < 2; ++s)
      if (near_colour(image.pixel(x, row), chart.series[s].colour)) series = s;
    if (series < 0) continue;
    if (!runs.empty() && runs.back().series == series && runs.back().last == x - 1)
      runs.back().last = x;
    else
      runs.push_back({series, x, x});
  }
  const std::vector<std::pair<int, int>> bars{{0, 0}, {0, 1}, {1, 0}, {1, 1}, {2, 1}};
  REQUIRE(runs.size() == bars.size());
  const std::vector<double> values{1.0, 10.0, 100.0, 0.5, 300.0};
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const auto [group, series] = bars[i];
    INFO("bar " << i << ": group " << group << ", series " << series);
    CHECK(runs[i].series == series);
    const auto [x0, x1] = layout.bar_span(group, series);
    CHECK(std::abs(runs[i].first - x0) <= 1.0);
    CHECK(std::abs(runs[i].last + 1 - x1) <= 1.0);
    // Its top: the first row, from the top of the plot down, in the series colour.
    const int column = static_cast<int>(0.75 * x0 + 0.25 * x1);
    int top = -1;
    for (int y = static_cast<int>(layout.plot_top()); y <= row && top < 0; ++y)
      if (near_colour(image.pixel(column, y), chart.series[series].colour)) top = y;
    INFO("top row " << top << ", expected " << expected_y(values[i]) << ", pixel above "
                    << describe(image.pixel(column, top - 1)));
    CHECK(std::abs(top - expected_y(values[i])) <= 1.0);
  }
}

TEST_CASE("result charts: the paper's figures of the same planner are a second, lighter series") {
  segman::plot_test::ScratchDir dir("paper");
  dir.write("table.csv",
            "task,paper_name,category,planner,mean_s,std_s,solved_pct,pnp_count\n"
            "corner,Corner,no-obstacle,segman,0.5,0.1,100,3\n");
  dir.write("paper.csv",
            "task,paper_name,category,planner,mean_s,std_s,solved_pct,pnp_count\n"
            "corner,Corner,no-obstacle,SeGMan,0.62,0.08,100,3.7\n"
            "corner,Corner,no-obstacle,H-MaP,0.20,0.02,100,51.1\n");
  dir.write("runs.csv",
            "task,paper_name,category,planner,repeat,seed,status,time_s,wall_s,pnp,peak_rss_mib,"
            "plan_file,reason\n"
            "corner,Corner,no-obstacle,segman,0,1,solved,0.4,0.6,3,20,plans/a.json,\n"
            "corner,Corner,no-obstacle,segman,1,2,failed,0.9,1.0,,20,,no grasp\n"
            "corner,Corner,no-obstacle,segman,2,3,solved,0.6,0.8,3,20,plans/b.json,\n");
  ResultData data{read_result_table(dir.path / "table.csv"),
                  read_result_table(dir.path / "paper.csv"), read_runs(dir.path / "runs.csv")};
  const ChartStyle style;
  const BarChart time = time_chart(data, style);
  REQUIRE(time.series.size() == 2);
  CHECK(time.series[0].label == "SeGMan (this run)");
  CHECK(time.series[1].label == "SeGMan (paper)");
  CHECK(time.series[1].colour == mix(style.palette[0], Rgba::hex(0xFFFFFF), style.paper_tint));
  REQUIRE(time.series[1].bars[0].has_value());
  CHECK(time.series[1].bars[0]->value == 0.62);
  CHECK(time.series[1].bars[0]->error == 0.08);
  // The solved runs' times are the dots; the failed run is not.
  CHECK(time.series[0].bars[0]->samples == std::vector<double>{0.4, 0.6});
  CHECK(solved_chart(data, style).series[1].bars[0]->value == 100.0);
  CHECK(pnp_chart(data, style).series[1].bars[0]->value == 3.7);
  CHECK(pnp_chart(data, style).series[0].bars[0]->samples == std::vector<double>{3.0, 3.0});
}

TEST_CASE("path chart: the agent's mean path, the runs as dots, no paper series") {
  segman::plot_test::ScratchDir dir("path");
  dir.write("table.csv",
            "task,paper_name,category,planner,mean_s,std_s,solved_pct,pnp_count,agent_path_m\n"
            "corner,Corner,no-obstacle,segman,0.5,0.1,100,3,7.25\n");
  dir.write("paper.csv",
            "task,paper_name,category,planner,mean_s,std_s,solved_pct,pnp_count\n"
            "corner,Corner,no-obstacle,SeGMan,0.62,0.08,100,3.7\n");
  dir.write("runs.csv",
            "task,paper_name,category,planner,repeat,seed,status,time_s,wall_s,pnp,peak_rss_mib,"
            "plan_file,reason,agent_path_m\n"
            "corner,Corner,no-obstacle,segman,0,1,solved,0.4,0.6,3,20,plans/a.json,,7.0\n"
            "corner,Corner,no-obstacle,segman,1,2,solved,0.6,0.8,3,20,plans/b.json,,7.5\n");
  const ResultData data{read_result_table(dir.path / "table.csv"),
                        read_result_table(dir.path / "paper.csv"), read_runs(dir.path / "runs.csv")};
  const BarChart chart = path_chart(data, ChartStyle{});
  REQUIRE(chart.series.size() == 1);  // the paper reports no path lengths
  REQUIRE(chart.series[0].bars[0].has_value());
  CHECK(chart.series[0].bars[0]->value == 7.25);
  CHECK(chart.series[0].bars[0]->samples == std::vector<double>{7.0, 7.5});
}

TEST_CASE("time chart: where std > mean, the median of the runs and their min-max instead") {
  // Wall Hard's shape: a long tail (1, 2, 3, 40 s: mean 11.5, std 19.3) whose mean - std is
  // below zero, off a log axis; beside it a task whose std is below its mean keeps mean +- std.
  segman::plot_test::ScratchDir dir("tail");
  dir.write("table.csv",
            "task,paper_name,category,planner,mean_s,std_s,solved_pct,pnp_count\n"
            "tail,Tail,with-obstacle,segman,11.5,19.3,100,3\n"
            "even,Even,with-obstacle,segman,2.0,0.5,100,3\n");
  std::string runs =
      "task,paper_name,category,planner,repeat,seed,status,time_s,wall_s,pnp,peak_rss_mib,plan_file,reason\n";
  int repeat = 0;
  for (const char* time : {"1", "3", "2", "40"})
    runs += "tail,Tail,with-obstacle,segman," + std::to_string(repeat++) + ",1,solved," + time + ",1,3,20,p.json,\n";
  for (const char* time : {"1.5", "2.5"})
    runs += "even,Even,with-obstacle,segman," + std::to_string(repeat++) + ",1,solved," + time + ",1,3,20,p.json,\n";
  dir.write("runs.csv", runs);
  const ResultData data{read_result_table(dir.path / "table.csv"), {}, read_runs(dir.path / "runs.csv")};
  const ChartStyle style;
  BarChart chart = time_chart(data, style);
  REQUIRE(chart.series.size() == 1);
  const Bar& tail = chart.series[0].bars[0].value();
  CHECK(tail.value == 2.5);  // the median of 1, 2, 3, 40
  CHECK_FALSE(tail.error.has_value());
  CHECK(tail.range == BarRange{1.0, 40.0});
  const Bar& even = chart.series[0].bars[1].value();
  CHECK(even.value == 2.0);
  CHECK(even.error == 0.5);
  CHECK_FALSE(even.range.has_value());
  CHECK_THAT(chart.title, Catch::Contains("median and min-max where std > mean"));
  CHECK(chart.range_label == "median, min-max (std > mean)");

  // Drawn: the whisker in the range colour from 1 s up to 40 s over the tail's bar, none over
  // the other.
  chart.y_min = 0.1;
  chart.y_max = 100.0;
  const BarChartLayout layout(chart, style);
  Renderer& renderer = segman::plot_test::shared_renderer();
  const Image image = renderer.render(bar_chart_picture(chart, style, TextStyle{}, renderer.fonts()));
  const auto whisker_at = [&](int group, double value) {
    const auto [x0, x1] = layout.bar_span(group, 0);
    const int cx = static_cast<int>(0.5 * (x0 + x1));
    const int y = static_cast<int>(layout.value_y(value));
    for (int x = cx - 2; x <= cx + 2; ++x)
      if (near_colour(image.pixel(x, y), style.range_bar, 40)) return true;
    return false;
  };
  CHECK(whisker_at(0, 20.0));  // above the median bar, within the range
  CHECK(whisker_at(0, 1.5));   // inside the bar, below the median
  CHECK_FALSE(whisker_at(0, 60.0));
  CHECK_FALSE(whisker_at(1, 2.2));
}

TEST_CASE("scaling charts of a hand-made suite.csv: groups by numeric value, median bars with a "
          "whisker to the 90th percentile") {
  segman::plot_test::ScratchDir dir("scaling");
  // Rows out of numeric order ("16" sorts before "2" as text); the family rows are not scaling
  // rows; hmap has no median at 16 movables (no run); one cell count only: no cells chart.
  dir.write("suite.csv",
            "grouping,group,planner,tasks,runs,solved,solved_pct,median_s,p90_s,median_solved_s,"
            "mean_pnp\n"
            "family,grid,segman,3,3,3,100.0,1.000,4.000,1.000,2.00\n"
            "movables,2,segman,1,1,1,100.0,0.500,0.600,0.500,2.00\n"
            "movables,16,segman,1,1,0,0.0,30.000,30.000,,\n"
            "movables,2,hmap,1,1,1,100.0,0.200,0.200,0.200,9.00\n"
            "movables,0,segman,1,1,1,100.0,0.100,0.100,0.100,1.00\n"
            "cells,13,segman,3,3,3,100.0,1.000,4.000,1.000,2.00\n");
  const auto rows = read_suite_summary(dir.path / "suite.csv");
  REQUIRE(rows.size() == 6);
  CHECK(*rows[2].p90_s == 30.0);
  CHECK(scaling_groupings(rows) == std::vector<std::string>{"movables"});

  const ChartStyle style;
  const BarChart time = scaling_time_chart(rows, "movables", style);
  CHECK(time.groups == std::vector<std::string>{"0 movables", "2 movables", "16 movables"});
  REQUIRE(time.series.size() == 2);
  CHECK(time.series[0].label == "segman");
  CHECK(time.scale == AxisScale::Logarithmic);
  REQUIRE(time.series[0].bars[1].has_value());
  CHECK(time.series[0].bars[1]->value == 0.5);
  CHECK(time.series[0].bars[1]->range == BarRange{0.5, 0.6});
  CHECK_FALSE(time.series[1].bars[0].has_value());  // hmap did not run 0 movables
  CHECK(time.series[1].bars[1]->value == 0.2);
  const BarChart solved = scaling_solved_chart(rows, "movables", style);
  CHECK(solved.series[0].bars[2]->value == 0.0);
  CHECK(solved.series[0].bars[0]->value == 100.0);
  CHECK(read_suite_summary(dir.path / "missing.csv").empty());
}

TEST_CASE("planners' chart of a hand-made runs.csv: per planner the solved count, the medians of "
          "every run and of the solved runs, mean PnP and median agent path of the solved runs") {
  segman::plot_test::ScratchDir dir("planners");
  // alpha: three solved runs and a timeout; beta: one failure and one solved run without a path.
  dir.write("runs.csv",
            "task,paper_name,category,planner,repeat,seed,status,time_s,pnp,plan_file,"
            "agent_path_m\n"
            "a,A,no-obstacle,alpha,0,1,solved,0.5,2,,10\n"
            "a,A,no-obstacle,beta,0,1,failed,3.0,,,\n"
            "b,B,no-obstacle,alpha,0,1,solved,2.0,4,,14\n"
            "b,B,no-obstacle,beta,0,1,solved,1.0,7,,\n"
            "c,C,with-obstacle,alpha,0,1,timeout,60,,,\n"
            "d,D,with-obstacle,alpha,0,1,solved,1.0,3,,11\n");
  const auto summaries = planner_summaries(read_runs(dir.path / "runs.csv"));
  REQUIRE(summaries.size() == 2);
  const PlannerSummary& alpha = summaries[0];
  CHECK(alpha.planner == "alpha");
  CHECK(alpha.runs == 4);
  CHECK(alpha.solved == 3);
  CHECK(*alpha.median_s == Approx(1.5));          // 0.5 1.0 | 2.0 60
  CHECK(*alpha.median_solved_s == Approx(1.0));   // 0.5 1.0 2.0
  CHECK(*alpha.mean_pnp == Approx(3.0));          // (2 + 4 + 3) / 3
  CHECK(*alpha.median_agent_path_m == Approx(11.0));  // 10 11 14
  const PlannerSummary& beta = summaries[1];
  CHECK(beta.runs == 2);
  CHECK(beta.solved == 1);
  CHECK(*beta.median_s == Approx(2.0));  // 1.0 | 3.0
  CHECK(*beta.median_solved_s == Approx(1.0));
  CHECK(*beta.mean_pnp == Approx(7.0));
  CHECK_FALSE(beta.median_agent_path_m.has_value());

  const ChartStyle style;
  const std::vector<BarChart> charts = planner_charts(summaries, style);
  REQUIRE(charts.size() == 4);
  for (const BarChart& chart : charts) CHECK(chart.groups == std::vector<std::string>{"alpha", "beta"});
  CHECK(charts[0].series[0].bars[1]->value == 1.0);
  CHECK(*charts[0].y_max == 4.0);  // the most runs of one planner
  CHECK(charts[0].title == "Solved runs per planner");  // alpha ran 4, beta 2
  REQUIRE(charts[1].series.size() == 2);  // every run, solved runs
  CHECK(charts[1].scale == AxisScale::Logarithmic);
  CHECK(charts[1].series[0].bars[0]->value == Approx(1.5));
  CHECK(charts[1].series[1].bars[0]->value == Approx(1.0));
  CHECK(charts[2].series[0].bars[1]->value == Approx(7.0));
  CHECK_FALSE(charts[3].series[0].bars[1].has_value());  // beta recorded no path
}

TEST_CASE("chart grid: the charts in cells of the largest, two a row, under a title band") {
  BarChart narrow = one_series(AxisScale::Linear, {Bar{1.0, {}, {}, {}}});
  narrow.series[0].colour = Rgba::hex(0x2CA02C);
  BarChart wide = narrow;
  for (int g = 1; g <= 12; ++g) wide.groups.push_back(std::to_string(g));
  wide.series[0].bars.resize(wide.groups.size());
  ChartStyle style;
  const BarChartLayout narrow_layout(narrow, style), wide_layout(wide, style);
  REQUIRE(wide_layout.width() > narrow_layout.width());

  Renderer& renderer = segman::plot_test::shared_renderer();
  const TextStyle text;
  const Drawing d = chart_grid({wide, narrow, narrow}, 2, "grid", style, text, renderer.fonts());
  CHECK(d.width() == 2 * wide_layout.width());
  CHECK(d.height() == style.grid_title_band_px + 2 * style.height_px);
  // The third chart's only bar (value 1 of an axis to 1: the plot's full height) in the second
  // row's first cell: its middle, shifted by the title band and one cell height.
  const Image image = renderer.render(d);
  const auto [x0, x1] = narrow_layout.bar_span(0, 0);
  const double y = style.grid_title_band_px + style.height_px +
                   0.5 * (narrow_layout.plot_top() + narrow_layout.plot_bottom());
  CHECK(near_colour(segman::plot_test::pixel_at(image, 0.5 * (x0 + x1), y), narrow.series[0].colour));
  // Nothing drawn in the empty fourth cell.
  CHECK(near_colour(segman::plot_test::pixel_at(image, wide_layout.width() + 0.5 * (x0 + x1), y),
                    style.background));
}
