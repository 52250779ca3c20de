# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_localization SOURCES test_odometry_motion_model.cpp test_particle_weighting.cpp
                     test_resampling.cpp test_monte_carlo_localization.cpp test_localization_observation.cpp
                     test_localization_on_simulated_drive.cpp test_terrain_segments.cpp)
