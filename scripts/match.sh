#!/usr/bin/env bash
# Sets up (packages, configure, build) and plays a headless simulated match: `pbs match "$@"`.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PBS_BUILD_DIR:-$root/build}
"$root/scripts/setup.sh"
exec "$build/bin/pbs" match "$@"
