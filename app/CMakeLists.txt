file(GLOB app_lib_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM app_lib_srcs ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(shipnav_app STATIC ${app_lib_srcs})
target_include_directories(shipnav_app PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(shipnav_app PUBLIC shipnav::plugins shipnav::io CLI11::CLI11 spdlog::spdlog fmt::fmt
                                  PRIVATE shipnav_warnings)
add_library(shipnav::app ALIAS shipnav_app)

add_executable(shipnav main.cpp)
target_link_libraries(shipnav PRIVATE shipnav_app shipnav_warnings)

# The DDS sink and `shipnav echo` exist only when the io/dds target is built (SHIPNAV_WITH_DDS).
if(TARGET shipnav_dds)
  target_link_libraries(shipnav_app PUBLIC shipnav_dds)
  target_compile_definitions(shipnav_app PUBLIC SHIPNAV_HAVE_DDS=1)
endif()
