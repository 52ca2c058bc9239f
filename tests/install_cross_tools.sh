#!/usr/bin/env bash
# Installs what the Windows binaries of the FMUs and their wine test need,
# where this machine allows it: Rust's x86_64-pc-windows-gnu target,
# Debian's mingw-w64 and wine64. Says plainly what it could not install;
# fmu_build then packs Linux binaries only and the wine test is skipped.
set -uo pipefail

if ! rustup target list --installed 2>/dev/null | grep -qx x86_64-pc-windows-gnu; then
    rustup target add x86_64-pc-windows-gnu > /dev/null 2>&1 \
        || echo "install_cross_tools: could not add the Rust target x86_64-pc-windows-gnu"
fi
if ! command -v x86_64-w64-mingw32-gcc > /dev/null || [ ! -x /usr/lib/wine/wine64 ]; then
    if [ "$(id -u)" = 0 ] && command -v apt-get > /dev/null; then
        (apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q gcc-mingw-w64-x86-64 wine64) \
            > /tmp/install_cross_tools.log 2>&1 \
            || echo "install_cross_tools: apt-get could not install mingw-w64 and wine64 (see /tmp/install_cross_tools.log)"
    else
        echo "install_cross_tools: mingw-w64 or wine64 missing and not root with apt-get: Windows binaries skipped"
    fi
fi
exit 0
