#include "server_bridge/standin/physics/ode_handles.hpp"

#include <mutex>

namespace ssl::standin {

void ensure_ode_initialised() {
  static std::once_flag once;
  std::call_once(once, [] { dInitODE2(0); });
  // Cheap when already done for this thread.
  dAllocateODEDataForThread(dAllocateMaskAll);
}

}  // namespace ssl::standin
