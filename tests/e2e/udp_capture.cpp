// skylink-udp-capture: records the payload of every IPv4 UDP datagram that crosses the loopback
// interface, so that a test can look for plaintext in what the DDS processes of this host sent
// each other (security_wire.sh). Test-only, never installed. libc and libstdc++ only.
//
//   skylink-udp-capture --out FILE [--seconds S] [--port-min P] [--port-max P]
//   skylink-udp-capture --find HEX[,HEX...] FILE
//   skylink-udp-capture --hex-double VALUE [VALUE...]
//
// Capture: an AF_PACKET raw socket (ETH_P_ALL) bound to "lo". The kernel shows a loopback packet
// to such a socket twice, once going out (PACKET_OUTGOING) and once coming back in
// (PACKET_HOST, PACKET_MULTICAST, ...): only the PACKET_OUTGOING copy is kept, so each datagram
// is recorded once. Kept: IPv4, protocol UDP, not a fragment (a UDP datagram never needs to be
// fragmented on lo: its MTU is 64 KiB; fragments are counted and skipped), destination port in
// [--port-min, --port-max] (default 0-65535). Prints "capturing on lo ..." once the socket is
// bound, then runs until SIGTERM or SIGINT, or for --seconds S (0: stop at once, a privilege
// probe), and ends with "captured N datagrams, B bytes (...)": B counts UDP payload bytes.
//
// FILE: one record per datagram, in capture order: the payload length as a 4-byte unsigned
// little-endian integer, then the UDP payload (no IP or UDP header).
//
// --find: for each HEX pattern (bytes as hex digits, e.g. 0102ff), prints "HEX COUNT" where
// COUNT is the number of FILE's records whose payload holds those bytes (a match never spans
// two records). --hex-double: the 8 bytes of each VALUE as an IEEE 754 binary64, little-endian
// (how CDR little-endian encodes a double), as 16 hex digits, one line each; VALUE is read
// exactly (std::from_chars), so the shortest round-trip text of a double gives back its bytes.
//
// Exit codes: 0 done, 1 runtime error (socket, file), 2 bad usage, 77 the packet socket
// cannot be opened for lack of privilege (CAP_NET_RAW): the test skips.

#include <arpa/inet.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace {

constexpr int kExitOk = 0;
constexpr int kExitError = 1;
constexpr int kExitUsage = 2;
constexpr int kExitNoPrivilege = 77;
constexpr const char* kInterface = "lo";
constexpr std::size_t kFrameMax = 1 << 17;  // lo's MTU (64 KiB) plus headers, with room to spare
constexpr std::size_t kEthernetHeader = 14;
constexpr std::size_t kUdpHeader = 8;

volatile std::sig_atomic_t g_stop = 0;

void on_signal(int) {
  g_stop = 1;
}

void usage(std::FILE* to) {
  std::fputs(
      "usage: skylink-udp-capture --out FILE [--seconds S] [--port-min P] [--port-max P]\n"
      "       skylink-udp-capture --find HEX[,HEX...] FILE\n"
      "       skylink-udp-capture --hex-double VALUE [VALUE...]\n",
      to);
}

[[noreturn]] void die_usage(const std::string& message) {
  std::fprintf(stderr, "skylink-udp-capture: %s\n", message.c_str());
  usage(stderr);
  std::exit(kExitUsage);
}

template <typename T>
std::optional<T> parse_number(std::string_view text) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::optional<std::vector<unsigned char>> parse_hex(std::string_view hex) {
  if (hex.empty() || hex.size() % 2 != 0) return std::nullopt;
  std::vector<unsigned char> bytes;
  for (std::size_t i = 0; i < hex.size(); i += 2) {
    unsigned value = 0;
    const auto [ptr, ec] = std::from_chars(hex.data() + i, hex.data() + i + 2, value, 16);
    if (ec != std::errc() || ptr != hex.data() + i + 2) return std::nullopt;
    bytes.push_back(static_cast<unsigned char>(value));
  }
  return bytes;
}

std::string to_hex(const unsigned char* bytes, std::size_t n) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string hex;
  for (std::size_t i = 0; i < n; ++i) {
    hex += kDigits[bytes[i] >> 4];
    hex += kDigits[bytes[i] & 0xf];
  }
  return hex;
}

