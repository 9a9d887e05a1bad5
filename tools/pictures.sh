#!/usr/bin/env bash
# Regenerates the pictures of README.md and docs/ with the built sinew (headless, EGL).
set -euo pipefail
build=${1:-build/dev}
cd "$(dirname "$0")/.."
exec docs/images/make_images.sh "$build/apps/sinew/sinew"
