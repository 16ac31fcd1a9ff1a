#include "core/openmp_wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace hgmf {

void restart_with_passive_openmp_wait(char** argv) noexcept {
  if (std::getenv(openmp_wait_policy_variable) != nullptr ||
      std::getenv("GOMP_SPINCOUNT") != nullptr)
    return;
  if (::setenv(openmp_wait_policy_variable, openmp_wait_policy_default, 0) != 0) return;
  ::execv("/proc/self/exe", argv);
  // Only reached if the exec failed (no /proc, say): go on as we are.  The variable stays
  // set, so a child process (a sweep's case) starts with it.
}

}  // namespace hgmf
