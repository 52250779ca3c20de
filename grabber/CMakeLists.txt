# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
# The FX6 grabber library (pcl_terrain_grabber) is added here.
