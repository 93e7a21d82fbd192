// skylink-notify-listen <socket path>: stands in for systemd's notification socket
// (sd_notify(3)): binds a UNIX datagram socket at the path and prints every message it
// receives, one line per variable, flushed, until SIGTERM. Test-only, libc only.
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2 || std::strlen(argv[1]) >= sizeof(sockaddr_un::sun_path)) {
    std::fprintf(stderr, "usage: skylink-notify-listen <socket path, < 108 characters>\n");
    return 2;
  }
  const int fd = socket(AF_UNIX, SOCK_DGRAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, argv[1], sizeof(address.sun_path) - 1);
  unlink(argv[1]);
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    std::perror("skylink-notify-listen: bind");
    return 1;
  }
  std::printf("listening\n");
  std::fflush(stdout);
  char buffer[4096];
  for (;;) {
    const ssize_t n = recv(fd, buffer, sizeof buffer - 1, 0);
    if (n < 0) return 1;
    buffer[n] = '\0';
    std::printf("%s\n", buffer);
    std::fflush(stdout);
  }
}