// --hex-double VALUE...
int hex_double(const std::vector<std::string>& values) {
  if (values.empty()) die_usage("--hex-double needs at least one VALUE");
  std::vector<std::string> lines;
  for (const std::string& text : values) {
    const std::optional<double> value = parse_number<double>(text);
    if (!value) die_usage("--hex-double: not a number: '" + text + "'");
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &*value, sizeof bytes);
    if constexpr (std::endian::native == std::endian::big) std::reverse(bytes, bytes + 8);
    lines.push_back(to_hex(bytes, sizeof bytes));
  }
  for (const std::string& line : lines) std::printf("%s\n", line.c_str());
  return kExitOk;
}

// --find HEX[,HEX...] FILE
int find(const std::string& patterns_text, const std::string& path) {
  std::vector<std::string> names;
  std::vector<std::vector<unsigned char>> patterns;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = patterns_text.find(',', start);
    const std::string name = patterns_text.substr(start, comma - start);
    const auto bytes = parse_hex(name);
    if (!bytes) die_usage("--find: not a byte string in hex digits: '" + name + "'");
    names.push_back(name);
    patterns.push_back(*bytes);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::FILE* in = std::fopen(path.c_str(), "rb");
  if (in == nullptr) {
    std::fprintf(stderr, "skylink-udp-capture: cannot read %s: %s\n", path.c_str(),
                 std::strerror(errno));
    return kExitError;
  }
  std::vector<std::size_t> counts(patterns.size(), 0);
  std::vector<unsigned char> payload;
  while (true) {
    unsigned char prefix[4];
    const std::size_t got = std::fread(prefix, 1, sizeof prefix, in);
    if (got == 0 && std::feof(in)) break;
    const std::uint32_t length =
        prefix[0] | prefix[1] << 8 | prefix[2] << 16 | static_cast<std::uint32_t>(prefix[3]) << 24;
    if (got == sizeof prefix) {
      payload.resize(length);
      if (std::fread(payload.data(), 1, length, in) != length) payload.clear();
    }
    if (got != sizeof prefix || payload.size() != length) {
      std::fprintf(stderr, "skylink-udp-capture: %s: truncated record\n", path.c_str());
      std::fclose(in);
      return kExitError;
    }
    for (std::size_t p = 0; p < patterns.size(); ++p) {
      const auto& pattern = patterns[p];
      if (std::search(payload.begin(), payload.end(), pattern.begin(), pattern.end()) !=
          payload.end()) {
        ++counts[p];
      }
    }
  }
  std::fclose(in);
  for (std::size_t p = 0; p < patterns.size(); ++p) {
    std::printf("%s %zu\n", names[p].c_str(), counts[p]);
  }
  return kExitOk;
}

struct CaptureOptions {
  std::string out;
  std::optional<double> seconds;
  unsigned port_min = 0;
  unsigned port_max = 65535;
};

struct CaptureCounts {
  std::uint64_t datagrams = 0;
  std::uint64_t bytes = 0;
  std::uint64_t fragments = 0;  // IPv4 UDP fragments, skipped
  std::uint64_t truncated = 0;  // frames larger than the buffer, skipped
};

double monotonic_s() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

std::uint16_t be16(const unsigned char* p) {
  return static_cast<std::uint16_t>(p[0] << 8 | p[1]);
}

// The UDP payload of one outgoing frame, if it is a datagram to keep; nothing otherwise.
std::optional<std::string_view> udp_payload(const unsigned char* frame, std::size_t n,
                                            const CaptureOptions& options, CaptureCounts& counts) {
  if (n < kEthernetHeader + 20 || be16(frame + 12) != ETH_P_IP) return std::nullopt;
  const unsigned char* ip = frame + kEthernetHeader;
  const std::size_t ip_room = n - kEthernetHeader;
  const std::size_t header = static_cast<std::size_t>(ip[0] & 0x0f) * 4;
  const std::size_t total = be16(ip + 2);
  if (ip[0] >> 4 != 4 || header < 20 || total < header || total > ip_room) return std::nullopt;
  if (ip[9] != IPPROTO_UDP) return std::nullopt;
  if ((be16(ip + 6) & 0x3fff) != 0) {  // more fragments, or a fragment offset
    ++counts.fragments;
    return std::nullopt;
  }
  if (total < header + kUdpHeader) return std::nullopt;
  const unsigned char* udp = ip + header;
  const std::size_t udp_length = be16(udp + 4);
  const unsigned port = be16(udp + 2);
  if (udp_length < kUdpHeader || udp_length > total - header) return std::nullopt;
  if (port < options.port_min || port > options.port_max) return std::nullopt;
  return std::string_view(reinterpret_cast<const char*>(udp + kUdpHeader), udp_length - kUdpHeader);
}

