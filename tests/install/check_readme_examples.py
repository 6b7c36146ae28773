#!/usr/bin/env python3
"""The README's library examples are the files the install test builds and
runs (examples/), character for character, so the README cannot drift from
code that works.

Usage: check_readme_examples.py SOURCE_DIR
"""
import re
import sys

EXAMPLES = {"cpp": "examples/smooth_cube.cpp", "python": "examples/smooth_and_render.py"}


def main():
    source = sys.argv[1]
    readme = open(f"{source}/README.md").read()
    section = readme.split("## Use it as a library", 1)
    if len(section) != 2:
        sys.exit("README.md has no '## Use it as a library' section")
    body = re.split(r"^## ", section[1], maxsplit=1, flags=re.M)[0]
    failed = False
    for lang, path in EXAMPLES.items():
        blocks = re.findall(rf"^```{lang}\n(.*?)^```$", body, re.S | re.M)
        code = open(f"{source}/{path}").read()
        if code not in blocks:
            print(f"README.md 'Use it as a library': no ```{lang} block equal to {path}")
            failed = True
        else:
            print(f"{path}: the README shows it as it is")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
