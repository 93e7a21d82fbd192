#include "section_reader.hpp"

#include "number_text.hpp"
#include "yaml_text.hpp"

namespace skylink::config_detail {

namespace {

// Levenshtein distance, for "did you mean" hints on misspelt keys.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) {
    if (!text.empty()) text += ", ";
    text += item;
  }
  return text;
}

}  // namespace

SectionReader::SectionReader(const YAML::Node& node, std::string path, FieldErrors& errors)
    : path_(std::move(path)), errors_(errors) {
  if (!node.IsMap()) return;
  for (const auto& item : node) {
    std::string key = item.first.IsScalar() ? item.first.Scalar() : node_text(item.first);
    const bool duplicate = std::any_of(entries_.begin(), entries_.end(),
                                       [&](const Entry& entry) { return entry.key == key; });
    if (duplicate) {
      fail(child_path(key), item.second, "each key at most once");
      continue;
    }
    entries_.push_back(Entry{std::move(key), item.second});
  }
}

const YAML::Node* SectionReader::claim(std::string_view key) {
  known_keys_.emplace_back(key);
  for (auto& entry : entries_) {
    if (entry.key == key) {
      entry.claimed = true;
      return &entry.value;
    }
  }
  return nullptr;
}

std::string SectionReader::child_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void SectionReader::fail(std::string field, const YAML::Node& value, std::string allowed) {
  // A null value prints as "missing": the key is there but has nothing after the colon.
  std::string text = value.IsNull() ? std::string() : node_text(value);
  errors_.push_back(FieldError{std::move(field), std::move(text), std::move(allowed)});
}

std::optional<std::string> SectionReader::plain_scalar(const YAML::Node& node,
                                                       const std::string& path,
                                                       const std::string& allowed) {
  // yaml-cpp tags quoted and block scalars "!": they are strings, whatever their text says.
  if (!node.IsScalar() || node.Tag() == "!") {
    fail(path, node, allowed);
    return std::nullopt;
  }
  return node.Scalar();
}

std::optional<double> SectionReader::number(const YAML::Node& node, const std::string& path) {
  const auto text = plain_scalar(node, path, "a number");
  if (!text) return std::nullopt;
  const auto value = parse_double(*text);
  if (!value) fail(path, node, "a number");
  return value;
}

void SectionReader::field(const char* key, double& value) {
  const YAML::Node* node = claim(key);
  if (node == nullptr) return;
  if (const auto read = number(*node, child_path(key))) value = *read;
}

void SectionReader::field(const char* key, int& value) {
  const YAML::Node* node = claim(key);
  if (node == nullptr) return;
  const std::string allowed = "an integer";
  const auto text = plain_scalar(*node, child_path(key), allowed);
  if (!text) return;
  if (const auto read = parse_int(*text)) {
    value = *read;
  } else {
    fail(child_path(key), *node, allowed);
  }
}

void SectionReader::field(const char* key, std::uint64_t& value) {
  const YAML::Node* node = claim(key);
  if (node == nullptr) return;
  const std::string allowed = "an integer in [0, 18446744073709551615]";
  const auto text = plain_scalar(*node, child_path(key), allowed);
  if (!text) return;
  if (const auto read = parse_uint64(*text)) {
    value = *read;
  } else {
    fail(child_path(key), *node, allowed);
  }
}

void SectionReader::field(const char* key, bool& value) {
  const YAML::Node* node = claim(key);
  if (node == nullptr) return;
  const std::string allowed = "true or false";
  const auto text = plain_scalar(*node, child_path(key), allowed);
  if (!text) return;
  // The YAML 1.2 core schema booleans; yes/no/on/off are YAML 1.1 and refused as ambiguous.
  if (*text == "true" || *text == "True" || *text == "TRUE") {
    value = true;
  } else if (*text == "false" || *text == "False" || *text == "FALSE") {
    value = false;
  } else {
    fail(child_path(key), *node, allowed);
  }
}

void SectionReader::field(const char* key, std::string& value) {
  const YAML::Node* node = claim(key);
  if (node == nullptr) return;
  if (node->IsNull()) {
    value.clear();  // "key:" with nothing after it means no value, as "" does
  } else if (node->IsScalar()) {
    value = node->Scalar();
  } else {
    fail(child_path(key), *node, "a string");
  }
}

void SectionReader::field(const char* key, std::vector<double>& values) {
  std::vector<double> read;
  if (read_list(key, std::nullopt, read)) values = std::move(read);
}

bool SectionReader::read_list(const char* key, std::optional<std::size_t> length,
                              std::vector<double>& out) {
  const YAML::Node* node = claim(key);
  if (node == nullptr) return false;
  const std::string path = child_path(key);
  const std::string allowed =
      length ? "a list of " + std::to_string(*length) + " numbers" : "a list of numbers";
  if (!node->IsSequence() || (length && node->size() != *length)) {
    fail(path, *node, allowed);
    return false;
  }
  bool ok = true;
  std::size_t index = 0;
  for (const auto& item : *node) {
    const auto value = number(item, path + "[" + std::to_string(index++) + "]");
    if (value) {
      out.push_back(*value);
    } else {
      ok = false;
    }
  }
  return ok;
}

void SectionReader::report_unknown_keys() {
  for (const auto& entry : entries_) {
    if (entry.claimed) continue;
    std::string allowed = "no such key";
    for (const auto& known : known_keys_) {
      if (known.size() > 2 && edit_distance(entry.key, known) <= 2) {
        allowed += " (did you mean " + known + "?)";
        break;
      }
    }
    allowed += path_.empty() ? "; top-level keys are " : "; " + path_ + " keys are ";
    allowed += join(known_keys_);
    // Unlike fail(), a null value is shown as "null": the problem is the key, not its value.
    errors_.push_back(FieldError{child_path(entry.key), node_text(entry.value), allowed});
  }
}

}  // namespace skylink::config_detail
