#include "service/crash_report.hpp"

#include <execinfo.h>
#include <signal.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define CURVETRACK_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define CURVETRACK_SANITIZED 1
#endif
#endif

namespace curvetrack::service {

#ifndef CURVETRACK_SANITIZED
namespace {

constexpr int kFatalSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
char g_program[64] = "curvetrack";
// The handler's own stack: a stack overflow is a SIGSEGV too, and must still be reported.
alignas(16) char g_alt_stack[64 * 1024];

// Only async-signal-safe calls from here on: write(2), backtrace_symbols_fd, no allocation.
void put(const char* text) { (void)!::write(STDERR_FILENO, text, std::strlen(text)); }

void put_hex(std::uintptr_t v)
{
  char buf[2 + 2 * sizeof v + 1];
  char* p = buf + sizeof buf - 1;
  *p = '\0';
  do {
    *--p = "0123456789abcdef"[v & 0xf];
    v >>= 4;
  } while (v != 0);
  *--p = 'x';
  *--p = '0';
  put(p);
}

const char* signal_name(int sig)
{
  switch (sig) {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGILL:
      return "SIGILL";
    case SIGABRT:
      return "SIGABRT";
    default:
      return "a fatal signal";
  }
}

void on_fatal_signal(int sig, siginfo_t* info, void*)
{
  put(g_program);
  put(": fatal signal ");
  put(signal_name(sig));
  if (sig != SIGABRT && info) {
    put(" (fault address ");
    put_hex(reinterpret_cast<std::uintptr_t>(info->si_addr));
    put(")");
  }
  put(", backtrace:\n");
  void* frames[64];
  const int n = ::backtrace(frames, 64);
  ::backtrace_symbols_fd(frames, n, STDERR_FILENO);
  // SA_RESETHAND restored the default action: re-raise so the process dies of this signal.
  ::raise(sig);
}

}  // namespace
#endif  // CURVETRACK_SANITIZED

bool crash_report_available()
{
#ifdef CURVETRACK_SANITIZED
  return false;
#else
  return true;
#endif
}

void install_crash_report(const char* program)
{
#ifdef CURVETRACK_SANITIZED
  (void)program;
#else
  static bool installed = false;
  if (installed) return;
  installed = true;
  if (program) {
    const char* base = std::strrchr(program, '/');
    std::strncpy(g_program, base ? base + 1 : program, sizeof g_program - 1);
  }
  // backtrace() loads libgcc on first use, which allocates: do it now, not in the handler.
  void* warm[1];
  (void)::backtrace(warm, 1);
  stack_t stack{};
  stack.ss_sp = g_alt_stack;
  stack.ss_size = sizeof g_alt_stack;
  ::sigaltstack(&stack, nullptr);
  struct sigaction action {};
  action.sa_sigaction = on_fatal_signal;
  action.sa_flags = SA_SIGINFO | SA_RESETHAND | SA_ONSTACK;
  sigemptyset(&action.sa_mask);
  for (int sig : kFatalSignals) ::sigaction(sig, &action, nullptr);
#endif
}

}  // namespace curvetrack::service
