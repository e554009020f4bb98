# Embedding shipnav: a program built against the installed package only (no shipnav sources).
#   cmake --install build --prefix /tmp/shipnav-install
#   cmake -S examples/embed -B /tmp/embed -DCMAKE_PREFIX_PATH=/tmp/shipnav-install && cmake --build /tmp/embed
cmake_minimum_required(VERSION 3.22)
project(shipnav_embed_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(shipnav 0.1 REQUIRED)
add_executable(embed_engine main.cpp)
target_link_libraries(embed_engine PRIVATE shipnav::app)
