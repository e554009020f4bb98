cmake_minimum_required(VERSION 3.22)
project(shipnav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SHIPNAV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SHIPNAV_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SHIPNAV_WITH_DDS "Find Fast DDS (fastrtps/fastcdr/fastddsgen) for the DDS sink" ON)
option(SHIPNAV_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SHIPNAV_WERROR "Treat compiler warnings as errors" OFF)
option(SHIPNAV_FUZZ "Build the libFuzzer targets fuzz_nmea / fuzz_csv (clang++ only; see tests/fuzz/README.md)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ShipnavDependencies)
include(ShipnavOptions)   # shipnav_warnings / shipnav_sanitizers INTERFACE targets

# One library per folder; the ladder is nav <- filters <- init <- plugins, io at the edge, app on top.
include(ShipnavLibrary)
shipnav_add_library(nav     DEPS Eigen3::Eigen GeographicLib::GeographicLib)
shipnav_add_library(filters DEPS shipnav::nav)
shipnav_add_library(init    DEPS shipnav::filters Ceres::ceres)
shipnav_add_library(plugins DEPS shipnav::init ${CMAKE_DL_LIBS})
shipnav_add_library(io      EXCLUDE dds DEPS shipnav::nav shipnav::filters shipnav::init yaml-cpp nlohmann_json::nlohmann_json)

# Fast DDS lives only in io/dds (its own target shipnav_dds, generated IDL code); off: no DDS anywhere.
if(SHIPNAV_WITH_DDS AND EXISTS ${PROJECT_SOURCE_DIR}/io/dds/CMakeLists.txt)
  add_subdirectory(io/dds)
endif()

add_subdirectory(app)
include(ShipnavInstall)  # cmake --install: find_package(shipnav) (examples/embed builds against it)

if(SHIPNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(examples/strategy_plugin)  # example strategy plugin + loader fixtures (after tests/)
endif()
if(SHIPNAV_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(SHIPNAV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
