#!/usr/bin/env python3
"""The CLI is a user of the library (issue 19): its sources include only the
public headers (smoothrt/...), their own (cli/...) and host/util's generic
helpers, whose headers in turn include only each other and the public ones;
and the program links libsmoothrt.a rather than the internal objects.

Usage: check_cli_public_api.py SOURCE_DIR BUILD_DIR
"""
import pathlib
import re
import sys

ALLOWED_FROM_CLI = ("smoothrt/", "cli/", "util/")
ALLOWED_FROM_UTIL = ("smoothrt/", "util/")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def quoted_includes(path):
    return INCLUDE.findall(path.read_text())


def main():
    source, build = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    host = source / "host"
    problems = []
    seen_util = set()
    pending = []
    cli_files = sorted((host / "cli").glob("*.[ch]*"))
    if not cli_files:
        problems.append("no sources found in host/cli")
    for path in cli_files:
        for inc in quoted_includes(path):
            if not inc.startswith(ALLOWED_FROM_CLI):
                problems.append(f"{path.relative_to(source)} includes \"{inc}\", an internal header")
            elif inc.startswith("util/"):
                pending.append(inc)
    # The util headers the CLI reaches, and everything they include.
    while pending:
        inc = pending.pop()
        if inc in seen_util:
            continue
        seen_util.add(inc)
        header = host / inc
        if not header.exists():
            problems.append(f"{inc}: no such header under host/")
            continue
        for sub in quoted_includes(header):
            if not sub.startswith(ALLOWED_FROM_UTIL):
                problems.append(f"host/{inc} (included by the CLI) includes \"{sub}\"")
            elif sub.startswith("util/"):
                pending.append(sub)

    link = build / "CMakeFiles" / "smoothrt.dir" / "link.txt"
    if link.exists():
        line = link.read_text()
        if "libsmoothrt.a" not in line:
            problems.append(f"{link}: the program does not link libsmoothrt.a")
        internal = sorted(set(re.findall(r"smoothrt_(?:core|api|vulkan|volk)\.dir", line)))
        if internal:
            problems.append(f"{link}: the program links internal objects: {', '.join(internal)}")
    else:
        print(f"note: {link} not found (not a Makefile build); link line not checked")

    for p in problems:
        print("FAIL:", p)
    if problems:
        return 1
    print(f"ok: {len(cli_files)} CLI files, {len(seen_util)} util headers, public API only")
    return 0


if __name__ == "__main__":
    sys.exit(main())
