// A small HTTP server for the monitor's web page (civetweb, which prometheus-cpp also uses):
// GET routes by exact path, each answered from memory. Civetweb's worker threads run the
// handlers; a viewer that stops reading is dropped when the request timeout passes, and a
// malformed request is refused by civetweb itself (400) before any handler runs.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace skylink::monitor {

struct HttpRequest {
  std::string path;   // e.g. "/api/fleet"
  std::string query;  // after the '?', not decoded; "" when none
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
};

using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;

struct HttpServerConfig {
  std::string listen = "127.0.0.1:8080";  // address:port (civetweb's listening_ports)
  int threads = 16;                       // viewers served at once
  int request_timeout_ms = 3000;          // a viewer slower than this is dropped
};

class HttpServer {
 public:
  // Starts listening. Throws std::runtime_error with civetweb's reason (port in use,
  // bad address) when it cannot.
  HttpServer(const HttpServerConfig& config, std::map<std::string, HttpHandler> routes);
  ~HttpServer();  // stops: waits for the handlers running
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // The port listened on (useful with port 0: any free one).
  int port() const { return port_; }

  struct Context;  // what civetweb's callbacks see; defined in http_server.cpp

 private:
  std::unique_ptr<Context> context_;
  int port_ = 0;
};

// The value of `key` in a query string "a=1&b=2" ("" if absent); no percent-decoding (the
// API's parameters are numbers).
std::string query_value(const std::string& query, const std::string& key);

}  // namespace skylink::monitor
