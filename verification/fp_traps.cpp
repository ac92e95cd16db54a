#include "tandem/verification/fp_traps.hpp"

#include <dlfcn.h>
#include <signal.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace tandem::verification {

namespace {

volatile long trap_run = -1;

const char* exceptionName(int code) {
  switch (code) {
    case FPE_FLTINV:
      return "invalid operation (a NaN computed)";
    case FPE_FLTOVF:
      return "overflow";
    case FPE_FLTDIV:
      return "division by zero";
    default:
      return "floating-point exception";
  }
}

// Exits from the handler: the report is all that is left to do (stdio, as a last act).
void report(int, siginfo_t* info, void*) {
  Dl_info where{};
  const bool named = dladdr(info->si_addr, &where) != 0;
  const auto pc = reinterpret_cast<std::uintptr_t>(info->si_addr);
  const auto base = named ? reinterpret_cast<std::uintptr_t>(where.dli_fbase) : 0;
  std::fprintf(stderr, "\ntandem-verify: floating-point trap in run %ld: %s at %s+0x%lx (%s)\n", trap_run,
               exceptionName(info->si_code), named && where.dli_fname ? where.dli_fname : "?",
               static_cast<unsigned long>(pc - base),
               named && where.dli_sname ? where.dli_sname : "addr2line -f -C -e <file> <offset> names it");
  std::fflush(stderr);
  _exit(3);
}

}  // namespace

void installTrapReport() {
  struct sigaction action {};
  action.sa_sigaction = report;
  action.sa_flags = SA_SIGINFO;
  sigemptyset(&action.sa_mask);
  sigaction(SIGFPE, &action, nullptr);
}

void setTrapRun(long index) { trap_run = index; }

}  // namespace tandem::verification
