#include "parameter_table/parameter_table.hpp"

#include "scene/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace segman {

namespace {

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

/// A value of the overrides as it appears in an error (one line, cut when long).
std::string shown(const nlohmann::json& value) { return quote(value.dump()); }

std::string wrong_type(const char* expected, const nlohmann::json& value) {
  return std::string("must be ") + expected + ", not " + shown(value);
}

void collect_leaves(const nlohmann::json& object, const std::string& prefix,
                    std::vector<std::pair<std::string, nlohmann::json>>& out) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it.value().is_object() && !it.value().empty())
      collect_leaves(it.value(), key, out);
    else
      out.emplace_back(key, it.value());
  }
}

}  // namespace

const char* to_string(ParameterSource source) {
  switch (source) {
    case ParameterSource::Paper: return "paper";
    case ParameterSource::Reference: return "reference";
    case ParameterSource::Project: return "project";
  }
  return "unknown";
}

bool ParameterRange::contains(double value) const {
  if (std::isnan(value)) return false;
  if (min_open ? !(value > min) : !(value >= min)) return false;
  if (max_open ? !(value < max) : !(value <= max)) return false;
  return true;
}

std::string ParameterRange::describe() const {
  const bool low = std::isfinite(min), high = std::isfinite(max);
  if (!low && !high) return "any";
  if (low && !high) return (min_open ? "> " : ">= ") + number_text(min);
  if (!low) return (max_open ? "< " : "<= ") + number_text(max);
  return std::string(min_open ? "(" : "[") + number_text(min) + ", " + number_text(max) +
         (max_open ? ")" : "]");
}

// ---- JsonParameterWriter ----

void JsonParameterWriter::put(const char* name, nlohmann::ordered_json value,
                              const ParameterInfo& info, bool ranged) {
  if (!describe_) {
    stack_.back()[name] = std::move(value);
    return;
  }
  nlohmann::ordered_json entry = {{"value", std::move(value)},
                                  {"unit", info.unit},
                                  {"source", to_string(info.source)}};
  if (ranged) entry["range"] = info.range.describe();
  entry["description"] = info.description;
  stack_.back()[name] = std::move(entry);
}

void JsonParameterWriter::field(const char* name, double& value, const ParameterInfo& info) {
  put(name, value, info, true);
}
void JsonParameterWriter::field(const char* name, int& value, const ParameterInfo& info) {
  put(name, value, info, true);
}
void JsonParameterWriter::field(const char* name, long& value, const ParameterInfo& info) {
  put(name, value, info, true);
}
void JsonParameterWriter::field(const char* name, bool& value, const ParameterInfo& info) {
  put(name, value, info, false);
}
void JsonParameterWriter::list(const char* name, double* values, std::size_t n,
                               const ParameterInfo& info) {
  put(name, std::vector<double>(values, values + n), info, true);
}
void JsonParameterWriter::list(const char* name, int* values, std::size_t n,
                               const ParameterInfo& info) {
  put(name, std::vector<int>(values, values + n), info, true);
}
void JsonParameterWriter::choice(const char* name, int& value, const ChoiceNames& names,
                                 const ParameterInfo& info) {
  std::string text = "?";
  std::vector<std::string> options;
  for (const auto& [n, v] : names) {
    options.push_back(n);
    if (v == value) text = n;
  }
  put(name, text, info, false);
  if (describe_) stack_.back()[name]["choices"] = options;
}
void JsonParameterWriter::begin_group(const char* name, const char* description) {
  names_.push_back(name);
  stack_.emplace_back(nlohmann::ordered_json::object());
  if (describe_) stack_.back()["description"] = description;
}
void JsonParameterWriter::end_group() {
  nlohmann::ordered_json done = std::move(stack_.back());
  stack_.pop_back();
  stack_.back()[names_.back()] = std::move(done);
  names_.pop_back();
}

// ---- JsonParameterReader ----

JsonParameterReader::JsonParameterReader(const nlohmann::json& overrides) {
  stack_.push_back({&overrides, ""});
  for (const auto& [key, value] : flatten_to_dotted_keys(overrides)) present_.push_back(key);
}

