"""Build the Cortex-M4F test image (``make cortex-m4-test``) and its host twin from a generated
tree, and run the image on qemu-system-arm (mps2-an386, Cortex-M4, semihosting)."""

import shutil
import subprocess
from pathlib import Path

from symrep.errors import SymrepError
from symrep.runtime.native import build_lock

QEMU = "qemu-system-arm"
CROSS = "arm-none-eabi-gcc"
# Debian packages of the tools (the system-package script installs them).
PACKAGES = {QEMU: "qemu-system-arm", CROSS: "gcc-arm-none-eabi libnewlib-arm-none-eabi"}
QEMU_FLAGS = ("-machine", "mps2-an386", "-cpu", "cortex-m4", "-nographic", "-monitor", "none",
              "-serial", "none", "-semihosting-config", "enable=on,target=native")


def require_tools():
    """Raise with the Debian package to install when the cross compiler or the emulator is missing."""
    missing = [tool for tool in (CROSS, QEMU) if shutil.which(tool) is None]
    if missing:
        raise SymrepError("missing " + ", ".join(missing) + ": apt-get install "
                          + " ".join(PACKAGES[t] for t in missing))


def make(generated_dir, target, data_file, build_dir, extra=()):
    """``make -C generated_dir target TEST_DATA=... TEST_BUILD=...``; returns stdout."""
    command = ["make", "-s", "-C", str(generated_dir), target, f"TEST_DATA={Path(data_file).resolve()}",
               f"TEST_BUILD={Path(build_dir).resolve()}", *extra]
    with build_lock(generated_dir):   # the library part lands in generated_dir/build
        result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise SymrepError(f"{' '.join(command)} failed:\n{result.stdout}{result.stderr}")
    return result.stdout


def run_host(generated_dir, data_file, build_dir, timeout=120):
    """Build and run the host twin of the harness; returns its stdout."""
    make(generated_dir, "host-test", data_file, build_dir)
    result = subprocess.run([str(Path(build_dir) / "symrep_test_host")], capture_output=True,
                            text=True, timeout=timeout)
    return result.returncode, result.stdout


def build_image(generated_dir, data_file, build_dir):
    """``make cortex-m4-test``: returns the path of the ELF image."""
    make(generated_dir, "cortex-m4-test", data_file, build_dir)
    return Path(build_dir) / "symrep_test.elf"


def run_qemu(image, timeout=300, extra=()):
    """Run ``image`` on the emulated Cortex-M4; returns (exit status, semihosted stdout)."""
    command = [QEMU, *QEMU_FLAGS, *extra, "-kernel", str(image)]
    try:
        result = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired as error:
        raise SymrepError(f"{' '.join(command)}: no exit within {timeout} s") from error
    return result.returncode, result.stdout + result.stderr
