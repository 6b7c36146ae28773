#!/usr/bin/env python3
"""The CLI is a user of the library (issue 19), checked three ways:

- its sources include only the public headers (smoothrt/...), their own
  (cli/...) and host/util's generic helpers, whose headers in turn include
  only each other and the public ones;
- every smoothrt symbol its objects use is the public API (a dynamic symbol
  of libsmoothrt.so) or one of those util helpers (defined by a util object),
  so that no internal function is reached by a declaration of its own;
- the program links libsmoothrt.a rather than the internal objects.

Usage: check_cli_public_api.py SOURCE_DIR BUILD_DIR
"""
import os
import pathlib
import re
import subprocess
import sys

ALLOWED_FROM_CLI = ("smoothrt/", "cli/", "util/")
ALLOWED_FROM_UTIL = ("smoothrt/", "util/")
# Quoted includes, and angle-bracket ones that name a folder of host/.
INCLUDE = re.compile(r'^\s*#\s*include\s*(?:"([^"]+)"|<([^>]+)>)', re.M)
INTERNAL_OBJECTS = re.compile(r"smoothrt_(?:core|api|vulkan|volk|thirdparty)\.dir")


def project_includes(path, host):
    """The includes of `path` that resolve under host/ or include/, normalised."""
    out = []
    for quoted, angled in INCLUDE.findall(path.read_text()):
        name = os.path.normpath(quoted or angled)
        first = name.split("/")[0]
        if quoted or (host / first).is_dir() or first == "smoothrt":
            out.append(name.replace(os.sep, "/"))
    return out


def symbols(args, files):
    if not files:
        return set()
    result = subprocess.run(["nm", *args, *map(str, files)], capture_output=True, text=True,
                            check=True)
    names = set()
    for line in result.stdout.splitlines():
        fields = line.split()
        if len(fields) >= 2 and not line.endswith(":"):
            names.add(fields[-1])
    return names


def demangle(names):
    if not names:
        return []
    out = subprocess.run(["c++filt"], input="\n".join(names), capture_output=True, text=True)
    return out.stdout.splitlines()


def cli_objects_of(build, line, sources):
    """The objects the program links (per file, or unity batches of several), and the
    sources none of them was compiled from. The link line, not the folder, says which:
    CMake leaves the objects of an earlier configuration behind."""
    objects, covered = [], set()
    wanted = {p.resolve() for p in sources}
    for name in re.findall(r"CMakeFiles/smoothrt\.dir/\S+\.o\b", line or ""):
        obj = build / name
        if not obj.exists():
            continue
        if obj.parent.name == "Unity":
            batch = obj.with_suffix("")  # unity_N_cxx.cxx
            text = batch.read_text() if batch.exists() else ""
            compiled = {pathlib.Path(n).resolve()
                        for n in re.findall(r'^#include "([^"]+)"', text, re.M)}
        else:  # CMakeFiles/smoothrt.dir/host/cli/x.cpp.o, from <source>/host/cli/x.cpp
            rel = obj.relative_to(build / "CMakeFiles" / "smoothrt.dir").with_suffix("")
            compiled = {p for p in wanted if p.parts[-len(rel.parts):] == rel.parts}
        if compiled & wanted:
            objects.append(obj)
            covered |= compiled & wanted
    missing = [p for p in sources if p.resolve() not in covered]
    return objects, missing


def link_line(build):
    link = build / "CMakeFiles" / "smoothrt.dir" / "link.txt"
    if link.exists():
        return link.read_text()
    ninja = build / "build.ninja"
    if ninja.exists():
        text = ninja.read_text()
        match = re.search(r"^build smoothrt: .*$(?:\n  .*)*", text, re.M)
        if match:
            return match.group(0)
    return None


def main():
    source, build = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    host = source / "host"
    problems = []

    # 1. Includes.
    cli_files = sorted((host / "cli").glob("*.[ch]*"))
    if not cli_files:
        problems.append("no sources found in host/cli")
    pending, seen_util = [], set()
    for path in cli_files:
        for inc in project_includes(path, host):
            if not inc.startswith(ALLOWED_FROM_CLI):
                problems.append(f"{path.relative_to(source)} includes {inc}, an internal header")
            elif inc.startswith("util/"):
                pending.append(inc)
    while pending:
        inc = pending.pop()
        if inc in seen_util:
            continue
        seen_util.add(inc)
        header = host / inc
        if not header.exists():
            problems.append(f"{inc}: no such header under host/")
            continue
        for sub in project_includes(header, host):
            if not sub.startswith(ALLOWED_FROM_UTIL):
                problems.append(f"host/{inc} (included by the CLI) includes {sub}")
            elif sub.startswith("util/"):
                pending.append(sub)

    # 2. Symbols: what the CLI's objects use of smoothrt's.
    # The objects of today's sources (a moved file's old object may linger):
    # one per file, or, in a unity build, the batches that include them.
    line = link_line(build)
    cli_objects, missing = cli_objects_of(build, line,
                                          [p for p in cli_files if p.suffix == ".cpp"])
    if missing:
        problems.append(f"not linked from an object: {', '.join(map(str, missing))}")
    util_objects = sorted((build / "CMakeFiles" / "smoothrt_core.dir" / "host" / "util").glob("*.o"))
    library = next(iter(sorted(build.glob("libsmoothrt.so.*.*"))), None)
    if not cli_objects or not util_objects or library is None:
        problems.append(f"objects or libsmoothrt.so not found under {build}")
    else:
        used = {s for s in symbols(["-u"], cli_objects) if "8smoothrt" in s}
        own = symbols(["--defined-only"], cli_objects)
        public = symbols(["-D", "--defined-only"], [library])
        util = symbols(["--defined-only"], util_objects)
        internal = sorted(s for s in used - own - public - util if "N8smoothrt3cli" not in s)
        for name in demangle(internal):
            problems.append(f"the CLI uses {name}, neither public API nor a util helper")
        print(f"{len(used)} smoothrt symbols used by the CLI's objects: "
              f"{len(used & public)} public, {len(used & util - public)} util helpers")

    # 3. The link line.
    if line is None:
        problems.append("the program's link line was not found (neither Makefiles nor Ninja)")
    else:
        if "libsmoothrt.a" not in line:
            problems.append("the program does not link libsmoothrt.a")
        internal = sorted(set(INTERNAL_OBJECTS.findall(line)))
        if internal:
            problems.append(f"the program links internal objects: {', '.join(internal)}")

    for p in problems:
        print("FAIL:", p)
    if problems:
        return 1
    print(f"ok: {len(cli_files)} CLI files, {len(seen_util)} util headers, public API only")
    return 0


if __name__ == "__main__":
    sys.exit(main())
