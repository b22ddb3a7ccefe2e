#!/bin/sh
# Runs brdf-studio's GUI tests under a virtual X server (Xvfb, Mesa's
# llvmpipe for OpenGL). Where none can be started the tests are skipped
# with the reason (exit 77, which ctest reports as skipped, never passed).
test="$1"
if [ -n "$DISPLAY" ] && [ -z "$BRDF_STUDIO_FORCE_XVFB" ]; then
  exec "$test"
fi
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "brdf-studio GUI tests skipped: no display and no xvfb-run (install xvfb and xauth)"
  exit 77
fi
if ! xvfb-run -a -s "-screen 0 1600x1000x24" true >/dev/null 2>&1; then
  echo "brdf-studio GUI tests skipped: xvfb-run cannot start an X server here"
  exit 77
fi
exec xvfb-run -a -s "-screen 0 1600x1000x24" "$test"
