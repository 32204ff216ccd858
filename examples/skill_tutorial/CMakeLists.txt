# A skill built outside the PBS source tree, against the installed SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<where PBS is installed>
#   cmake --build build
#   PBS_PLUGIN_PATH=$PWD/build/plugins pbs plugins --kind skill
cmake_minimum_required(VERSION 3.25)
project(wave_skill LANGUAGES CXX)

find_package(pbs 0.1 REQUIRED)

pbs_add_plugin(wave SOURCES wave.cpp MANIFEST wave.json)
