// A fatal signal (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) prints what the process was doing
// before it dies: "<program>: fatal signal SIGSEGV (fault address 0x...), backtrace:" and one frame
// per line (binary(+offset) [address]: `addr2line -f -C -e <binary> <offset>` names the line), on
// stderr. The signal then takes its default action, so the exit status (139 for SIGSEGV) and a
// core dump stay what they would have been. A crash in a Fast DDS thread at start-up is otherwise
// just "exit 139" in a test log, with no core on most machines.
//
// Not installed in sanitizer builds: ASan and TSan report fatal signals themselves, better.
#pragma once

namespace curvetrack::service {

// Idempotent; call once, early (run_service does). program is copied (at most 63 characters).
void install_crash_report(const char* program);

// Whether install_crash_report installs anything in this build (false under a sanitizer).
bool crash_report_available();

}  // namespace curvetrack::service
