// Weak fallbacks for subcommands whose files are not in the tree yet (removed once they are).
#include <cstdio>

#include "commands.hpp"

namespace armando::app {
[[gnu::weak]] int cmd_eos(int, char**) {
  std::fprintf(stderr, "armando: error: eos command not built\n");
  return 1;
}
[[gnu::weak]] int cmd_spray(int, char**) {
  std::fprintf(stderr, "armando: error: spray command not built\n");
  return 1;
}
}  // namespace armando::app
