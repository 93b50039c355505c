// Entry points of the neighbour-search plugin library (all_pairs, linked_list).
#include "armando/registry.hpp"

ARMANDO_PLUGIN_LIBRARY()
