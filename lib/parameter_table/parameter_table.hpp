// Parameter structs as data. Each parameter struct has one field table, a function
//   void visit_parameters(SomeParameters& p, ParameterVisitor& v);
// that hands every field to `v` once, with its name, unit, source, admissible range and a
// one-line description. That one table serves the JSON writer and reader, the range check and
// `segman_bench params --describe`; nothing else lists a struct's fields.
//
// JSON: an object per struct, one key per field, nested structs as nested objects. A reader
// takes a partial object (the overrides) and rejects an unknown key, a value of the wrong type
// and a value out of range with ParameterError naming the dotted key ("komo.solver").
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace segman {

/// Where a default value comes from.
enum class ParameterSource {
  Paper,      ///< the SeGMan paper (or the baseline's paper) gives it
  Reference,  ///< the public reference implementation uses it
  Project,    ///< this project's choice (docs/parameters.md says why where it matters)
};
const char* to_string(ParameterSource source);

/// The admissible values of a numeric field: an interval, either end closed or open.
struct ParameterRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  bool contains(double value) const;
  /// ">= 0", "> 0", "[0, 1]", "(0, 1]", "any".
  std::string describe() const;
};
inline ParameterRange any_value() { return {}; }
inline ParameterRange at_least(double min) { return {min}; }
inline ParameterRange greater_than(double min) {
  return {min, std::numeric_limits<double>::infinity(), true, false};
}
inline ParameterRange between(double min, double max) { return {min, max}; }

/// What the table says about one field besides its name and value.
struct ParameterInfo {
  const char* unit;         ///< "m", "s", "1" (dimensionless), "count", "bool", ...
  ParameterSource source;
  ParameterRange range;     ///< ignored for bool and choice fields
  const char* description;  ///< one line: what it is and why it has this value
};

/// One name per value of an enumeration field.
using ChoiceNames = std::vector<std::pair<std::string, int>>;

class ParameterVisitor {
 public:
  virtual ~ParameterVisitor() = default;
  virtual void field(const char* name, double& value, const ParameterInfo& info) = 0;
  virtual void field(const char* name, int& value, const ParameterInfo& info) = 0;
  virtual void field(const char* name, long& value, const ParameterInfo& info) = 0;
  virtual void field(const char* name, bool& value, const ParameterInfo& info) = 0;
  /// A fixed-length list (one value per granularity level, ...).
  virtual void list(const char* name, double* values, std::size_t n, const ParameterInfo& info) = 0;
  virtual void list(const char* name, int* values, std::size_t n, const ParameterInfo& info) = 0;
  /// An enumeration, by the names of its values.
  virtual void choice(const char* name, int& value, const ChoiceNames& names,
                      const ParameterInfo& info) = 0;
  /// A nested struct: its fields come between begin_group and end_group.
  virtual void begin_group(const char* name, const char* description) = 0;
  virtual void end_group() = 0;
};

/// An enumeration field of `v` (E is an enum class): `names` maps each value to its name.
template <typename E>
void choice_field(ParameterVisitor& v, const char* name, E& value,
                  std::initializer_list<std::pair<const char*, E>> names, const ParameterInfo& info) {
  ChoiceNames table;
  for (const auto& [text, e] : names) table.emplace_back(text, static_cast<int>(e));
  int as_int = static_cast<int>(value);
  v.choice(name, as_int, table, info);
  value = static_cast<E>(as_int);
}

/// A nested parameter struct of `v` (found by its visit_parameters).
template <typename P>
void group_field(ParameterVisitor& v, const char* name, const char* description, P& nested) {
  v.begin_group(name, description);
  visit_parameters(nested, v);
  v.end_group();
}

/// A field's problem: `key` is the dotted key ("komo.solver").
class ParameterError : public std::runtime_error {
 public:
  ParameterError(std::string key, const std::string& problem)
      : std::runtime_error(problem), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// Writes the fields `visit` hands over as JSON: plain values, or with `describe` each field an
/// object {"value", "unit", "source", "range", "description"}.
class JsonParameterWriter final : public ParameterVisitor {
 public:
  explicit JsonParameterWriter(bool describe) : describe_(describe) { stack_.emplace_back(); }
  void field(const char* name, double& value, const ParameterInfo& info) override;
  void field(const char* name, int& value, const ParameterInfo& info) override;
  void field(const char* name, long& value, const ParameterInfo& info) override;
  void field(const char* name, bool& value, const ParameterInfo& info) override;
  void list(const char* name, double* values, std::size_t n, const ParameterInfo& info) override;
  void list(const char* name, int* values, std::size_t n, const ParameterInfo& info) override;
  void choice(const char* name, int& value, const ChoiceNames& names,
              const ParameterInfo& info) override;
  void begin_group(const char* name, const char* description) override;
  void end_group() override;
  nlohmann::ordered_json result() const { return stack_.front(); }

