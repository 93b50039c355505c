// Entry points of the strength plugin library.
#include "armando/registry.hpp"

ARMANDO_PLUGIN_LIBRARY()
