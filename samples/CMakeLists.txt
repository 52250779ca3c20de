# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
# Example programs, built as an outside project against an installed pcl_terrain:
#   cmake -S samples -B build-samples -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build build-samples
cmake_minimum_required(VERSION 3.16)
project(pcl_terrain_samples LANGUAGES C CXX)

find_package(pcl_terrain REQUIRED)

add_executable(synthetic_frame synthetic_frame.cpp)
target_link_libraries(synthetic_frame PRIVATE pcl_terrain::pcl_terrain)

add_executable(train_and_classify train_and_classify.cpp)
target_link_libraries(train_and_classify PRIVATE pcl_terrain::pcl_terrain)
