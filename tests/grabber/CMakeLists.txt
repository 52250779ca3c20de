# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
if(TARGET pcl_terrain_grabber)
  pcl_terrain_add_test(test_grabber
    SOURCES test_fx6_codec.cpp test_fx6_robustness.cpp test_fx6_scan_geometry.cpp
            test_fx6_transports.cpp test_fx6_grabber.cpp test_live_session.cpp
    LIBS pcl_terrain_grabber pcl_io
    LABELS grabber)
endif()
