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

}  // namespace

void ensureOde() {
  static OdeLibrary library;  // initialised once, thread-safe; closed at process exit
  thread_local bool threadReady = false;
  if (!threadReady) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    threadReady = true;
  }
}

}  // namespace roost::sim
