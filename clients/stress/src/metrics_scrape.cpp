#include "skylink/stress/metrics_scrape.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <sstream>

namespace skylink::stress {

namespace {

struct Socket {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  ~Socket() {
    if (fd >= 0) close(fd);
  }
};

sockaddr_in loopback(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

}  // namespace

int free_loopback_port() {
  Socket s;
  sockaddr_in a = loopback(0);
  socklen_t length = sizeof a;
  if (s.fd < 0 || bind(s.fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      getsockname(s.fd, reinterpret_cast<sockaddr*>(&a), &length) != 0) {
    return 0;
  }
  return ntohs(a.sin_port);
}

std::optional<std::string> http_get_loopback(int port, const std::string& path,
                                             std::chrono::milliseconds timeout) {
  Socket s;
  const sockaddr_in a = loopback(port);
  if (s.fd < 0 || connect(s.fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    return std::nullopt;
  }
  const std::string request =
      "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
  if (send(s.fd, request.data(), request.size(), MSG_NOSIGNAL) !=
      static_cast<ssize_t>(request.size())) {
    return std::nullopt;
  }
  std::string response;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  char buffer[16384];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd p{s.fd, POLLIN, 0};
    if (left.count() <= 0 || poll(&p, 1, static_cast<int>(left.count())) <= 0) return std::nullopt;
    const ssize_t n = recv(s.fd, buffer, sizeof buffer, 0);
    if (n < 0) return std::nullopt;
    if (n == 0) break;  // Connection: close, the whole answer is in
    response.append(buffer, static_cast<std::size_t>(n));
  }
  const std::size_t body = response.find("\r\n\r\n");
  if (response.rfind("HTTP/1.1 200", 0) != 0 || body == std::string::npos) return std::nullopt;
  // prometheus-cpp answers with Content-Length, not chunked: the body is the rest.
  return response.substr(body + 4);
}

MetricSeries parse_prometheus_text(const std::string& text) {
  MetricSeries series;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t space = line.rfind(' ');
    if (space == std::string::npos || space == 0) continue;
    try {
      series[line.substr(0, space)] = std::stod(line.substr(space + 1));
    } catch (const std::exception&) {
      // "Nan" and the like: not a figure skylink-stress reads.
    }
  }
  return series;
}

std::map<std::string, std::uint64_t> dropped_counts(const MetricSeries& series) {
  static const std::string prefix = "skylink_commands_dropped_total{reason=\"";
  std::map<std::string, std::uint64_t> counts;
  for (const auto& [key, value] : series) {
    if (key.rfind(prefix, 0) != 0 || key.size() < prefix.size() + 2) continue;
    const std::string reason = key.substr(prefix.size(), key.size() - prefix.size() - 2);
    counts[reason] = static_cast<std::uint64_t>(std::llround(value));
  }
  return counts;
}

double series_value(const MetricSeries& series, const std::string& key) {
  const auto it = series.find(key);
  return it == series.end() ? 0.0 : it->second;
}

}  // namespace skylink::stress
