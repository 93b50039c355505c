// Entry points of the kernel plugin library.
#include "armando/registry.hpp"

ARMANDO_PLUGIN_LIBRARY()
