// A library built for another plugin ABI: loading it must be a clear error naming both.
#include "armando/registry.hpp"

extern "C" [[gnu::visibility("default")]] int armando_plugin_abi_version() {
  return armando::abi_version + 100;
}
extern "C" [[gnu::visibility("default")]] void armando_plugin_register(armando::Registry&) {}
