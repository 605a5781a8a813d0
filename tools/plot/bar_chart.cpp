#include "plot/bar_chart.hpp"

#include "plot/text_format.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace segman::plot {

namespace {

/// Relative slack when comparing a value with a tick or a decade (printing rounds).
constexpr double kTolerance = 1e-9;

/// The smallest of 1, 2, 2.5, 5, 10 times a power of ten that is >= x (x > 0).
double nice_ceiling(double x) {
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * decade >= x * (1.0 - kTolerance)) return m * decade;
  return 10.0 * decade;
}

/// Every value a bar shows, for the automatic range: (value, lower end, upper end, samples).
void visit_values(const BarChart& chart, double& lowest_positive, double& highest) {
  lowest_positive = std::numeric_limits<double>::infinity();
  highest = -std::numeric_limits<double>::infinity();
  const auto see = [&](double v) {
    if (!std::isfinite(v)) return;
    highest = std::max(highest, v);
    if (v > 0.0) lowest_positive = std::min(lowest_positive, v);
  };
  for (const BarSeries& s : chart.series)
    for (const auto& bar : s.bars) {
      if (!bar) continue;
      see(bar->value);
      if (bar->error) {
        see(bar->value + *bar->error);
        if (bar->value - *bar->error > 0.0) see(bar->value - *bar->error);
      }
      if (bar->range) {
        see(bar->range->low);
        see(bar->range->high);
      }
      for (double sample : bar->samples) see(sample);
    }
}

}  // namespace

double ValueAxis::fraction(double v) const {
  double f = 0.0;
  if (scale == AxisScale::Logarithmic)
    f = v <= 0.0 ? 0.0 : (std::log10(v) - std::log10(min)) / (std::log10(max) - std::log10(min));
  else
    f = (v - min) / (max - min);
  return std::clamp(f, 0.0, 1.0);
}

std::vector<double> ValueAxis::major_ticks() const {
  std::vector<double> ticks;
  if (scale == AxisScale::Logarithmic) {
    for (int k = static_cast<int>(std::ceil(std::log10(min) - kTolerance));
         k <= static_cast<int>(std::floor(std::log10(max) + kTolerance)); ++k)
      ticks.push_back(std::pow(10.0, k));
    return ticks;
  }
  // About five intervals, each a nice number.
  const double step = nice_ceiling((max - min) / 5.0);
  for (double v = std::ceil(min / step - kTolerance) * step; v <= max + step * kTolerance;
       v += step)
    ticks.push_back(std::abs(v) < step * kTolerance ? 0.0 : v);
  return ticks;
}

std::vector<double> ValueAxis::minor_ticks() const {
  std::vector<double> ticks;
  if (scale != AxisScale::Logarithmic) return ticks;
  for (int k = static_cast<int>(std::floor(std::log10(min))); std::pow(10.0, k) < max; ++k)
    for (int m = 2; m <= 9; ++m) {
      const double v = m * std::pow(10.0, k);
      if (v > min * (1.0 + kTolerance) && v < max * (1.0 - kTolerance)) ticks.push_back(v);
    }
  return ticks;
}

std::string ValueAxis::tick_label(double v) const {
  if (scale == AxisScale::Logarithmic) {
    const double exponent = std::log10(v);
    if (std::abs(exponent - std::round(exponent)) < 1e-6)
      return format_power_of_ten(static_cast<int>(std::lround(exponent)));
    return format_number(v, 3);
  }
  return format_number(v, 2);
}

ValueAxis value_axis(const BarChart& chart) {
  double lowest_positive = 0.0, highest = 0.0;
  visit_values(chart, lowest_positive, highest);
  ValueAxis axis;
  axis.scale = chart.scale;
  if (chart.scale == AxisScale::Logarithmic) {
    const bool any = std::isfinite(lowest_positive);
    const double lo = any ? std::pow(10.0, std::floor(std::log10(lowest_positive) + kTolerance))
                          : 1.0;
    double hi = any ? std::pow(10.0, std::ceil(std::log10(highest) - kTolerance)) : 10.0;
    if (hi <= lo) hi = 10.0 * lo;
    axis.min = chart.y_min.value_or(lo);
    axis.max = chart.y_max.value_or(hi);
  } else {
    axis.min = chart.y_min.value_or(0.0);
    axis.max = chart.y_max.value_or(highest > axis.min ? nice_ceiling(highest - axis.min) + axis.min
                                                       : axis.min + 1.0);
  }
  return axis;
}

