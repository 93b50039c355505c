// The OpenMP wait policy armando runs with (see wait_policy.cpp).
#pragma once

namespace armando::app {

// Unless the environment already chooses one (OMP_WAIT_POLICY or GOMP_SPINCOUNT), re-execute
// this program with OMP_WAIT_POLICY=passive. Returns only when no re-execution took place
// (a policy was set, or exec failed: the run goes on with the default policy).
void ensure_passive_wait(char** argv);

}  // namespace armando::app
