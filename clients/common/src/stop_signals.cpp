#include "skylink/client/stop_signals.hpp"

#include <pthread.h>

#include <csignal>
#include <cstdlib>
#include <thread>

namespace skylink::client {

void take_stop_signals(std::function<void(int)> on_first) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set, on_first = std::move(on_first)] {
    int sig = 0;
    if (sigwait(&set, &sig) != 0) return;
    on_first(sig);
    if (sigwait(&set, &sig) == 0) std::_Exit(128 + sig);
  }).detach();
}

}  // namespace skylink::client
