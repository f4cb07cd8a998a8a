"""Checks that the object files of the wider kernel paths (solver/kernels/step_kernels_<set>.cpp)
define no external symbol outside their own namespace demdfn::<set>.

Each of those files is compiled with its instruction set's flags. An inline function or a
template instance with external linkage that one of them emits is merged by the linker with
the copies of the other translation units, and the one copy kept may be the AVX-512 one, run
then by code that must work on any x86-64 processor. The kernels avoid that with internal
linkage (solver/kernels/step_loops.hpp); this test finds what slips through.

Usage: kernel_symbols.py SET OBJECT [SET OBJECT ...]
"""
import subprocess
import sys


# Data the compiler emits beside any code with exception tables (a weak pointer to the C++
# personality routine, e.g. in sanitizer builds): not code compiled for the instruction set.
COMPILER_DATA = ("DW.ref.",)


def external_symbols(path):
    out = subprocess.run(["nm", "-C", "--defined-only", path], check=True, capture_output=True,
                         text=True).stdout
    for line in out.splitlines():
        parts = line.split(" ", 2)
        if len(parts) == 3 and parts[1].isupper():  # upper case: global or weak
            if not parts[2].startswith(COMPILER_DATA):
                yield parts[1], parts[2]


def main(argv):
    if len(argv) < 2 or len(argv) % 2:
        print(__doc__)
        return 2
    bad = []
    for set_name, path in zip(argv[0::2], argv[1::2]):
        allowed = f"demdfn::{set_name}::"
        found = list(external_symbols(path))
        if not any(name.startswith(allowed) for _, name in found):
            bad.append(f"{path}: no entry point in {allowed} (not the kernel object?)")
        bad += [f"{path}: {kind} {name}" for kind, name in found if not name.startswith(allowed)]
    for line in bad:
        print(line)
    print("ok" if not bad else f"{len(bad)} symbol(s) outside their path's namespace")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
