// Process shutdown on SIGINT/SIGTERM, without async-signal-unsafe work in a handler: the signals
// are blocked in every thread and one watcher thread receives them with sigwait().
#pragma once

#include <chrono>
#include <functional>

namespace curvetrack::dds {

class Shutdown {
 public:
  // Call first thing in main(), before any thread (Fast DDS creates some) exists, so every thread
  // inherits the blocked mask. Idempotent. A second SIGINT/SIGTERM exits at once (code 130).
  static void install();

  static bool requested();
  // Asks for shutdown from inside the process (as if a signal arrived).
  static void request();
  // Blocks until shutdown is requested or the timeout passes; true if requested.
  static bool wait_for(std::chrono::milliseconds timeout);
  static void wait();
  // Runs fn on the watcher thread when shutdown is requested (e.g. to wake sim-time sleepers).
  static void on_shutdown(std::function<void()> fn);
  // Runs fn on the watcher thread for each SIGHUP (e.g. reload a mission). Installs SIGHUP handling.
  static void on_hangup(std::function<void()> fn);
  // The signal that caused the shutdown (0 if requested in-process or none).
  static int signal_number();
};

}  // namespace curvetrack::dds
