#!/usr/bin/env python3
"""Lists the test names the docs cite that the tree does not define.

  scripts/doc-test-names.py [BUILD_DIR]      (run from the repository's root; exit 1 on a miss)

Checks README.md and docs/*.md for
  - `Suite.Name` (GoogleTest TEST/TEST_F/TEST_P/TYPED_TEST, with INSTANTIATE_TEST_SUITE_P
    prefixes; Python unittest classes and their test methods), `Suite.Name...` and
    `Suite.Name*` as a prefix of a defined name, `Suite.*` as a defined suite;
  - ctest names `vg_..._test`, against `ctest --test-dir BUILD_DIR -N` (default build/).
Bold headings such as **Keys.** and words that are not CamelCase test names are skipped.
"""
import pathlib
import re
import subprocess
import sys

GTEST = re.compile(r"\b(?:TEST|TEST_F|TEST_P|TYPED_TEST|TYPED_TEST_P)\s*\(\s*(\w+)\s*,\s*(\w+)\s*\)")
INSTANTIATE = re.compile(r"INSTANTIATE_TEST_SUITE_P\s*\(\s*(\w+)\s*,\s*(\w+)")
CITED = re.compile(r"(?<![\w./-])([A-Z]\w*(?:/\w+)?)\.(\w+|\*)(?:\.\.\.|\*)?(?![\w(])")
CTEST = re.compile(r"\bvg_\w+_test\b")
# Executables the tests start that are not tests themselves.
NOT_TESTS = {"vg_dds_test_peer"}


def defined_tests(root):
    files = subprocess.run(["git", "-C", str(root), "ls-files", "*.cpp", "*.py"],
                           capture_output=True, text=True, check=True).stdout.split()
    tests, prefixes = set(), {}
    for name in files:
        text = (root / name).read_text(errors="replace")
        tests.update(GTEST.findall(text))
        for prefix, suite in INSTANTIATE.findall(text):
            prefixes.setdefault(suite, set()).add(prefix)
        if name.endswith(".py"):
            suite = None
            for line in text.splitlines():
                m = re.match(r"class\s+(\w+)\s*\(", line)
                if m:
                    suite = m.group(1)
                m = re.match(r"\s+def\s+(test\w*)\s*\(", line)
                if m and suite:
                    tests.add((suite, m.group(1)))
    for suite, name in list(tests):
        for prefix in prefixes.get(suite, ()):
            tests.add((prefix + "/" + suite, name))
    return tests


def ctest_names(build):
    out = subprocess.run(["ctest", "--test-dir", str(build), "-N"], capture_output=True,
                         text=True).stdout
    return set(re.findall(r"Test\s+#\d+:\s+(\S+)", out))


def main():
    root = pathlib.Path(".").resolve()
    build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build")
    tests = defined_tests(root)
    suites = {s for s, _ in tests}
    ctests = ctest_names(build)
    misses = 0
    for doc in [root / "README.md"] + sorted((root / "docs").glob("*.md")):
        for number, line in enumerate(doc.read_text().splitlines(), 1):
            where = f"{doc.relative_to(root)}:{number}"
            for suite, name in CITED.findall(line):
                if name == "*":
                    if suite not in suites and f"**{suite}.**" not in line:
                        print(f"{where}: no test suite {suite}")
                        misses += 1
                    continue
                if suite not in suites and not re.search(r"[a-z][A-Z]", name):
                    continue  # not a test name: a file name, a sentence's end
                if not any(s == suite and n.startswith(name) for s, n in tests):
                    print(f"{where}: no test {suite}.{name}")
                    misses += 1
            if not ctests:
                continue
            for name in CTEST.findall(line):
                if name not in ctests and name not in NOT_TESTS:
                    print(f"{where}: no ctest {name} in {build}")
                    misses += 1
    print(f"{misses} cited test names not found")
    return 1 if misses else 0


if __name__ == "__main__":
    sys.exit(main())
