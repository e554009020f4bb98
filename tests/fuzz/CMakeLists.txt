# libFuzzer targets for the NMEA and CSV parsers and the YAML config loader (SHIPNAV_FUZZ=ON). The parser targets
# compile only the parser sources they exercise, with coverage instrumentation and ASan + UBSan, so a fuzz build
# takes seconds, not the whole engine. fuzz_config instruments the config sources (io/config*.cpp and the io
# files they validate with) and links the nav / filters / init sources it validates against uninstrumented.
# scripts/fuzz.sh builds and runs them for a bounded time; .ci/run calls it.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SHIPNAV_FUZZ=ON needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(fuzz_parser_srcs
  ${PROJECT_SOURCE_DIR}/io/nmea_parse.cpp ${PROJECT_SOURCE_DIR}/io/nmea_stream.cpp
  ${PROJECT_SOURCE_DIR}/io/imu_csv_reader.cpp ${PROJECT_SOURCE_DIR}/io/utc_time.cpp
  ${PROJECT_SOURCE_DIR}/io/atomic_file.cpp ${PROJECT_SOURCE_DIR}/nav/rotation.cpp)
set(fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

add_library(shipnav_fuzz_parsers STATIC ${fuzz_parser_srcs})
target_include_directories(shipnav_fuzz_parsers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shipnav_fuzz_parsers PUBLIC Eigen3::Eigen)
target_compile_options(shipnav_fuzz_parsers PUBLIC ${fuzz_flags} PRIVATE -fsanitize=fuzzer-no-link)

foreach(target nmea csv)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE shipnav_fuzz_parsers)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

# The config loader: the io sources it needs, instrumented (utc_time and nav/rotation from the parser library
# above: the same instrumented objects). The validators of the other folders it calls are built from their sources
# here, without fuzzer coverage or sanitizers (their code is not what is fuzzed here), and only the ones the
# linker takes: linking the whole nav / filters / init libraries compiled all 41 of their sources with clang for
# the 15 objects fuzz_config uses (the EKF and the initialization strategies, the bulk of the fuzz build's time,
# are never linked). A new dependency of the config code on another engine source shows up as an undefined
# reference when fuzz_config is linked; the list is what `-Wl,--trace` shows the linker taking from the libraries.
file(GLOB fuzz_config_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/io/config*.cpp)
list(APPEND fuzz_config_srcs ${PROJECT_SOURCE_DIR}/io/dds_config.cpp ${PROJECT_SOURCE_DIR}/io/output_config.cpp
     ${PROJECT_SOURCE_DIR}/io/filter_settings.cpp)
set(fuzz_config_deps_srcs "")
foreach(src nav/earth nav/signal nav/sim_random nav/sim_sensors nav/sim_ship_motion nav/simulator nav/tg_sampled
            nav/trajectory_generator filters/alignment filters/ekf_config filters/error_state filters/imu_saturation
            init/init_config
            init/strategy_params init/xy_config)
  list(APPEND fuzz_config_deps_srcs ${PROJECT_SOURCE_DIR}/${src}.cpp)
endforeach()
add_library(shipnav_fuzz_config_deps STATIC ${fuzz_config_deps_srcs})
target_include_directories(shipnav_fuzz_config_deps PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(shipnav_fuzz_config_deps PUBLIC Eigen3::Eigen GeographicLib::GeographicLib)
add_library(shipnav_fuzz_config_lib STATIC ${fuzz_config_srcs})
target_include_directories(shipnav_fuzz_config_lib PUBLIC ${PROJECT_SOURCE_DIR})
# The parser library after the deps library: it has the nav/rotation they call (the deps library does not link it
# itself, which would give its sources the parser library's sanitizer flags).
target_link_libraries(shipnav_fuzz_config_lib PUBLIC shipnav_fuzz_config_deps shipnav_fuzz_parsers yaml-cpp)
target_compile_options(shipnav_fuzz_config_lib PRIVATE -fsanitize=fuzzer-no-link)
add_executable(fuzz_config ${CMAKE_CURRENT_SOURCE_DIR}/config_fuzz.cpp)
target_link_libraries(fuzz_config PRIVATE shipnav_fuzz_config_lib)
target_compile_options(fuzz_config PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_config PRIVATE -fsanitize=fuzzer,address,undefined)
