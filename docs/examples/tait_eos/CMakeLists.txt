# An EOS plugin built outside the armando tree, against an installed (or built) armando:
#   cmake -S . -B build -Darmando_DIR=<armando checkout>/build            (a build tree)
#   cmake -S . -B build -Darmando_DIR=<install prefix>/lib/cmake/armando  (an installation)
#   cmake --build build                  (Release flags unless CMAKE_BUILD_TYPE says otherwise)
# then name build/libtait_eos.so in a case's `plugins:` list, or put its folder in
# ARMANDO_PLUGIN_PATH, and select `eos: tait`.
cmake_minimum_required(VERSION 3.25)
project(tait_eos LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(armando REQUIRED)
set(TAIT_LIBRARY_NAME "tait_eos" CACHE STRING "library name (tests build it twice)")
armando_add_plugin(${TAIT_LIBRARY_NAME} SOURCES tait_eos.cpp OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
