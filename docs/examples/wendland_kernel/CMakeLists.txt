# A kernel plugin built outside the armando tree, against an installed (or built) armando:
#   cmake -S . -B build -Darmando_DIR=<armando checkout>/build            (a build tree)
#   cmake -S . -B build -Darmando_DIR=<install prefix>/lib/cmake/armando  (an installation)
#   cmake --build build                  (Release flags unless CMAKE_BUILD_TYPE says otherwise)
# then name build/libwendland_kernel.so in a case's `plugins:` list, or put its folder in
# ARMANDO_PLUGIN_PATH, and select `kernel: wendland_c2_example`.
cmake_minimum_required(VERSION 3.25)
project(wendland_kernel LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(armando REQUIRED)
armando_add_plugin(wendland_kernel SOURCES wendland_kernel.cpp OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
