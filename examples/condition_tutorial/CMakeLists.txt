# A tree condition built outside the PBS source tree, against the installed SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<where PBS is installed>
#   cmake --build build
#   PBS_PLUGIN_PATH=$PWD/build/plugins pbs plugins --kind condition
cmake_minimum_required(VERSION 3.25)
project(ball_in_our_half_condition LANGUAGES CXX)

find_package(pbs 0.1 REQUIRED)

pbs_add_plugin(ball_in_our_half SOURCES ball_in_our_half.cpp MANIFEST ball_in_our_half.json)
