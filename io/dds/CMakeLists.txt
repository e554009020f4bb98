# io/dds: the Fast DDS adapter (the only place that includes Fast DDS headers). The IDL in idl/ is compiled by
# fastddsgen at build time into ${CMAKE_CURRENT_BINARY_DIR}/idl_gen/<pkg>/msg/ (ROS 2 type names: -typeros2;
# case-sensitive IDL for ROS-style member names: -cs). Our own sources are globbed; the generated sources get
# relaxed warnings (generated code, not ours).
set(idl_dir ${CMAKE_CURRENT_SOURCE_DIR}/idl)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/idl_gen)

# <idl path relative to idl/> (without .idl); every IDL gives <Name>.cxx and <Name>PubSubTypes.cxx.
set(shipnav_dds_idls
  builtin_interfaces/msg/Time
  std_msgs/msg/Header
  geometry_msgs/msg/Geometry
  sensor_msgs/msg/NavSatFix
  sensor_msgs/msg/Imu
  nav_msgs/msg/Odometry
  shipnav_msgs/msg/Shipnav)
file(GLOB_RECURSE all_idls CONFIGURE_DEPENDS ${idl_dir}/*.idl)

set(gen_srcs)
foreach(rel ${shipnav_dds_idls})
  get_filename_component(rel_dir ${rel} DIRECTORY)
  get_filename_component(name ${rel} NAME)
  set(out ${gen_dir}/${rel_dir})
  # fastddsgen refuses a missing output directory (ECOSYSTEM.md 2f, error 1).
  file(MAKE_DIRECTORY ${out})
  set(outputs ${out}/${name}.h ${out}/${name}.cxx ${out}/${name}PubSubTypes.h ${out}/${name}PubSubTypes.cxx)
  # NOTE: fastddsgen also writes the types of included IDL files next to the output; those copies are never
  # compiled (each type is compiled once, from its own IDL), and headers include each other as "<pkg>/msg/X.h".
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${FASTDDSGEN} -typeros2 -cs -replace -I ${idl_dir} -d ${out} ${idl_dir}/${rel}.idl
    DEPENDS ${idl_dir}/${rel}.idl ${all_idls}
    COMMENT "fastddsgen ${rel}.idl"
    VERBATIM)
  list(APPEND gen_srcs ${out}/${name}.cxx ${out}/${name}PubSubTypes.cxx)
endforeach()
# Generated code: not ours, compiled without the project warnings.
set_source_files_properties(${gen_srcs} PROPERTIES GENERATED TRUE COMPILE_OPTIONS "-w")

file(GLOB_RECURSE dds_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(shipnav_dds STATIC ${dds_srcs} ${gen_srcs})
target_include_directories(shipnav_dds PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                       PRIVATE ${gen_dir})
target_link_libraries(shipnav_dds PUBLIC shipnav::io PRIVATE fastrtps fastcdr shipnav_warnings)
target_link_libraries(shipnav_dds PUBLIC shipnav_sanitizers)
set_target_properties(shipnav_dds PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(shipnav::dds ALIAS shipnav_dds)
