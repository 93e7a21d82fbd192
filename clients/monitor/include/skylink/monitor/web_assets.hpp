// The live page's files (clients/monitor/web/), compiled into skylink-monitor so that it
// serves them without a document root and without the internet.
#pragma once

#include <array>
#include <string_view>

namespace skylink::monitor {

struct WebAsset {
  std::string_view path;  // e.g. "/app.js"
  std::string_view content_type;
  std::string_view body;
};

const std::array<WebAsset, 3>& web_assets();

}  // namespace skylink::monitor
