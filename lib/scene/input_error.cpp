#include "scene/input_error.hpp"

#include <cstdio>

namespace segman {
namespace {

/// The escape of one byte, or the byte itself when it is printable ASCII.
void append_escaped(std::string& out, unsigned char c) {
  switch (c) {
    case '\\': out += "\\\\"; return;
    case '\'': out += "\\'"; return;
    case '\n': out += "\\n"; return;
    case '\r': out += "\\r"; return;
    case '\t': out += "\\t"; return;
    default: break;
  }
  if (c >= 0x20 && c < 0x7f) {
    out += static_cast<char>(c);
    return;
  }
  char hex[5];
  std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned>(c));
  out += hex;
}

/// File names may be long paths: they get more room than a value.
constexpr std::size_t kFileChars = 4 * kEchoedChars;

}  // namespace

std::string printable(std::string_view text, std::size_t max_chars) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const std::size_t before = out.size();
    append_escaped(out, static_cast<unsigned char>(text[i]));
    if (out.size() > max_chars) {
      out.resize(before);
      return out + "... (" + std::to_string(text.size()) + " bytes)";
    }
  }
  return out;
}

std::string quote(std::string_view text, std::size_t max_chars) {
  std::string out(1, '\'');
  out += printable(text, max_chars);
  out += '\'';
  return out;
}

std::string one_line(std::string_view message) {
  std::string out;
  out.reserve(message.size());
  for (const char ch : message) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f)
      append_escaped(out, c);
    else
      out += ch;
  }
  return out;
}

InputError::InputError(const std::string& file, const std::string& field,
                       const std::string& problem)
    : std::runtime_error(printable(file, kFileChars) + ": " +
                         (field.empty() ? "" : one_line(field) + ": ") +
                         one_line(problem)) {}

}  // namespace segman
