# A base map built outside the PBS source tree, against the installed SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<where PBS is installed>
#   cmake --build build
#   PBS_PLUGIN_PATH=$PWD/build/plugins pbs plugins
cmake_minimum_required(VERSION 3.25)
project(ring_map LANGUAGES CXX)

find_package(pbs 0.1 REQUIRED)

pbs_add_plugin(ring_map SOURCES ring_map.cpp MANIFEST ring_map.json)
