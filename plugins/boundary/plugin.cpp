// Entry points of the armando_boundary plugin library.
#include "armando/registry.hpp"

ARMANDO_PLUGIN_LIBRARY()