std::string JsonParameterReader::key(const char* name) const {
  return stack_.back().prefix.empty() ? std::string(name) : stack_.back().prefix + "." + name;
}

const nlohmann::json* JsonParameterReader::find(const char* name) {
  const nlohmann::json* object = stack_.back().object;
  if (!object) return nullptr;
  const auto it = object->find(name);
  if (it == object->end()) return nullptr;
  taken_.push_back(key(name));
  return &*it;
}

void JsonParameterReader::field(const char* name, double& value, const ParameterInfo& info) {
  const nlohmann::json* j = find(name);
  if (!j) return;
  if (!j->is_number()) throw ParameterError(key(name), wrong_type("a number", *j));
  const double v = j->get<double>();
  if (!info.range.contains(v))
    throw ParameterError(key(name), shown(*j) + " is out of range (" + info.range.describe() + ")");
  value = v;
}

void JsonParameterReader::field(const char* name, int& value, const ParameterInfo& info) {
  long wide = value;
  field(name, wide, info);
  value = static_cast<int>(wide);
}

void JsonParameterReader::field(const char* name, long& value, const ParameterInfo& info) {
  const nlohmann::json* j = find(name);
  if (!j) return;
  if (!j->is_number_integer()) throw ParameterError(key(name), wrong_type("an integer", *j));
  const long v = j->get<long>();
  // Ranges are doubles; the int fields' bounds keep an int in range as well.
  const ParameterRange& r = info.range;
  if (!r.contains(static_cast<double>(v)) || v > 2000000000L || v < -2000000000L)
    throw ParameterError(key(name), shown(*j) + " is out of range (" + r.describe() + ")");
  value = v;
}

void JsonParameterReader::field(const char* name, bool& value, const ParameterInfo&) {
  const nlohmann::json* j = find(name);
  if (!j) return;
  if (!j->is_boolean()) throw ParameterError(key(name), wrong_type("true or false", *j));
  value = j->get<bool>();
}

void JsonParameterReader::list(const char* name, double* values, std::size_t n,
                               const ParameterInfo& info) {
  const nlohmann::json* j = find(name);
  if (!j) return;
  if (!j->is_array() || j->size() != n)
    throw ParameterError(key(name), wrong_type(("a list of " + std::to_string(n) + " numbers").c_str(), *j));
  std::vector<double> read;
  for (const auto& e : *j) {
    if (!e.is_number()) throw ParameterError(key(name), wrong_type("a list of numbers", *j));
    if (!info.range.contains(e.get<double>()))
      throw ParameterError(key(name), shown(e) + " is out of range (" + info.range.describe() + ")");
    read.push_back(e.get<double>());
  }
  std::copy(read.begin(), read.end(), values);
}

void JsonParameterReader::list(const char* name, int* values, std::size_t n,
                               const ParameterInfo& info) {
  const nlohmann::json* j = find(name);
  if (!j) return;
  if (!j->is_array() || j->size() != n)
    throw ParameterError(key(name), wrong_type(("a list of " + std::to_string(n) + " integers").c_str(), *j));
  std::vector<int> read;
  for (const auto& e : *j) {
    if (!e.is_number_integer()) throw ParameterError(key(name), wrong_type("a list of integers", *j));
    if (!info.range.contains(e.get<double>()) || std::abs(e.get<double>()) > 2e9)
      throw ParameterError(key(name), shown(e) + " is out of range (" + info.range.describe() + ")");
    read.push_back(e.get<int>());
  }
  std::copy(read.begin(), read.end(), values);
}

void JsonParameterReader::choice(const char* name, int& value, const ChoiceNames& names,
                                 const ParameterInfo&) {
  const nlohmann::json* j = find(name);
  if (!j) return;
  std::string options;
  for (const auto& [n, v] : names) {
    if (j->is_string() && j->get<std::string>() == n) {
      value = v;
      return;
    }
    options += (options.empty() ? "" : ", ") + n;
  }
  throw ParameterError(key(name), wrong_type(("one of " + options).c_str(), *j));
}

