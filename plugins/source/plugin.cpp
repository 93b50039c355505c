// Entry points of the armando_source plugin library.
#include "armando/registry.hpp"

ARMANDO_PLUGIN_LIBRARY()