bool write_record(std::FILE* out, std::string_view payload) {
  const auto n = static_cast<std::uint32_t>(payload.size());
  const unsigned char prefix[4] = {
      static_cast<unsigned char>(n), static_cast<unsigned char>(n >> 8),
      static_cast<unsigned char>(n >> 16), static_cast<unsigned char>(n >> 24)};
  return std::fwrite(prefix, 1, sizeof prefix, out) == sizeof prefix &&
         std::fwrite(payload.data(), 1, payload.size(), out) == payload.size();
}

int capture(const CaptureOptions& options) {
  // SIGTERM and SIGINT stay blocked but while ppoll waits: a signal always ends the wait.
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
  sigset_t blocked;
  sigset_t wait_mask;
  sigemptyset(&blocked);
  sigaddset(&blocked, SIGTERM);
  sigaddset(&blocked, SIGINT);
  sigprocmask(SIG_BLOCK, &blocked, &wait_mask);
  sigdelset(&wait_mask, SIGTERM);
  sigdelset(&wait_mask, SIGINT);

  const int fd = socket(AF_PACKET, SOCK_RAW | SOCK_CLOEXEC, htons(ETH_P_ALL));
  if (fd < 0) {
    const int error = errno;
    std::fprintf(stderr, "skylink-udp-capture: cannot open an AF_PACKET socket: %s%s\n",
                 std::strerror(error),
                 error == EPERM || error == EACCES ? " (needs CAP_NET_RAW)" : "");
    return error == EPERM || error == EACCES ? kExitNoPrivilege : kExitError;
  }
  const unsigned index = if_nametoindex(kInterface);
  if (index == 0) {
    std::fprintf(stderr, "skylink-udp-capture: no interface %s: %s\n", kInterface,
                 std::strerror(errno));
    close(fd);
    return kExitError;
  }
  // A large receive buffer so that a burst is not dropped (SO_RCVBUFFORCE past rmem_max needs
  // CAP_NET_ADMIN; without it SO_RCVBUF, capped by the kernel). Drops are reported at the end.
  const int buffer_bytes = 32 << 20;
  if (setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &buffer_bytes, sizeof buffer_bytes) != 0) {
    setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buffer_bytes, sizeof buffer_bytes);
  }
  sockaddr_ll address{};
  address.sll_family = AF_PACKET;
  address.sll_protocol = htons(ETH_P_ALL);
  address.sll_ifindex = static_cast<int>(index);
  if (bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    std::fprintf(stderr, "skylink-udp-capture: cannot bind to %s: %s\n", kInterface,
                 std::strerror(errno));
    close(fd);
    return kExitError;
  }
  std::FILE* out = std::fopen(options.out.c_str(), "wb");
  if (out == nullptr) {
    std::fprintf(stderr, "skylink-udp-capture: cannot write %s: %s\n", options.out.c_str(),
                 std::strerror(errno));
    close(fd);
    return kExitError;
  }
  // The statistics count from the last read: start them from now.
  tpacket_stats stats{};
  socklen_t stats_size = sizeof stats;
  getsockopt(fd, SOL_PACKET, PACKET_STATISTICS, &stats, &stats_size);

  std::printf("capturing on %s (udp destination ports %u-%u) into %s\n", kInterface,
              options.port_min, options.port_max, options.out.c_str());
  std::fflush(stdout);

  const double deadline = options.seconds ? monotonic_s() + *options.seconds : 0.0;
  CaptureCounts counts;
  std::vector<unsigned char> frame(kFrameMax);
  int rc = kExitOk;
  while (g_stop == 0 && rc == kExitOk) {
    timespec timeout{};
    timespec* timeout_p = nullptr;
    if (options.seconds) {
      const double left = deadline - monotonic_s();
      if (left <= 0.0) break;
      timeout.tv_sec = static_cast<time_t>(left);
      timeout.tv_nsec = static_cast<long>((left - static_cast<double>(timeout.tv_sec)) * 1e9);
      timeout_p = &timeout;
    }
    pollfd waiting{fd, POLLIN, 0};
    const int ready = ppoll(&waiting, 1, timeout_p, &wait_mask);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) {
      std::fprintf(stderr, "skylink-udp-capture: poll: %s\n", std::strerror(errno));
      rc = kExitError;
      break;
    }
    // Drain what is queued, in bounded rounds: a signal is seen at the next ppoll.
    for (int round = 0; ready > 0 && round < 1024; ++round) {
      sockaddr_ll from{};
      socklen_t from_size = sizeof from;
      const ssize_t n = recvfrom(fd, frame.data(), frame.size(), MSG_DONTWAIT | MSG_TRUNC,
                                 reinterpret_cast<sockaddr*>(&from), &from_size);
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) break;
      if (n < 0) {
        std::fprintf(stderr, "skylink-udp-capture: recv: %s\n", std::strerror(errno));
        rc = kExitError;
        break;
      }
      if (from.sll_pkttype != PACKET_OUTGOING) continue;
      if (static_cast<std::size_t>(n) > frame.size()) {
        ++counts.truncated;
        continue;
      }
      const auto payload = udp_payload(frame.data(), static_cast<std::size_t>(n), options, counts);
      if (!payload) continue;
      if (!write_record(out, *payload)) {
        std::fprintf(stderr, "skylink-udp-capture: cannot write %s: %s\n", options.out.c_str(),
                     std::strerror(errno));
        rc = kExitError;
        break;
      }
      ++counts.datagrams;
      counts.bytes += payload->size();
    }
  }
  stats_size = sizeof stats;
  stats = {};
  getsockopt(fd, SOL_PACKET, PACKET_STATISTICS, &stats, &stats_size);
  close(fd);
  if (std::fclose(out) != 0 && rc == kExitOk) {
    std::fprintf(stderr, "skylink-udp-capture: cannot write %s: %s\n", options.out.c_str(),
                 std::strerror(errno));
    rc = kExitError;
  }
  std::printf(
      "captured %llu datagrams, %llu bytes (kernel drops %u, fragments skipped %llu, "
      "oversized frames skipped %llu)\n",
      static_cast<unsigned long long>(counts.datagrams),
      static_cast<unsigned long long>(counts.bytes), stats.tp_drops,
      static_cast<unsigned long long>(counts.fragments),
      static_cast<unsigned long long>(counts.truncated));
  std::fflush(stdout);
  return rc;
}

