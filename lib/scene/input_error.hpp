// Bad user input (a malformed scene or plan file, an unknown task, a wrong value): reported as one
// line naming the file and the field, exit code 2 (see app/). Everything that reads user input
// throws this and nothing else for input problems.
//
// A message echoes user text (a name, a key, a value, a path) only through quote() or
// printable(), so that the message stays one line of plain ASCII whatever the input holds: a
// newline in a wall's name must not split the error, nor an escape sequence reach the terminal.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace segman {

/// How many characters of one echoed value a message shows; the rest is cut (the length is said).
inline constexpr std::size_t kEchoedChars = 80;

/// `text` made safe to embed in a one-line message: printable ASCII is kept, a backslash is
/// doubled, a single quote is written \', and every other byte (newline, tab, other control
/// characters, the bytes of non-ASCII characters) becomes an escape (\n, \r, \t, \xNN). Longer
/// than `max_chars` escaped characters: cut there, with "... (N bytes)" appended.
std::string printable(std::string_view text, std::size_t max_chars = kEchoedChars);

/// printable(text) in single quotes: how a message shows a name, a key or a value of the input.
std::string quote(std::string_view text, std::size_t max_chars = kEchoedChars);

/// A whole message with its control characters escaped (as printable() does) and nothing else
/// changed: for messages composed elsewhere (a command-line parser's), which may echo arguments.
std::string one_line(std::string_view message);

class InputError : public std::runtime_error {
 public:
  /// what() reads "<file>: <field>: <problem>" (field may be empty). `file` (often a path from the
  /// command line) goes through printable(); `field` and `problem` are expected to quote what they
  /// echo, and any control character left in them is escaped all the same.
  InputError(const std::string& file, const std::string& field, const std::string& problem);
};

}  // namespace segman
