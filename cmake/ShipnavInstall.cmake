# The installed CMake package: `find_package(shipnav)` gives shipnav::app (the Engine and everything below it)
# and the folder libraries shipnav::nav / filters / init / plugins / io (/ dds), with the headers under
# include/ as "<folder>/<file>.hpp", and the `shipnav` executable in bin/. Static libraries: the package's
# config finds the same Debian packages the build used (cmake/shipnavConfig.cmake.in).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(shipnav_install_targets shipnav_nav shipnav_filters shipnav_init shipnav_plugins shipnav_io shipnav_app
                            shipnav_warnings shipnav_sanitizers)
if(TARGET shipnav_dds)
  list(APPEND shipnav_install_targets shipnav_dds)
endif()
foreach(t ${shipnav_install_targets})
  string(REPLACE "shipnav_" "" export_name ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${export_name})
  get_target_property(type ${t} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${t} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  else()
    target_include_directories(${t} PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  endif()
endforeach()
# The warnings are the project's own (PRIVATE); exported only because a static library lists its private link
# items in the export. They do not reach a consumer's compile lines.

install(TARGETS ${shipnav_install_targets} EXPORT shipnavTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS shipnav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir nav filters init plugins io app)
  # io/dds/messages.hpp and participant.hpp include the generated IDL types and Fast DDS: internal to shipnav_dds.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h"
          PATTERN "messages.hpp" EXCLUDE PATTERN "participant.hpp" EXCLUDE PATTERN "idl" EXCLUDE)
endforeach()
install(EXPORT shipnavTargets NAMESPACE shipnav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shipnav)

if(TARGET shipnav_dds)
  set(SHIPNAV_PACKAGE_WITH_DDS ON)
else()
  set(SHIPNAV_PACKAGE_WITH_DDS OFF)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/shipnavConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/shipnavConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shipnav)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/shipnavConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/shipnavConfig.cmake ${PROJECT_BINARY_DIR}/shipnavConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/shipnav)
