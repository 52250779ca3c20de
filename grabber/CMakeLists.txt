# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause

# The FX6 grabber: frame codec, scan geometry, transports (serial, libusb, replay, simulated),
# recording and the pcl::Grabber. libusb-1.0 is a PRIVATE dependency: no public header needs it.
file(GLOB PCL_TERRAIN_GRABBER_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(pcl_terrain_grabber ${PCL_TERRAIN_GRABBER_SOURCES})
add_library(pcl_terrain::pcl_terrain_grabber ALIAS pcl_terrain_grabber)
target_compile_features(pcl_terrain_grabber PUBLIC cxx_std_17)
target_include_directories(pcl_terrain_grabber PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pcl_terrain_grabber
  PUBLIC pcl_terrain pcl_io Threads::Threads
  PRIVATE yaml-cpp)
if(PCL_TERRAIN_WITH_LIBUSB)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
  target_link_libraries(pcl_terrain_grabber PRIVATE PkgConfig::LIBUSB)
  target_compile_definitions(pcl_terrain_grabber PRIVATE PCL_TERRAIN_HAVE_LIBUSB)
endif()
pcl_terrain_set_warnings(pcl_terrain_grabber)
pcl_terrain_precompile_headers(pcl_terrain_grabber LIBRARY)
pcl_terrain_unity_build(pcl_terrain_grabber LIBRARY)
set_target_properties(pcl_terrain_grabber PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

install(TARGETS pcl_terrain_grabber EXPORT pcl_terrainTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
