// Every benchmark binary runs under the application's memory policy (core/memory_policy.hpp), peers
// included: a kernel measured with glibc's default would pay page faults the application does not.
#include "core/memory_policy.hpp"

namespace {
const bool policy_set = (airclay::keep_freed_memory_for_reuse(), true);
}  // namespace
