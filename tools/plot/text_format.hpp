// How numbers read in titles, captions and axes.
#pragma once

#include <string>

namespace segman::plot {

/// A duration with three significant figures at most, e.g. 0.624 -> "0.62 s", 46.73 -> "46.7 s",
/// 378.9 -> "379 s"; below 0.01 s -> "<0.01 s".
std::string format_seconds(double seconds);
/// A value printed with at most `max_decimals` decimals and no trailing zeros: 2.50 -> "2.5",
/// 100 -> "100", 0.001 with 2 decimals -> "0".
std::string format_number(double value, int max_decimals);
/// A tick of a logarithmic axis: 10^exponent as "0.01", "0.1", "1", "10", "1000"; beyond 10^6
/// or below 10^-4 as "1e7", "1e-5".
std::string format_power_of_ten(int exponent);

}  // namespace segman::plot
