// Bad user input (a malformed scene or plan file, an unknown task, a wrong value): reported as one
// line naming the file and the field, exit code 2 (see app/). Everything that reads user input
// throws this and nothing else for input problems.
#pragma once

#include <stdexcept>
#include <string>

namespace segman {

class InputError : public std::runtime_error {
 public:
  /// what() reads "<file>: <field>: <problem>" (field may be empty).
  InputError(const std::string& file, const std::string& field, const std::string& problem)
      : std::runtime_error(file + ": " + (field.empty() ? "" : field + ": ") + problem) {}
};

}  // namespace segman
