// OpenMP threads that reach a barrier first spin before they sleep: libgomp's default is
// ~300,000 polls, milliseconds. On a machine already loaded by other work the spinning
// thread takes the core that the thread it waits for needs, at every barrier of every step:
// 100 steps of configs/dam_break_2d_fixed.yaml beside two busy loops took 31 s with 2
// threads against 3.1 s with 1; with OMP_WAIT_POLICY=passive, 1.9 s (bench/README.md,
// bench/loaded_machine.sh). A passive wait costs a futex wake per barrier (microseconds) on
// an idle machine, where a step takes milliseconds or more.
//
// libgomp reads its wait policy once, when it is loaded (before main), so the only way to
// change it from inside is to start afresh: execv of /proc/self/exe with the variable set.
// The variable is the guard (the new process finds it set and goes on).
#include "wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace armando::app {

void ensure_passive_wait(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 0) != 0) return;
  execv("/proc/self/exe", argv);
  // exec failed (no /proc): the default policy, which only costs speed on a loaded machine.
}

}  // namespace armando::app
