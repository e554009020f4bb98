include(GoogleTest)
# Test executables: one per folder, `test_<folder>`, built from all its tests/<folder>/*_test.cpp (each linked against
# the whole engine: one link per folder instead of one per file, which in the Release + ASan builds of CI was ~65 links
# of the engine twice, plus a gtest_discover_tests run each). ctest still runs one process per test (gtest_discover_tests),
# with the folder as its label.
# Monte-Carlo accuracy tests (ten seeds of 30-minute voyages, re-run EKFs) stay executables of their own,
# `test_<folder>_<name>`, labelled `monte_carlo` instead of their folder. The sanitizer run of scripts/test.sh leaves
# them out (`-LE monte_carlo`): they add no code path the single-seed tests do not run, and under ASan they would take
# most of the CI budget. The full-length demo check (30 + 60 min voyage, initialization with xy_ceres) shares the label
# for the same reason. The sanitizer build of scripts/test.sh does not even build them
# (-DSHIPNAV_MONTE_CARLO_TESTS=OFF).
option(SHIPNAV_MONTE_CARLO_TESTS "Build the monte_carlo test executables" ON)
set(shipnav_monte_carlo_tests init/initializer_accuracy_test init/xy_refine_test app/demo_outage_test)

# Tests that repeat, on long voyages or many re-runs, code paths that shorter tests of the same folder run
# (label `slow` instead of their folder). They run in the Release suite; the sanitizer run of scripts/test.sh leaves
# them out (`-LE "monte_carlo|slow"`), which keeps it at a few minutes while every source still runs under ASan +
# UBSan through the shorter tests. Per folder (the executable's name): `shipnav_slow_tests_<folder>`, gtest names.
# A renamed test silently moves back into its folder's label (and into the sanitizer run), never out of the suite.
# Each with what runs its code under the sanitizers instead (times: ASan, clean-clone CI run of d9b18a5):
#  XyLandscape.GridPathIsTheLoopTable (380 s before it was cut to 2 loops): xy_grid by XyGridSmall.* (plugins).
#  XyLandscape.CeresPathRunsFromTheStartToTheResultDownhill (61 s): xy_ceres with its coarse stage and the path
#    it records by InitCommand.PrintsThePaperTablesAndWritesTheReports (the default init runs xy_ceres).
#  XyObjective.DifferenceStepStudy (23 s): the objective by the other XyObjective.* tests.
#  XyRefine.StraightCalmVoyageTriggersTheGuard (284 s before the coarse stage was taken out): the guard by
#    XyObjective.CovarianceHelpersAndGuard, the refiner by the tests above.
#  DemoOutage.LandscapeRunGivesTheRefinerPathsResidualsAndTheirPlots (231 s): the landscape by
#    XyLandscape.IsTheObjectiveOnTheGridAroundThePaths, demo --out by DemoOutage.OutDirGets...; not under the
#    sanitizers: only the landscape / compared-refiner part of the demo's output writer.
#  DemoOutage.SwappingTheStrategyInTheConfigChangesOnlyTheStrategy (22 s): run_outage_demo by the other
#    DemoOutage.* tests, the strategies by tests/plugins.
#  EkfConsistency.MonteCarloNeesInsideTheChiSquareBand (28 s): the EKF by every other tests/filters test.
set(shipnav_slow_tests_init
  XyLandscape.GridPathIsTheLoopTable
  XyLandscape.CeresPathRunsFromTheStartToTheResultDownhill
  XyObjective.DifferenceStepStudy
  XyRefine.StraightCalmVoyageTriggersTheGuard)
set(shipnav_slow_tests_app
  DemoOutage.LandscapeRunGivesTheRefinerPathsResidualsAndTheirPlots
  DemoOutage.SwappingTheStrategyInTheConfigChangesOnlyTheStrategy)
set(shipnav_slow_tests_filters
  EkfConsistency.MonteCarloNeesInsideTheChiSquareBand)

function(shipnav_add_test_executable exe label)
  add_executable(${exe} ${ARGN})
  target_link_libraries(${exe} PRIVATE shipnav_app GTest::gtest_main GTest::gmock shipnav_warnings)
  target_compile_definitions(${exe} PRIVATE SHIPNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            SHIPNAV_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # NOTE: the test sources keep the build type's flags. Compiled at -O0 in the sanitizer build (half its compile
  # time) they made the engine several times slower in the tests (Faults.SixtySecondGnssOutage... 10x): the linker
  # keeps the first copy of each inline function (Eigen's), and the test objects come first on the link line.
  # One label per test: gtest_discover_tests passes its PROPERTIES through a script unquoted, so a list
  # ("init;monte_carlo") would lose all but its first element.
  set(slow "${shipnav_slow_tests_${label}}")
  if(slow)
    list(JOIN slow ":" slow_filter)
    gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${slow_filter}"
                         PROPERTIES TIMEOUT 600 LABELS ${label})
    gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 60 TEST_FILTER "${slow_filter}" PROPERTIES TIMEOUT 600 LABELS slow)
  else()
    gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${label})
  endif()
endfunction()

file(GLOB_RECURSE test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(test_folders "")
foreach(src ${test_srcs})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(folder ${dir} NAME)
  if("${folder}/${name}" IN_LIST shipnav_monte_carlo_tests)
    if(SHIPNAV_MONTE_CARLO_TESTS)
      shipnav_add_test_executable(test_${folder}_${name} monte_carlo ${src})
    endif()
  else()
    list(APPEND test_folders ${folder})
    list(APPEND test_srcs_${folder} ${src})
  endif()
endforeach()
list(REMOVE_DUPLICATES test_folders)
foreach(folder ${test_folders})
  shipnav_add_test_executable(test_${folder} ${folder} ${test_srcs_${folder}})
endforeach()
# The installed package: examples/embed built against `cmake --install` of this build and compared with
# `shipnav run` (scripts/package_test.sh). Release build only: an ASan-instrumented install would need the
# sanitizer runtime in the example as well, and it adds no code path of its own.
if(NOT SHIPNAV_SANITIZE)
  add_test(NAME Package.EmbeddedEngineBuiltAgainstTheInstallEqualsShipnavRun
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/package_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(Package.EmbeddedEngineBuiltAgainstTheInstallEqualsShipnavRun PROPERTIES LABELS package TIMEOUT 600)
endif()
