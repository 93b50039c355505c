// Entry points of the armando_term plugin library.
#include "armando/registry.hpp"

ARMANDO_PLUGIN_LIBRARY()
