// SIGINT and SIGTERM for programs that stop cleanly: blocked in every thread and taken by a
// thread of their own with sigwait, so that the reaction runs in a normal thread, not in a
// signal handler. A second signal ends the process at once (exit 128 + signal).
#pragma once

#include <functional>

namespace skylink::client {

// Call first in main(), before any thread exists, so that every thread inherits the mask.
// on_first(signal) runs once, in the signal thread.
void take_stop_signals(std::function<void(int)> on_first);

}  // namespace skylink::client
