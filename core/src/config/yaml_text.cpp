#include "yaml_text.hpp"

#include <array>

namespace skylink::config_detail {

namespace {

class BoundedRenderer {
 public:
  explicit BoundedRenderer(std::size_t max_chars) : max_chars_(max_chars) {}

  // Stops descending once the budget is spent, so every call appends or returns at once.
  void render(const YAML::Node& node) {
    if (full()) return;
    switch (node.Type()) {
      case YAML::NodeType::Scalar:
        append(node.Tag() == "!" ? quote_yaml(node.Scalar()) : node.Scalar());
        break;
      case YAML::NodeType::Sequence: {
        append("[");
        bool first = true;
        for (const auto& item : node) {
          if (full()) return;
          if (!first) append(", ");
          first = false;
          render(item);
        }
        append("]");
        break;
      }
      case YAML::NodeType::Map: {
        append("{");
        bool first = true;
        for (const auto& item : node) {
          if (full()) return;
          if (!first) append(", ");
          first = false;
          render(item.first);
          append(": ");
          render(item.second);
        }
        append("}");
        break;
      }
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined:
        append("null");
        break;
    }
  }

  std::string take() {
    if (full()) text_ = text_.substr(0, max_chars_) + "...";
    return std::move(text_);
  }

 private:
  bool full() const { return text_.size() > max_chars_; }
  void append(std::string_view piece) {
    if (!full()) text_.append(piece);
  }

  std::size_t max_chars_;
  std::string text_;
};

}  // namespace

std::string node_text(const YAML::Node& node, std::size_t max_chars) {
  BoundedRenderer renderer(max_chars);
  renderer.render(node);
  return renderer.take();
}

std::string quote_yaml(std::string_view text) {
  constexpr std::array<char, 16> kHex{'0', '1', '2', '3', '4', '5', '6', '7',
                                      '8', '9', 'a', 'b', 'c', 'd', 'e', 'f'};
  std::string quoted = "\"";
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      // YAML double-quoted escape \xNN (YAML 1.2 section 5.7).
      quoted += "\\x";
      quoted += kHex[byte >> 4];
      quoted += kHex[byte & 0x0f];
    } else {
      quoted += c;
    }
  }
  quoted += '"';
  return quoted;
}

}  // namespace skylink::config_detail
