// yaml-cpp 0.7 (Debian 12) has a parser bug: on a stray ',' where a node should start it emits
// an empty document without consuming the ',', so YAML::LoadAll() loops forever, allocating a
// null document per turn until the machine runs out of memory (yaml-cpp issue #1040, fixed
// upstream in PR #1319), and YAML::Load() silently returns null. So the text is first walked
// document by document with an event handler that only notes where each document starts: a
// second document that starts where the first did is that bug, and is reported as a syntax
// error. Only then is the single document loaded.
#include "yaml_document.hpp"

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>

#include <sstream>

namespace skylink::config_detail {

namespace {

// Ignores every event but the start of a document.
class DocumentStarts : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { last_start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

  YAML::Mark last_start = YAML::Mark::null_mark();
};

std::string where(const YAML::Mark& mark) {
  if (mark.is_null()) return "";
  return "line " + std::to_string(mark.line + 1) + ", column " + std::to_string(mark.column + 1) +
         ": ";
}

}  // namespace

std::optional<YAML::Node> parse_single_document(const std::string& text, const std::string& source,
                                                FieldErrors& errors) {
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentStarts starts;
    if (!parser.HandleNextDocument(starts)) return YAML::Node();  // no document at all
    const YAML::Mark first = starts.last_start;
    if (parser.HandleNextDocument(starts)) {
      const YAML::Mark second = starts.last_start;
      if (second.pos == first.pos && second.pos >= 0 &&
          static_cast<std::size_t>(second.pos) < text.size()) {
        errors.push_back(
            FieldError{source, where(second) + "unexpected '" + text.substr(second.pos, 1) + "'",
                       "valid YAML"});
      } else {
        errors.push_back(
            FieldError{source, "more than one YAML document", "a single YAML document"});
      }
      return std::nullopt;
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    errors.push_back(FieldError{source, where(e.mark) + e.msg, "valid YAML"});
  }
  return std::nullopt;
}

}  // namespace skylink::config_detail
