"""The Cortex-M4F test-image files of the generated tree (``target/cortex_m4/``): start-up code,
linker script and the test harness, rendered from ``templates/target/cortex_m4/``.

The memory sizes are those of a 168 MHz Cortex-M4F part (STM32F407: 1 MiB flash, 128 KiB SRAM
without the core-coupled RAM), so an image that would not fit such a part fails to link.
"""

from symrep.codegen.backend import banner_context
from symrep.codegen.templates import render

DIRECTORY = "target/cortex_m4"
FLASH_KIB = 1024
RAM_KIB = 128
STACK_KIB = 48          # the closed-loop case keeps two repetitive-controller states on the stack
FAULT_STATUS = 101      # exit status of the image on a HardFault (above any failed-case count)
ORIGIN = "templates/target/cortex_m4 (symrep/codegen/cortex_m4_files.py)"


def target_files():
    """``{relative path: text}`` of the files under ``target/cortex_m4/``."""
    context = {"flash_kib": FLASH_KIB, "ram_kib": RAM_KIB, "stack_kib": STACK_KIB,
               "fault_status": FAULT_STATUS}
    files = {}
    for name in ("startup.c", "link.ld", "symrep_test.h", "test_main.c"):
        files[f"{DIRECTORY}/{name}"] = render(f"target/cortex_m4/{name}.jinja", **context,
                                              **banner_context(name, ORIGIN))
    return files
