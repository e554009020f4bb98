# Example third-party bias strategy, built in-tree as a MODULE library that only uses the C plugin API
# (plugins/shipnav_plugin_api.h). Also two test fixtures for the loader's errors: the same source reporting a
# foreign API version, and a library without the entry points. Added from the top-level CMakeLists when
# SHIPNAV_BUILD_TESTS is on, after tests/, so the loader test can be given the module paths.
add_library(shipnav_plugin_trimmed_mean MODULE trimmed_mean.cpp)
target_include_directories(shipnav_plugin_trimmed_mean PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(shipnav_plugin_trimmed_mean PRIVATE shipnav_warnings shipnav_sanitizers)
set_target_properties(shipnav_plugin_trimmed_mean PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)

add_library(shipnav_plugin_wrong_version MODULE trimmed_mean.cpp)
target_include_directories(shipnav_plugin_wrong_version PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(shipnav_plugin_wrong_version PRIVATE SHIPNAV_EXAMPLE_REPORTED_API_VERSION=99)
target_link_libraries(shipnav_plugin_wrong_version PRIVATE shipnav_warnings shipnav_sanitizers)
set_target_properties(shipnav_plugin_wrong_version PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)

add_library(shipnav_plugin_no_entry MODULE no_entry_point.cpp)
target_link_libraries(shipnav_plugin_no_entry PRIVATE shipnav_warnings shipnav_sanitizers)
set_target_properties(shipnav_plugin_no_entry PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)

# The loader test is tests/plugins/plugin_loader_test.cpp in the executable test_plugins (one per test folder;
# the other files of the folder get the definitions as well and do not use them).
set(_loader_test test_plugins)
if(TARGET ${_loader_test})
  target_compile_definitions(${_loader_test} PRIVATE
    SHIPNAV_EXAMPLE_PLUGIN="$<TARGET_FILE:shipnav_plugin_trimmed_mean>"
    SHIPNAV_WRONG_VERSION_PLUGIN="$<TARGET_FILE:shipnav_plugin_wrong_version>"
    SHIPNAV_NO_ENTRY_PLUGIN="$<TARGET_FILE:shipnav_plugin_no_entry>")
  add_dependencies(${_loader_test} shipnav_plugin_trimmed_mean shipnav_plugin_wrong_version shipnav_plugin_no_entry)
endif()
