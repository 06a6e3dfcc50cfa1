// Starting real executables from tests: a child process with its output captured to files, and
// waits that end on an event (a line printed, an exit) or a deadline — never a blind sleep.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace curvetrack::test {

// A DDS domain of this test process's own, so tests that run in parallel never see each other.
int test_domain_id();

// The path of an executable in build/bin (CURVETRACK_BIN_DIR).
std::string bin(const std::string& name);

// A fresh temporary directory for one test (removed by the caller if it wants).
std::string make_temp_dir(const std::string& prefix);

// Removes the Fast DDS shared-memory segments that no live process holds (`fastdds shm clean`):
// ChildProcess calls it when a child died of a signal other than SIGTERM/SIGINT.
void clean_stale_shared_memory();

class ChildProcess {
 public:
  // Starts argv[0] (a path) with the current environment plus extra_env; ROS_DOMAIN_ID is set to
  // test_domain_id() unless extra_env sets it. The child leads its own process group.
  explicit ChildProcess(std::vector<std::string> argv, std::map<std::string, std::string> extra_env = {});
  ~ChildProcess();  // SIGTERM to the process group if still running, SIGKILL after 3 s
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  void signal(int sig);        // to the child's process group
  // Exit code (0..255), or 128 + signal number if killed; nullopt on timeout.
  std::optional<int> wait_for_exit(std::chrono::milliseconds timeout);
  // True once `needle` appears in stdout (or stderr if from_stderr).
  bool wait_for_output(const std::string& needle, std::chrono::milliseconds timeout, bool from_stderr = false);
  std::string output() const;  // stdout so far
  std::string errors() const;  // stderr so far
  std::string describe() const;  // command line, exit status and both outputs, for failure messages

 private:
  std::vector<std::string> argv_;
  std::string stdout_path_;
  std::string stderr_path_;
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

}  // namespace curvetrack::test
