// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause

// Preloaded into the tests of a sanitized build (PCL_TERRAIN_SANITIZE, tests/CMakeLists.txt):
// dlclose() that keeps every library mapped. Mesa's OpenGL driver (swrast_dri.so, which VTK's
// off-screen rendering loads) holds blocks in its globals and is unloaded at exit, before
// LeakSanitizer looks: the blocks then seem leaked from an "<unknown module>". Kept mapped, its
// globals are scanned and nothing is reported (google/sanitizers issues 89 and 899).
int
dlclose(void* handle)
{
  (void)handle;
  return 0;
}