unsigned parse_port(const std::string& option, const std::string& text) {
  const auto port = parse_number<unsigned>(text);
  if (!port || *port > 65535) die_usage(option + ": got '" + text + "', allowed 0-65535");
  return *port;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) die_usage("no arguments");
  if (args[0] == "-h" || args[0] == "--help") {
    usage(stdout);
    return kExitOk;
  }
  if (args[0] == "--hex-double") return hex_double({args.begin() + 1, args.end()});
  if (args[0] == "--find") {
    if (args.size() != 3) die_usage("--find takes HEX[,HEX...] and FILE");
    return find(args[1], args[2]);
  }
  CaptureOptions options;
  for (std::size_t i = 0; i < args.size(); i += 2) {
    const std::string& option = args[i];
    if (option != "--out" && option != "--seconds" && option != "--port-min" &&
        option != "--port-max") {
      die_usage("unknown argument '" + option + "'");
    }
    if (i + 1 >= args.size()) die_usage(option + " needs a value");
    const std::string& value = args[i + 1];
    if (option == "--out") {
      if (value.empty()) die_usage("--out needs a file name");
      options.out = value;
    } else if (option == "--seconds") {
      const auto seconds = parse_number<double>(value);
      if (!seconds || !(*seconds >= 0.0 && *seconds <= 86400.0)) {
        die_usage("--seconds: got '" + value + "', allowed 0 to 86400");
      }
      options.seconds = *seconds;
    } else if (option == "--port-min") {
      options.port_min = parse_port(option, value);
    } else {
      options.port_max = parse_port(option, value);
    }
  }
  if (options.out.empty()) die_usage("--out FILE is required");
  if (options.port_min > options.port_max) {
    die_usage("--port-min " + std::to_string(options.port_min) + " is above --port-max " +
              std::to_string(options.port_max));
  }
  return capture(options);
}