BarChartLayout::BarChartLayout(const BarChart& chart, const ChartStyle& style)
    : axis_(value_axis(chart)),
      groups_(std::max<int>(1, chart.groups.size())),
      series_(std::max<int>(1, chart.series.size())),
      bars_fraction_(style.bars_fraction) {
  width_ = std::max(style.min_width_px, style.margin_left_px + style.margin_right_px +
                                            groups_ * style.group_width_px);
  height_ = style.height_px;
  left_ = style.margin_left_px;
  right_ = width_ - style.margin_right_px;
  top_ = style.margin_top_px;
  bottom_ = height_ - style.margin_bottom_px;
}

double BarChartLayout::value_y(double v) const {
  return bottom_ - axis_.fraction(v) * (bottom_ - top_);
}

double BarChartLayout::group_centre(int group) const {
  return left_ + (group + 0.5) * (right_ - left_) / groups_;
}

std::pair<double, double> BarChartLayout::bar_span(int group, int series) const {
  const double group_width = (right_ - left_) / groups_;
  const double bar_width = bars_fraction_ * group_width / series_;
  const double first = group_centre(group) - 0.5 * bars_fraction_ * group_width;
  return {first + series * bar_width, first + (series + 1) * bar_width};
}

namespace {

/// A label split in two lines when it is wider than `width`: at the space (dropped) or after the
/// hyphen (kept, as in planner names like "no-subset-weight") nearest its middle.
std::vector<std::string> wrap_in_two(const std::string& text, double width, double size,
                                     const Fonts& fonts) {
  if (fonts.width(text, size) <= width) return {text};
  // A break at i: the first line is text[0, i), the second starts at `next`.
  std::size_t best = std::string::npos, best_next = 0;
  for (std::size_t i = 1; i < text.size(); ++i) {
    const bool space = text[i] == ' ';
    const bool after_hyphen = text[i - 1] == '-';
    if (!space && !after_hyphen) continue;
    if (best == std::string::npos ||
        std::abs(2.0 * i - text.size()) < std::abs(2.0 * best - text.size())) {
      best = i;
      best_next = space ? i + 1 : i;
    }
  }
  if (best == std::string::npos) return {text};
  return {text.substr(0, best), text.substr(best_next)};
}

void draw_cross(Drawing& d, const Vec2& centre, double half, double width, Rgba colour) {
  std::vector<Polygon> pieces =
      stroke_pieces({centre - Vec2(half, half), centre + Vec2(half, half)}, width, false);
  const auto other =
      stroke_pieces({centre + Vec2(-half, half), centre + Vec2(half, -half)}, width, false);
  pieces.insert(pieces.end(), other.begin(), other.end());
  d.fill_union(std::move(pieces), colour);
}

/// The legend: one swatch and label per entry, centred in rows under the title.
struct LegendEntry {
  enum class Kind { Swatch, Cross, Dot, ErrorBar } kind;
  Rgba colour;
  std::string label;
};

void draw_legend(Drawing& d, const std::vector<LegendEntry>& entries, double y,
                 const ChartStyle& style, const TextStyle& text, const Fonts& fonts) {
  const double size = style.legend_font_px;
  const double swatch = size;
  const double spacing = 1.6 * size;
  const double row_height = 1.5 * size;
  // Rows: greedily fill the width between the margins.
  std::vector<std::vector<std::size_t>> rows(1);
  std::vector<double> row_widths(1, 0.0);
  const double available = d.width() - style.margin_left_px - style.margin_right_px;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double w = swatch + 0.4 * size + fonts.width(entries[i].label, size);
    const double extra = rows.back().empty() ? w : spacing + w;
    if (!rows.back().empty() && row_widths.back() + extra > available) {
      rows.emplace_back();
      row_widths.push_back(0.0);
    }
    row_widths.back() += rows.back().empty() ? w : spacing + w;
    rows.back().push_back(i);
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double x = 0.5 * (d.width() - row_widths[r]);
    const double cy = y + r * row_height;
    for (std::size_t i : rows[r]) {
      const LegendEntry& e = entries[i];
      const Vec2 c(x + 0.5 * swatch, cy);
      switch (e.kind) {
        case LegendEntry::Kind::Swatch:
          d.fill_convex(rectangle(c - Vec2::Constant(0.5 * swatch), c + Vec2::Constant(0.5 * swatch)),
                        e.colour);
          break;
        case LegendEntry::Kind::Cross:
          draw_cross(d, c, style.missing_mark_px, style.missing_mark_width_px, e.colour);
          break;
        case LegendEntry::Kind::Dot:
          d.fill_convex(disc(c, style.sample_dot_radius_px + 0.5, 16), e.colour);
          break;
        case LegendEntry::Kind::ErrorBar:
          d.stroke({c - Vec2(0, 0.5 * swatch), c + Vec2(0, 0.5 * swatch)}, style.error_width_px,
                   e.colour);
          d.stroke({c - Vec2(0.5 * style.error_cap_px, 0.5 * swatch),
                    c + Vec2(0.5 * style.error_cap_px, -0.5 * swatch)},
                   style.error_width_px, e.colour);
          d.stroke({c - Vec2(0.5 * style.error_cap_px, -0.5 * swatch),
                    c + Vec2(0.5 * style.error_cap_px, 0.5 * swatch)},
                   style.error_width_px, e.colour);
          break;
      }
      d.text(e.label, Vec2(x + swatch + 0.4 * size, cy), size, text.colour, HAlign::Left,
             VAlign::Middle);
      x += swatch + 0.4 * size + fonts.width(e.label, size) + spacing;
    }
  }
}

}  // namespace

