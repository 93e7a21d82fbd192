#include "skylink/monitor/http_server.hpp"

#include <civetweb.h>
#include <spdlog/spdlog.h>

#include <stdexcept>
#include <vector>

namespace skylink::monitor {

struct HttpServer::Context {
  std::map<std::string, HttpHandler> routes;
  mg_context* civet = nullptr;
};

namespace {

void write_response(mg_connection* conn, const HttpResponse& response) {
  const char* reason = response.status == 200   ? "OK"
                       : response.status == 400 ? "Bad Request"
                       : response.status == 404 ? "Not Found"
                                                : "Error";
  mg_printf(conn,
            "HTTP/1.1 %d %s\r\nContent-Type: %s\r\nContent-Length: %zu\r\n"
            "Cache-Control: no-store\r\nConnection: close\r\n\r\n",
            response.status, reason, response.content_type.c_str(), response.body.size());
  mg_write(conn, response.body.data(), response.body.size());
}

int handle(mg_connection* conn, void* data) {
  auto& context = *static_cast<HttpServer::Context*>(data);
  const mg_request_info* info = mg_get_request_info(conn);
  HttpResponse response;
  if (std::string(info->request_method) != "GET") {
    response = {405, "text/plain", "only GET\n"};
  } else {
    HttpRequest request;
    request.path = info->local_uri != nullptr ? info->local_uri : "";
    request.query = info->query_string != nullptr ? info->query_string : "";
    const auto route = context.routes.find(request.path);
    if (route == context.routes.end()) {
      response = {404, "text/plain", "no such page: " + request.path + "\n"};
    } else {
      try {
        response = route->second(request);
      } catch (const std::exception& e) {
        response = {500, "text/plain", std::string(e.what()) + "\n"};
      }
    }
  }
  write_response(conn, response);
  return response.status;
}

int log_message(const mg_connection*, const char* message) {
  spdlog::debug("http: {}", message);
  return 1;  // logged here, not on stderr by civetweb
}

}  // namespace

HttpServer::HttpServer(const HttpServerConfig& config, std::map<std::string, HttpHandler> routes)
    : context_(std::make_unique<Context>()) {
  context_->routes = std::move(routes);
  mg_init_library(0);
  const std::string threads = std::to_string(config.threads);
  const std::string timeout = std::to_string(config.request_timeout_ms);
  const char* options[] = {"listening_ports",
                           config.listen.c_str(),
                           "num_threads",
                           threads.c_str(),
                           "request_timeout_ms",
                           timeout.c_str(),
                           "enable_keep_alive",
                           "no",
                           nullptr};
  mg_callbacks callbacks{};
  callbacks.log_message = log_message;
  mg_init_data init{};
  init.callbacks = &callbacks;
  init.user_data = context_.get();
  init.configuration_options = options;
  char error_text[256] = {};
  unsigned error_code = 0;
  mg_error_data error{&error_code, error_text, sizeof error_text};
  context_->civet = mg_start2(&init, &error);
  if (context_->civet == nullptr) {
    mg_exit_library();
    throw std::runtime_error("http: cannot listen on " + config.listen + ": " +
                             (error_text[0] != '\0' ? error_text : "civetweb refused to start") +
                             " (is the port in use, or the address not of this host?)");
  }
  // One handler for every path (civetweb matches "/" as a prefix of all): it looks the exact
  // path up itself, and answers unknown ones with a 404 rather than civetweb's file serving.
  mg_set_request_handler(context_->civet, "/", handle, context_.get());
  mg_server_port ports[4] = {};
  if (mg_get_server_ports(context_->civet, 4, ports) > 0) port_ = ports[0].port;
}

HttpServer::~HttpServer() {
  mg_stop(context_->civet);
  mg_exit_library();
}

std::string query_value(const std::string& query, const std::string& key) {
  std::size_t start = 0;
  while (start <= query.size()) {
    const std::size_t end = std::min(query.find('&', start), query.size());
    const std::string pair = query.substr(start, end - start);
    const std::size_t eq = pair.find('=');
    if (pair.substr(0, eq) == key) return eq == std::string::npos ? "" : pair.substr(eq + 1);
    start = end + 1;
  }
  return "";
}

}  // namespace skylink::monitor
