"""Long fuzz run of the generated C tree (the test suite's tests/test_generated_fuzz.py runs 4
iterations): every manifest function under ASan + UBSan with gcc and clang.

    PYTHONPATH=$PWD python bench/fuzz_generated.py --iterations 2000 [--seed 3] [--compiler gcc]

Prints the calls per status for each function and the total; exits 1 on any violation.
"""

import argparse
import sys
import tempfile
import time

from symrep.codegen import fuzz_driver
from symrep.runtime.native import GENERATED
from symrep.codegen.status import STATUSES


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iterations", type=int, default=1000, help="iterations per function (>= 1)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--compiler", action="append", choices=["gcc", "clang"],
                        help="repeatable; default both")
    args = parser.parse_args(argv)
    if args.iterations < 1:
        parser.error("--iterations must be >= 1")
    failed = False
    for compiler in args.compiler or ["gcc", "clang"]:
        with tempfile.TemporaryDirectory() as tmp:
            binary = fuzz_driver.build(GENERATED, compiler, tmp)
            start = time.perf_counter()
            code, counts, out, err = fuzz_driver.run(binary, args.iterations, args.seed, timeout=None)
            elapsed = time.perf_counter() - start
        print(f"== {compiler}: {sum(map(sum, counts.values()))} calls in {elapsed:.1f} s, exit {code}")
        print("  " + " ".join(s.name.replace("SYMREP_", "") for s in STATUSES))
        for name, calls in sorted(counts.items()):
            print(f"  {name}: {calls}")
        for line in out.splitlines():
            if line.startswith("FAIL"):
                print("  " + line)
        if code != 0 or "runtime error" in err or "AddressSanitizer" in err:
            print(err[-4000:], file=sys.stderr)
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
