"""The solver's SIMD internals (solver/internal/: vector lanes, half-pair loops, pair terms) stay
off its public interface: only the library's own sources and the white-box tests of those loops
include them. A public header that included one would hand every user of the solver GCC vector
types whose layout follows the solver's -march (solver/CMakeLists.txt)."""
import pathlib
import re
import sys

WHITE_BOX_TESTS = {"tests/unit/half_pairs_test.cc", "tests/unit/forces_test.cc",
                   "tests/unit/stress_update_test.cc"}
INCLUDE = re.compile(r'#include\s+"solver/internal/[^"]+"')


def allowed(path: str) -> bool:
    if path.startswith("solver/internal/"):
        return True
    if path.startswith("solver/") and path.endswith(".cc"):
        return True
    return path in WHITE_BOX_TESTS


def main(root: pathlib.Path) -> int:
    offenders, internal_users = [], 0
    for folder in ("solver", "api", "server", "tests"):
        for file in sorted((root / folder).rglob("*")):
            if file.suffix not in (".h", ".cc") or not file.is_file():
                continue
            path = file.relative_to(root).as_posix()
            if INCLUDE.search(file.read_text(encoding="utf-8")):
                internal_users += 1
                if not allowed(path):
                    offenders.append(path)
    for path in offenders:
        print(f"{path} includes a solver/internal/ header: use the public solver headers")
    # The check must see the library's own uses, or it looked in the wrong place.
    if internal_users < 5:
        print(f"found only {internal_users} files including solver/internal/: wrong root?")
        return 1
    return 1 if offenders else 0


if __name__ == "__main__":
    sys.exit(main(pathlib.Path(sys.argv[1])))
