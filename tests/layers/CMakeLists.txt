# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
# The layer order of docs/conventions.md, checked on the source tree, and the check itself shown
# to fail on a fixture tree with upward includes (a stage header including io, io including training).
set(check_layers ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_test(NAME LayerOrder.SourceTreeKeepsIt COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${check_layers})
add_test(NAME LayerOrder.UpwardIncludesFail COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixture -P ${check_layers})
set_tests_properties(LayerOrder.UpwardIncludesFail PROPERTIES
  PASS_REGULAR_EXPRESSION "grid/upward.h: grid \\(layer 0\\) includes io \\(layer 2\\).*io/upward.cpp: io \\(layer 2\\) includes training \\(layer 3\\)")
