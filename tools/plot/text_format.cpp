#include "plot/text_format.hpp"

#include <cmath>
#include <cstdio>

namespace segman::plot {

std::string format_number(double value, int max_decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", max_decimals, value);
  std::string text(buffer);
  if (text.find('.') != std::string::npos) {
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
  }
  if (text == "-0") text = "0";
  return text;
}

std::string format_seconds(double seconds) {
  if (seconds < 0.01) return "<0.01 s";
  const int decimals = seconds < 10.0 ? 2 : seconds < 100.0 ? 1 : 0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f s", decimals, seconds);
  return buffer;
}

std::string format_power_of_ten(int exponent) {
  if (exponent > 6 || exponent < -4) return "1e" + std::to_string(exponent);
  std::string text = exponent >= 0 ? "1" : "0.";
  text.append(static_cast<std::size_t>(exponent >= 0 ? exponent : -exponent - 1), '0');
  if (exponent < 0) text.push_back('1');
  return text;
}

}  // namespace segman::plot
