include(GoogleTest)
# Monte-Carlo accuracy executables (ten seeds of 30-minute voyages, re-run EKFs): labelled `monte_carlo` instead of
# their folder. The sanitizer run of scripts/test.sh leaves them out (`-LE monte_carlo`): they add no code path
# the single-seed tests do not run, and under ASan they would take most of the CI budget.
# The full-length demo check (30 + 60 min voyage, initialization with xy_ceres) shares the label for the same reason.
set(shipnav_monte_carlo_tests test_init_initializer_accuracy_test test_init_xy_refine_test test_app_demo_outage_test)
# Every tests/<folder>/*_test.cpp becomes one executable `test_<folder>_<name>` linked against the whole engine.
file(GLOB_RECURSE test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${test_srcs})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(folder ${dir} NAME)
  set(exe test_${folder}_${name})
  add_executable(${exe} ${src})
  target_link_libraries(${exe} PRIVATE shipnav_app GTest::gtest_main GTest::gmock shipnav_warnings)
  target_compile_definitions(${exe} PRIVATE SHIPNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            SHIPNAV_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # One label per test: gtest_discover_tests passes its PROPERTIES through a script unquoted, so a list
  # ("init;monte_carlo") would lose all but its first element.
  set(label ${folder})
  if(exe IN_LIST shipnav_monte_carlo_tests)
    set(label monte_carlo)
  endif()
  gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${label})
endforeach()

# The installed package: examples/embed built against `cmake --install` of this build and compared with
# `shipnav run` (scripts/package_test.sh). Release build only: an ASan-instrumented install would need the
# sanitizer runtime in the example as well, and it adds no code path of its own.
if(NOT SHIPNAV_SANITIZE)
  add_test(NAME Package.EmbeddedEngineBuiltAgainstTheInstallEqualsShipnavRun
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/package_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(Package.EmbeddedEngineBuiltAgainstTheInstallEqualsShipnavRun PROPERTIES LABELS package TIMEOUT 600)
endif()
