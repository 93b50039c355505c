#include "armando/registry.hpp"

ARMANDO_PLUGIN_LIBRARY()
