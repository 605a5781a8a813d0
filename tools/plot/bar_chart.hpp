// Grouped bar charts: one group per task, one bar per series (a planner of this run, the paper's
// figures of the same planner), optional error bars (standard deviation) or range whiskers (e.g.
// min to max) and sample dots (the single runs), on a linear or logarithmic value axis.
//
// Layout (BarChartLayout, pixels): the plot area spans [plot_left, plot_right] x [plot_top,
// plot_bottom] with the margins of ChartStyle; each group is (plot width / groups) wide, its bars
// share ChartStyle::bars_fraction of it, centred, in series order. A value v is drawn at
//   linear: y = bottom - (v - min) / (max - min) * (bottom - top)
//   log   : y = bottom - (log10 v - log10 min) / (log10 max - log10 min) * (bottom - top)
// clamped to the plot area; a bar spans from the bottom of the axis up to its value.
#pragma once

#include "plot/drawing.hpp"
#include "plot/fonts.hpp"
#include "plot/plot_parameters.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace segman::plot {

enum class AxisScale { Linear, Logarithmic };

/// A whisker from `low` to `high`, drawn instead of an error bar (in ChartStyle::range_bar).
struct BarRange {
  double low = 0.0, high = 0.0;
  bool operator==(const BarRange&) const = default;
};

struct Bar {
  double value = 0.0;
  std::optional<double> error;  ///< drawn as value +- error
  std::vector<double> samples;  ///< drawn as dots over the bar
  std::optional<BarRange> range;  ///< drawn as a whisker (a bar has an error or a range)
};

struct BarSeries {
  std::string label;
  Rgba colour;
  std::vector<std::optional<Bar>> bars;  ///< one per group; nullopt: no data (a grey cross)
};

struct BarChart {
  std::string title;
  std::string y_label;
  std::vector<std::string> groups;      ///< x labels
  std::vector<std::string> categories;  ///< per group, or empty: labelled and separated below
  std::vector<BarSeries> series;
  AxisScale scale = AxisScale::Linear;
  std::optional<double> y_min, y_max;  ///< the axis range; automatic when not given
  std::string missing_label = "no data";  ///< legend entry of the crosses (if any is drawn)
  std::string error_label = "\u00B1 std";  ///< legend entry of the error bars (if any is drawn)
  std::string range_label = "range";  ///< legend entry of the range whiskers (if any is drawn)
  /// Print each bar's value above it with at most this many decimals (nullopt: no labels).
  std::optional<int> value_label_decimals;
};

/// The value axis: its range, where values go, and its ticks.
struct ValueAxis {
  AxisScale scale = AxisScale::Linear;
  double min = 0.0, max = 1.0;
  /// Position of v in [0, 1] from min to max (clamped), in the axis' scale.
  double fraction(double v) const;
  std::vector<double> major_ticks() const;
  /// Log axes: 2..9 times each decade; linear axes: none.
  std::vector<double> minor_ticks() const;
  std::string tick_label(double v) const;
};

/// The axis of `chart`: its fixed range if given, else automatic. Log: from the decade below
/// the smallest positive value (bar, bar - error when positive, sample) to the decade above the
/// largest (bar + error, sample). Linear: from 0 to the "nice" number (1, 2, 2.5, 5 x 10^k)
/// above the largest.
ValueAxis value_axis(const BarChart& chart);

class BarChartLayout {
 public:
  BarChartLayout(const BarChart& chart, const ChartStyle& style);

  int width() const { return width_; }
  int height() const { return height_; }
  double plot_left() const { return left_; }
  double plot_right() const { return right_; }
  double plot_top() const { return top_; }
  double plot_bottom() const { return bottom_; }
  const ValueAxis& axis() const { return axis_; }

  /// The pixel row of value v.
  double value_y(double v) const;
  double group_centre(int group) const;
  /// Left and right pixel columns of the bar of `series` in `group`.
  std::pair<double, double> bar_span(int group, int series) const;

 private:
  ValueAxis axis_;
  int groups_, series_;
  int width_, height_;
  double left_, right_, top_, bottom_;
  double bars_fraction_;
};

/// The whole chart: title, legend, grid, bars, error bars, samples, axes, labels.
Drawing bar_chart_picture(const BarChart& chart, const ChartStyle& style, const TextStyle& text,
                          const Fonts& fonts);

/// Several charts in one picture under `title`: `columns` (>= 1) a row, each in a cell of the
/// widest and tallest of them, the title in a band of ChartStyle::grid_title_band_px above.
Drawing chart_grid(const std::vector<BarChart>& charts, int columns, const std::string& title,
                   const ChartStyle& style, const TextStyle& text, const Fonts& fonts);

}  // namespace segman::plot
