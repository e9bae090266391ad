#!/usr/bin/env bash
# Regenerates the rendered-image baselines in Testing/Baseline from the current code. Run it
# after a deliberate change to a scene, look at the new images, and commit them.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${METRICFIELDS_BUILD_DIR:-build}"
cmake --build "$BUILD_DIR" --target TestRenderScenes
scenes=$(sed -n 's/^set(MF_RENDER_SCENES \(.*\))$/\1/p' Testing/Rendering/CMakeLists.txt)
for scene in $scenes; do
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
    "$BUILD_DIR/bin/TestRenderScenes" "$scene" --write "Testing/Baseline/$scene.png"
done
