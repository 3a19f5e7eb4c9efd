#!/usr/bin/env bash
# The Debian packages symrep's demo and tests need beyond Python, installed in one place so that
# `make test`, `make demo` and `.ci/run` agree:
#   gcc-arm-none-eabi, libnewlib-arm-none-eabi  cross-compile the generated C for a Cortex-M4F
#   qemu-system-arm                             run that build on an emulated Cortex-M4F board
#   clang, libclang-rt-14-dev                   second compiler; ASan/UBSan runtime for the fuzz tests
#   pkg-config                                  the install test links against symrep.pc
# As root, missing packages are installed with apt-get. Otherwise one line says what to install
# and the script exits 1, before any test runs.
set -euo pipefail

# command (or dpkg package, written dpkg:NAME) -> Debian package that provides it
checks=(
    "arm-none-eabi-gcc gcc-arm-none-eabi"
    "dpkg:libnewlib-arm-none-eabi libnewlib-arm-none-eabi"
    "qemu-system-arm qemu-system-arm"
    "clang clang"
    "dpkg:libclang-rt-14-dev libclang-rt-14-dev"
    "pkg-config pkg-config"
)

missing=()
for entry in "${checks[@]}"; do
    probe=${entry%% *}
    package=${entry#* }
    if [[ $probe == dpkg:* ]]; then
        dpkg -s "${probe#dpkg:}" >/dev/null 2>&1 || missing+=("$package")
    else
        command -v "$probe" >/dev/null 2>&1 || missing+=("$package")
    fi
done

[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
    echo "symrep: missing system packages; install them first: sudo apt-get install ${missing[*]}" >&2
    exit 1
fi
echo "symrep: installing system packages: ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
