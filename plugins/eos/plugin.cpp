// Entry points of the equation-of-state plugin library.
#include "armando/registry.hpp"

ARMANDO_PLUGIN_LIBRARY()
