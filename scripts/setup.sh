#!/bin/sh
# Installs what a4wgpu needs on a fresh Debian/Ubuntu machine, only what is missing:
#   - Mesa's lavapipe Vulkan driver (mesa-vulkan-drivers) when no Vulkan ICD is found,
#   - with --test also Xvfb (window tests), glslang-tools (glslangValidator), Chromium
#     (the browser tests: the exported page and the Tint gate) and Node.js with the npm package
#     naga-wasm in ./node_modules (what `a4wgpu translate` shows of naga's WGSL),
#   - a .venv with the package (editable): for rendering only what rendering needs (the
#     package's own dependencies), with --test also its test extra (pytest, ruff, dask, …).
# As root it installs system packages itself; otherwise it prints the exact command to run.
set -eu
cd "$(dirname "$0")/.."

want_test=0
[ "${1:-}" = "--test" ] && want_test=1

missing=""
need() { missing="${missing:+$missing }$*"; }
lavapipe=""
for icd in /usr/share/vulkan/icd.d/lvp_icd*.json /etc/vulkan/icd.d/lvp_icd*.json; do
    [ -e "$icd" ] && lavapipe="$icd"
done
[ -n "$lavapipe" ] || need mesa-vulkan-drivers
if [ "$want_test" = 1 ]; then
    command -v Xvfb >/dev/null 2>&1 || need xvfb xauth
    command -v glslangValidator >/dev/null 2>&1 || need glslang-tools
    command -v chromium >/dev/null 2>&1 || need chromium
    command -v node >/dev/null 2>&1 || need nodejs
    command -v npm >/dev/null 2>&1 || need npm
fi
if [ -n "$missing" ]; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "setup: installing $missing"
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing >/dev/null
    else
        echo "setup: missing system packages: $missing" >&2
        echo "setup: run:  sudo apt-get update && sudo apt-get install -y $missing" >&2
        echo "setup: then run this command again." >&2
        exit 1
    fi
fi

PY=${PYTHON:-python3}
# One stamp per set installed; the test set includes the render set.
render_stamp=.venv/.a4wgpu-installed
test_stamp=.venv/.a4wgpu-test-installed
fresh() { [ -f "$1" ] && [ ! pyproject.toml -nt "$1" ]; }
if [ ! -x .venv/bin/python ]; then
    echo "setup: creating .venv"
    "$PY" -m venv .venv
fi
pip_install() { .venv/bin/python -m pip install -q --disable-pip-version-check "$@"; }
if [ "$want_test" = 1 ]; then
    if ! fresh "$test_stamp"; then
        echo "setup: installing a4wgpu and its test dependencies into .venv"
        pip_install -e ".[test]"
        touch "$render_stamp" "$test_stamp"
    fi
elif ! fresh "$render_stamp" && ! fresh "$test_stamp"; then
    echo "setup: installing a4wgpu and what rendering needs into .venv"
    pip_install -e .
    touch "$render_stamp"
fi
# naga-wasm declares node >= 24.12 but runs on the 20 of this machine; its engines warning is
# silenced.
if [ "$want_test" = 1 ] && [ ! -f node_modules/naga-wasm/dist/node.js ]; then
    echo "setup: installing naga-wasm into node_modules"
    npm install --no-save --no-audit --no-fund --loglevel=error naga-wasm@30.1.0 >/dev/null
fi