 private:
  void put(const char* name, nlohmann::ordered_json value, const ParameterInfo& info,
           bool ranged);
  bool describe_;
  std::vector<nlohmann::ordered_json> stack_;
  std::vector<std::string> names_;
};

/// Sets the fields present in a JSON object (the overrides; absent keys keep their value),
/// checking type and range; finish() rejects the keys no field took. Throws ParameterError.
class JsonParameterReader final : public ParameterVisitor {
 public:
  explicit JsonParameterReader(const nlohmann::json& overrides);
  void field(const char* name, double& value, const ParameterInfo& info) override;
  void field(const char* name, int& value, const ParameterInfo& info) override;
  void field(const char* name, long& value, const ParameterInfo& info) override;
  void field(const char* name, bool& value, const ParameterInfo& info) override;
  void list(const char* name, double* values, std::size_t n, const ParameterInfo& info) override;
  void list(const char* name, int* values, std::size_t n, const ParameterInfo& info) override;
  void choice(const char* name, int& value, const ChoiceNames& names,
              const ParameterInfo& info) override;
  void begin_group(const char* name, const char* description) override;
  void end_group() override;
  /// Throws ParameterError for the first key of the overrides that names no field.
  void finish() const;

 private:
  /// The value of `name` in the current object, or nullptr.
  const nlohmann::json* find(const char* name);
  std::string key(const char* name) const;
  struct Level {
    const nlohmann::json* object;  ///< nullptr: the group is absent from the overrides
    std::string prefix;
  };
  std::vector<Level> stack_;
  std::vector<std::string> taken_;  ///< dotted keys consumed
  std::vector<std::string> present_;  ///< dotted keys of every leaf of the overrides
};

/// Throws ParameterError for the first field outside its range (the defaults are checked by the
/// tests; overrides are checked as they are read).
class ParameterRangeCheck final : public ParameterVisitor {
 public:
  void field(const char* name, double& value, const ParameterInfo& info) override;
  void field(const char* name, int& value, const ParameterInfo& info) override;
  void field(const char* name, long& value, const ParameterInfo& info) override;
  void field(const char*, bool&, const ParameterInfo&) override {}
  void list(const char* name, double* values, std::size_t n, const ParameterInfo& info) override;
  void list(const char* name, int* values, std::size_t n, const ParameterInfo& info) override;
  void choice(const char*, int&, const ChoiceNames&, const ParameterInfo&) override {}
  void begin_group(const char* name, const char*) override { prefix_.push_back(name); }
  void end_group() override { prefix_.pop_back(); }

 private:
  void check(const char* name, double value, const ParameterRange& range) const;
  std::vector<std::string> prefix_;
};

/// `p` as JSON (see JsonParameterWriter).
template <typename P>
nlohmann::ordered_json parameters_to_json(const P& p, bool describe = false) {
  P copy = p;
  JsonParameterWriter writer(describe);
  visit_parameters(copy, writer);
  return writer.result();
}

/// `p` with `overrides` applied (see JsonParameterReader). ParameterError on a bad override.
template <typename P>
void apply_parameters(P& p, const nlohmann::json& overrides) {
  if (!overrides.is_object()) throw ParameterError("", "the parameters must be a JSON object");
  P copy = p;
  JsonParameterReader reader(overrides);
  visit_parameters(copy, reader);
  reader.finish();
  p = std::move(copy);
}

/// Throws ParameterError for the first field of `p` outside its range.
template <typename P>
void check_parameter_ranges(const P& p) {
  P copy = p;
  ParameterRangeCheck check;
  visit_parameters(copy, check);
}

/// The value of a `--set KEY=VALUE`: VALUE as JSON when it parses (numbers, true, [0.1, 0.2],
/// "text"), else as a string (komo.solver=slsqp).
nlohmann::json parse_set_value(const std::string& text);

/// Dotted keys to nested objects: {"komo.solver": "slsqp"} -> {"komo": {"solver": "slsqp"}}.
/// Objects in the values are merged the same way (so both spellings mix). ParameterError when a
/// key is empty or names both a value and a group.
nlohmann::json nest_dotted_keys(const nlohmann::json& flat);
/// The inverse: every leaf of `nested` under its dotted key, in order.
std::vector<std::pair<std::string, nlohmann::json>> flatten_to_dotted_keys(
    const nlohmann::json& nested);
/// `base` with `more` merged into it (objects recursively, leaves of `more` win).
nlohmann::json merge_overrides(nlohmann::json base, const nlohmann::json& more);

}  // namespace segman
