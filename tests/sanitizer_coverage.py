# SPDX-License-Identifier: MIT
"""The sanitizer suite compiles every library header and every scenario-reader header.

scripts/test.sh builds only the sanitizer suite under ASan+UBSan (tests/CMakeLists.txt,
aug_sanitizer_suite). This test follows the #include "..." lines of the suite's sources, as the
compiler would (the including file's folder, then include/, then apps/), and fails naming each
header under include/aug/ or of the reader (apps/scenario/, apps/scenario_*.hpp,
apps/toml_section.hpp, apps/uncertainty.hpp) that none of them reaches.

usage: sanitizer_coverage.py <project root> <source>[,<source>...]
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)
# An umbrella of other headers; the package test compiles it (package_install_and_consume).
EXEMPT = {"include/aug/aug.hpp"}


def resolve(name, including, root):
    for base in (os.path.dirname(including), os.path.join(root, "include"),
                 os.path.join(root, "apps")):
        path = os.path.normpath(os.path.join(base, name))
        if os.path.isfile(path):
            return path
    return None


def reached(sources, root):
    seen, todo = set(), list(sources)
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for name in INCLUDE.findall(text):
            found = resolve(name, path, root)
            if found:
                todo.append(found)
    return {os.path.relpath(p, root) for p in seen}


def required(root):
    out = set()
    for folder, _, files in os.walk(os.path.join(root, "include", "aug")):
        out |= {os.path.relpath(os.path.join(folder, f), root) for f in files if f.endswith(".hpp")}
    apps = os.path.join(root, "apps")
    out |= {"apps/scenario/" + f for f in os.listdir(os.path.join(apps, "scenario"))
            if f.endswith(".hpp")}
    out |= {"apps/" + f for f in os.listdir(apps)
            if f.startswith("scenario_") and f.endswith(".hpp")}
    out |= {"apps/toml_section.hpp", "apps/uncertainty.hpp"}
    return out - EXEMPT


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    root = os.path.abspath(sys.argv[1])
    sources = [s for s in sys.argv[2].split(",") if s]
    missing = [s for s in sources if not os.path.isfile(s)]
    if missing:
        sys.exit("sanitizer_coverage: no such source: " + ", ".join(missing))
    uncovered = sorted(required(root) - reached(sources, root))
    if uncovered:
        print("not compiled by the sanitizer suite (add a test of it to a SANITIZE executable in "
              "tests/): " + ", ".join(uncovered))
        sys.exit(1)
    print(f"sanitizer suite: {len(sources)} sources reach all {len(required(root))} headers")


if __name__ == "__main__":
    main()
