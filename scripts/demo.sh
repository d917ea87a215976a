#!/usr/bin/env bash
# Installs what is missing, builds, and runs sphereguard on its built-in demo robot
# (meshes/demo_dual_arm): inspect, fit, export, validate, report. Results go to output/demo/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"

sg=$root/build/sphereguard
urdf=$root/meshes/demo_dual_arm/demo_dual_arm.urdf
config=$root/configs/demo.yaml
out=$root/output/demo
mkdir -p "$out"

echo
echo "== 1. inspect the demo robot"
"$sg" inspect "$urdf" --config "$config"