Drawing bar_chart_picture(const BarChart& chart, const ChartStyle& style, const TextStyle& text,
                          const Fonts& fonts) {
  const BarChartLayout layout(chart, style);
  const ValueAxis& axis = layout.axis();
  Drawing d(layout.width(), layout.height(), style.background);
  const double left = layout.plot_left(), right = layout.plot_right();
  const double top = layout.plot_top(), bottom = layout.plot_bottom();

  d.text(chart.title, Vec2(0.5 * d.width(), 0.3 * style.margin_top_px), style.title_font_px,
         text.colour, HAlign::Centre, VAlign::Middle, true);

  // Grid, behind everything.
  for (double v : axis.minor_ticks())
    d.stroke({Vec2(left, layout.value_y(v)), Vec2(right, layout.value_y(v))}, style.grid_width_px,
             style.minor_grid);
  for (double v : axis.major_ticks())
    d.stroke({Vec2(left, layout.value_y(v)), Vec2(right, layout.value_y(v))}, style.grid_width_px,
             style.grid);

  // Category separators and labels (e.g. no-obstacle | with-obstacle tasks).
  const int groups = static_cast<int>(chart.groups.size());
  const bool categorised = static_cast<int>(chart.categories.size()) == groups && groups > 0;
  if (categorised) {
    int first = 0;
    for (int g = 1; g <= groups; ++g) {
      if (g < groups && chart.categories[g] == chart.categories[first]) continue;
      const double group_width = (right - left) / std::max(1, groups);
      const double x0 = left + first * group_width, x1 = left + g * group_width;
      if (g < groups)
        d.stroke({Vec2(x1, top), Vec2(x1, d.height() - 4.0)}, style.grid_width_px,
                 style.category_separator);
      d.text(chart.categories[first] + " tasks",
             Vec2(0.5 * (x0 + x1), d.height() - 0.18 * style.margin_bottom_px),
             style.group_font_px, text.colour, HAlign::Centre, VAlign::Middle, true);
      first = g;
    }
  }

  // Bars, then error bars and samples on top of them.
  bool any_missing = false, any_error = false, any_range = false, any_samples = false;
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const BarSeries& series = chart.series[s];
    for (int g = 0; g < groups && g < static_cast<int>(series.bars.size()); ++g) {
      const auto [x0, x1] = layout.bar_span(g, static_cast<int>(s));
      const double cx = 0.5 * (x0 + x1);
      const auto& bar = series.bars[g];
      if (!bar) {
        any_missing = true;
        draw_cross(d, Vec2(cx, bottom - style.missing_mark_px - 2.0), style.missing_mark_px,
                   style.missing_mark_width_px, style.missing_mark);
        continue;
      }
      const double y = layout.value_y(bar->value);
      if (y < bottom) d.fill_convex(rectangle(Vec2(x0, y), Vec2(x1, bottom)), series.colour);
      if (chart.value_label_decimals)
        d.text(format_number(bar->value, *chart.value_label_decimals), Vec2(cx, y - 2.0),
               style.value_font_px, text.colour, HAlign::Centre, VAlign::Bottom);
      // A whisker from low to high; its lower cap only where it ends inside the plot (a low end
      // at or below the axis, e.g. mean - std <= 0 on a log axis, runs off the bottom).
      const auto whisker = [&](double low, double high, const Rgba& colour) {
        const double y_low = layout.value_y(low);
        const double y_high = layout.value_y(high);
        const double cap = 0.5 * std::min(style.error_cap_px, x1 - x0);
        d.stroke({Vec2(cx, y_low), Vec2(cx, y_high)}, style.error_width_px, colour);
        d.stroke({Vec2(cx - cap, y_high), Vec2(cx + cap, y_high)}, style.error_width_px, colour);
        if (y_low < bottom)
          d.stroke({Vec2(cx - cap, y_low), Vec2(cx + cap, y_low)}, style.error_width_px, colour);
      };
      if (bar->error && *bar->error > 0.0) {
        any_error = true;
        whisker(bar->value - *bar->error, bar->value + *bar->error, style.error_bar);
      }
      if (bar->range) {
        any_range = true;
        whisker(bar->range->low, bar->range->high, style.range_bar);
      }
      const std::size_t n = bar->samples.size();
      any_samples = any_samples || n > 0;
      for (std::size_t k = 0; k < n; ++k) {
        // Spread over the bar's middle so that equal samples stay distinguishable.
        const double spread = n > 1 ? static_cast<double>(k) / (n - 1) - 0.5 : 0.0;
        d.fill_convex(disc(Vec2(cx + spread * style.sample_spread_fraction * (x1 - x0),
                                layout.value_y(bar->samples[k])),
                           style.sample_dot_radius_px, 16),
                      style.sample_dot);
      }
    }
  }

  // Axes, ticks and their labels.
  d.stroke({Vec2(left, top), Vec2(left, bottom), Vec2(right, bottom)}, style.axis_width_px,
           style.axis);
  for (double v : axis.major_ticks()) {
    const double y = layout.value_y(v);
    d.stroke({Vec2(left - style.tick_length_px, y), Vec2(left, y)}, style.axis_width_px,
             style.axis);
    d.text(axis.tick_label(v), Vec2(left - style.tick_label_gap_px, y), style.tick_font_px,
           text.colour,
           HAlign::Right, VAlign::Middle);
  }
  d.add(Label{chart.y_label, Vec2(8.0, 0.5 * (top + bottom)), style.axis_label_font_px,
              text.colour, HAlign::Centre, VAlign::Top, false, /*vertical=*/true});
  const double group_width = (right - left) / std::max(1, groups);
  for (int g = 0; g < groups; ++g) {
    const auto lines = wrap_in_two(chart.groups[g], group_width - 4.0, style.group_font_px, fonts);
    for (std::size_t i = 0; i < lines.size(); ++i)
      d.text(lines[i], Vec2(layout.group_centre(g), bottom + 6.0 + i * 1.25 * style.group_font_px),
             style.group_font_px, text.colour, HAlign::Centre, VAlign::Top);
  }

  std::vector<LegendEntry> legend;
  for (const BarSeries& s : chart.series)
    legend.push_back({LegendEntry::Kind::Swatch, s.colour, s.label});
  if (any_error) legend.push_back({LegendEntry::Kind::ErrorBar, style.error_bar, chart.error_label});
  if (any_range) legend.push_back({LegendEntry::Kind::ErrorBar, style.range_bar, chart.range_label});
  if (any_samples) legend.push_back({LegendEntry::Kind::Dot, style.sample_dot, "single runs"});
  if (any_missing)
    legend.push_back({LegendEntry::Kind::Cross, style.missing_mark, chart.missing_label});
  draw_legend(d, legend, 0.62 * style.margin_top_px, style, text, fonts);
  return d;
}

Drawing chart_grid(const std::vector<BarChart>& charts, int columns, const std::string& title,
                   const ChartStyle& style, const TextStyle& text, const Fonts& fonts) {
  columns = std::max(1, std::min<int>(columns, std::max<int>(1, charts.size())));
  std::vector<Drawing> panels;
  int cell_w = 1, cell_h = 1;
  for (const BarChart& chart : charts) {
    panels.push_back(bar_chart_picture(chart, style, text, fonts));
    cell_w = std::max(cell_w, panels.back().width());
    cell_h = std::max(cell_h, panels.back().height());
  }
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  Drawing d(columns * cell_w, style.grid_title_band_px + std::max(1, rows) * cell_h,
            style.background);
  d.text(title, Vec2(0.5 * d.width(), 0.5 * style.grid_title_band_px), style.grid_title_font_px,
         text.colour, HAlign::Centre, VAlign::Middle, true);
  for (std::size_t k = 0; k < panels.size(); ++k)
    d.append(panels[k], Vec2(static_cast<double>((k % columns) * cell_w),
                             style.grid_title_band_px + static_cast<double>((k / columns) * cell_h)));
  return d;
}

}  // namespace segman::plot
