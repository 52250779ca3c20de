# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_pipeline SOURCES test_pipeline_config.cpp test_lidar_grid_pipeline.cpp test_sample_frame.cpp
                     test_terrain_classifier.cpp test_spatio_temporal_pipeline.cpp test_mapping_session.cpp
                     test_localization_run.cpp test_frame_objects.cpp)
