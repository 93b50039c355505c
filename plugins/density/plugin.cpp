// Entry points of the armando_density plugin library.
#include "armando/registry.hpp"

ARMANDO_PLUGIN_LIBRARY()
