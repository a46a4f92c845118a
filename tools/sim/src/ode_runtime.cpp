#include "ode_runtime.hpp"

#include <ode/ode.h>

namespace roost::sim {

namespace {

struct OdeLibrary {
  OdeLibrary() { dInitODE2(0); }
  ~OdeLibrary() { dCloseODE(); }
  OdeLibrary(const OdeLibrary&) = delete;
  OdeLibrary& operator=(const OdeLibrary&) = delete;
};

// ODE's per-thread data (collision and stepper caches) for one thread, released when the thread ends.
// A thread_local is destroyed before the process's statics, so the main thread's data goes before
// dCloseODE.
struct OdeThreadData {
  OdeThreadData() { dAllocateODEDataForThread(dAllocateMaskAll); }
  ~OdeThreadData() { dCleanupODEAllDataForThread(); }
  OdeThreadData(const OdeThreadData&) = delete;
  OdeThreadData& operator=(const OdeThreadData&) = delete;
};

}  // namespace

void ensureOde() {
  static OdeLibrary library;  // initialised once, thread-safe; closed at process exit
  thread_local OdeThreadData threadData;
}

}  // namespace roost::sim