void JsonParameterReader::begin_group(const char* name, const char*) {
  const nlohmann::json* j = find(name);
  if (j && !j->is_object()) throw ParameterError(key(name), wrong_type("an object", *j));
  stack_.push_back({j, key(name)});
}

void JsonParameterReader::end_group() { stack_.pop_back(); }

void JsonParameterReader::finish() const {
  for (const auto& k : present_) {
    // Taken itself, or a leaf inside a taken field (a list given as an object is a type error
    // already reported); a group key is taken but its unknown leaves are not.
    if (std::find(taken_.begin(), taken_.end(), k) == taken_.end())
      throw ParameterError(k, "unknown parameter");
  }
}

// ---- ParameterRangeCheck ----

void ParameterRangeCheck::check(const char* name, double value, const ParameterRange& range) const {
  if (range.contains(value)) return;
  std::string key;
  for (const auto& p : prefix_) key += p + ".";
  throw ParameterError(key + name, number_text(value) + " is out of range (" + range.describe() + ")");
}
void ParameterRangeCheck::field(const char* name, double& value, const ParameterInfo& info) {
  check(name, value, info.range);
}
void ParameterRangeCheck::field(const char* name, int& value, const ParameterInfo& info) {
  check(name, value, info.range);
}
void ParameterRangeCheck::field(const char* name, long& value, const ParameterInfo& info) {
  check(name, static_cast<double>(value), info.range);
}
void ParameterRangeCheck::list(const char* name, double* values, std::size_t n,
                               const ParameterInfo& info) {
  for (std::size_t i = 0; i < n; ++i) check(name, values[i], info.range);
}
void ParameterRangeCheck::list(const char* name, int* values, std::size_t n,
                               const ParameterInfo& info) {
  for (std::size_t i = 0; i < n; ++i) check(name, values[i], info.range);
}

// ---- Overrides ----

nlohmann::json parse_set_value(const std::string& text) {
  nlohmann::json value = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) return nlohmann::json(text);
  return value;
}

nlohmann::json nest_dotted_keys(const nlohmann::json& flat) {
  nlohmann::json nested = nlohmann::json::object();
  if (!flat.is_object()) throw ParameterError("", "the parameters must be a JSON object");
  std::vector<std::pair<std::string, nlohmann::json>> leaves;
  collect_leaves(flat, "", leaves);
  for (const auto& [key, value] : leaves) {
    nlohmann::json* at = &nested;
    std::stringstream parts(key);
    std::vector<std::string> names;
    for (std::string part; std::getline(parts, part, '.');) names.push_back(part);
    if (names.empty() || key.back() == '.' ||
        std::any_of(names.begin(), names.end(), [](const std::string& s) { return s.empty(); }))
      throw ParameterError(key, "empty name in the key");
    for (std::size_t i = 0; i + 1 < names.size(); ++i) {
      nlohmann::json& next = (*at)[names[i]];
      if (next.is_null()) next = nlohmann::json::object();
      if (!next.is_object()) throw ParameterError(key, "names both a value and a group");
      at = &next;
    }
    if (at->contains(names.back()) && (*at)[names.back()].is_object())
      throw ParameterError(key, "names both a value and a group");
    (*at)[names.back()] = value;
  }
  return nested;
}

std::vector<std::pair<std::string, nlohmann::json>> flatten_to_dotted_keys(
    const nlohmann::json& nested) {
  std::vector<std::pair<std::string, nlohmann::json>> leaves;
  if (nested.is_object()) collect_leaves(nested, "", leaves);
  return leaves;
}

nlohmann::json merge_overrides(nlohmann::json base, const nlohmann::json& more) {
  if (!base.is_object()) base = nlohmann::json::object();
  for (auto it = more.begin(); it != more.end(); ++it) {
    if (it.value().is_object() && base.contains(it.key()) && base[it.key()].is_object())
      base[it.key()] = merge_overrides(base[it.key()], it.value());
    else
      base[it.key()] = it.value();
  }
  return base;
}

}  // namespace segman
