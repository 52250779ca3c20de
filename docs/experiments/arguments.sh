# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# The arguments every experiment script takes, sourced by them:
#   source "$(dirname "${BASH_SOURCE[0]}")/arguments.sh"
# checks `SCRIPT PCL_TERRAIN_TOOL OUTPUT_DIR` and python3, and sets TOOL, OUT and REPO.
if [[ $# -ne 2 ]]; then
  echo "usage: $0 PCL_TERRAIN_TOOL OUTPUT_DIR" >&2
  exit 2
fi
TOOL=$(realpath "$1")
OUT=$(realpath -m "$2")
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
[[ -x $TOOL ]] || { echo "$0: $TOOL is not an executable" >&2; exit 2; }
command -v python3 > /dev/null || { echo "$0: python3 is needed for the tables" >&2; exit 2; }
