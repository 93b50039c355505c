// Entry points of the armando_smoothing plugin library.
#include "armando/registry.hpp"

ARMANDO_PLUGIN_LIBRARY()
