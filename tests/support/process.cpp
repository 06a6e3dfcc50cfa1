#include "support/process.hpp"

#include <signal.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace curvetrack::test {

int test_domain_id()
{
  // 200 domains (20-219) for the test processes ctest runs in parallel. The pid picks where to
  // start; an flock on /tmp/curvetrack-test-domain-N.lock, held (fd left open, not inherited) until
  // this process exits, makes the choice exclusive: two tests whose pids differ by a multiple of
  // 200 once shared a domain and flew each other's vehicles.
  static const int id = [] {
    if (const char* forced = std::getenv("CURVETRACK_TEST_DOMAIN_ID")) return std::atoi(forced);
    constexpr int kFirst = 20, kCount = 200;
    const int start = static_cast<int>(getpid() % kCount);
    for (int k = 0; k < kCount; ++k) {
      const int domain = kFirst + (start + k) % kCount;
      const std::string lock = "/tmp/curvetrack-test-domain-" + std::to_string(domain) + ".lock";
      const int fd = ::open(lock.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return domain;
      ::close(fd);
    }
    return kFirst + start;  // all taken (or /tmp unusable): the old choice
  }();
  return id;
}

std::string bin(const std::string& name) { return std::string(CURVETRACK_BIN_DIR) + "/" + name; }

std::string make_temp_dir(const std::string& prefix)
{
  std::string pattern = "/tmp/" + prefix + "-XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed");
  return buf.data();
}

namespace {
std::string read_file(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv, std::map<std::string, std::string> extra_env)
    : argv_(std::move(argv))
{
  const std::string dir = make_temp_dir("curvetrack-proc");
  stdout_path_ = dir + "/stdout";
  stderr_path_ = dir + "/stderr";

  std::map<std::string, std::string> env;
  for (char** e = environ; *e; ++e) {
    const char* eq = std::strchr(*e, '=');
    if (eq) env[std::string(*e, static_cast<size_t>(eq - *e))] = eq + 1;
  }
  env["ROS_DOMAIN_ID"] = std::to_string(test_domain_id());
  for (auto& [k, v] : extra_env) env[k] = v;
  std::vector<std::string> env_strings;
  for (auto& [k, v] : env) env_strings.push_back(k + "=" + v);
  std::vector<char*> envp;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<char*> args;
  for (auto& a : argv_) args.push_back(a.data());
  args.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, stdout_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, stderr_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK);
  const int rc = posix_spawn(&pid_, args[0], &actions, &attr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("cannot start " + argv_[0] + ": " + std::strerror(rc));
}

void clean_stale_shared_memory()
{
  // Fast DDS 2.9.1 can crash a participant that opens a shared-memory port a SIGKILLed (or crashed)
  // process left half-written (fixed upstream in 2.10/2.11, "Improve SHM resilience to crashing
  // participants"), and the next test on that domain opens the same ports. `fastdds shm clean`
  // removes only segments no live process holds, so the tests running alongside keep theirs.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  char* argv[] = {const_cast<char*>("fastdds"), const_cast<char*>("shm"), const_cast<char*>("clean"), nullptr};
  pid_t pid = 0;
  // No fastdds (fastdds-tools not installed): nothing to clean with.
  if (posix_spawnp(&pid, "fastdds", &actions, nullptr, argv, environ) == 0) {
    int status = 0;
    waitpid(pid, &status, 0);
  }
  posix_spawn_file_actions_destroy(&actions);
}

ChildProcess::~ChildProcess()
{
  if (pid_ > 0 && running()) {
    // SIGTERM first: a service then deletes its DDS participant and frees its shared-memory
    // segments; a SIGKILLed one can leave a segment locked for the next test on that domain.
    ::kill(-pid_, SIGTERM);
    if (!wait_for_exit(std::chrono::milliseconds(3000))) {
      ::kill(-pid_, SIGKILL);
      int status = 0;
      waitpid(pid_, &status, 0);
      clean_stale_shared_memory();
    }
  }
  // The captured output lived only for this test's failure messages.
  std::remove(stdout_path_.c_str());
  std::remove(stderr_path_.c_str());
  ::rmdir(stdout_path_.substr(0, stdout_path_.rfind('/')).c_str());
}

bool ChildProcess::running()
{
  if (exit_code_) return false;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == 0) return true;
  if (r == pid_) exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  else exit_code_ = -1;
  // A process that died without deleting its participant left its shared-memory ports behind.
  if (r == pid_ && WIFSIGNALED(status) && WTERMSIG(status) != SIGTERM && WTERMSIG(status) != SIGINT)
    clean_stale_shared_memory();
  return false;
}

void ChildProcess::signal(int sig)
{
  if (pid_ > 0 && running()) ::kill(-pid_, sig);
}

std::optional<int> ChildProcess::wait_for_exit(std::chrono::milliseconds timeout)
{
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return exit_code_;
}

bool ChildProcess::wait_for_output(const std::string& needle, std::chrono::milliseconds timeout, bool from_stderr)
{
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if ((from_stderr ? errors() : output()).find(needle) != std::string::npos) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    if (!running()) {  // one last look: the line may have landed just before the exit
      return (from_stderr ? errors() : output()).find(needle) != std::string::npos;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::string ChildProcess::output() const { return read_file(stdout_path_); }
std::string ChildProcess::errors() const { return read_file(stderr_path_); }

namespace {
// The first and the last lines of a long output: a failure message that shows where a run began
// and where it stopped (a CI log keeps only part of a long one).
std::string head_and_tail(const std::string& text, std::size_t head = 40, std::size_t tail = 120)
{
  std::vector<std::size_t> starts{0};
  for (std::size_t i = 0; i + 1 < text.size(); ++i)
    if (text[i] == '\n') starts.push_back(i + 1);
  if (starts.size() <= head + tail) return text;
  const std::size_t cut_from = starts[head], cut_to = starts[starts.size() - tail];
  return text.substr(0, cut_from) + "[... " + std::to_string(starts.size() - head - tail) + " lines ...]\n" +
         text.substr(cut_to);
}
}  // namespace

std::string ChildProcess::describe() const
{
  std::string cmd;
  for (auto& a : argv_) cmd += a + " ";
  std::string status = exit_code_ ? "exited " + std::to_string(*exit_code_) : "running";
  return "$ " + cmd + "\n[" + status + "]\n--- stderr ---\n" + head_and_tail(errors()) + "--- stdout ---\n" +
         head_and_tail(output());
}

}  // namespace curvetrack::test
