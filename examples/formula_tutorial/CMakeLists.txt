# A formula built outside the PBS source tree, against the installed SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<where PBS is installed>
#   cmake --build build
#   PBS_PLUGIN_PATH=$PWD/build/plugins pbs plugins --kind formula
cmake_minimum_required(VERSION 3.25)
project(race_pass_formula LANGUAGES CXX)

find_package(pbs 0.1 REQUIRED)

pbs_add_plugin(race_pass SOURCES race_pass.cpp MANIFEST race_pass.json)
