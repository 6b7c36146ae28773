#!/usr/bin/env python3
"""Writes a help2man include file with every subcommand's --help.

Usage: make_man_commands.py SMOOTHRT OUT

help2man makes the page from `smoothrt --help`, which lists the subcommands
only; this adds a COMMANDS section with each one's options, so the man page
says what `smoothrt render --help` says.
"""
import sys

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from make_completion import help_text, subcommands  # noqa: E402


def roff_escape(text):
    out = text.replace("\\", "\\\\").replace("-", "\\-")
    return "\n".join(("\\&" + line) if line.startswith((".", "'")) else line
                     for line in out.splitlines())


def main():
    binary, out = sys.argv[1], sys.argv[2]
    parts = ["[COMMANDS]"]
    for sub in subcommands(binary):
        parts += [f".SS {sub}", ".nf", roff_escape(help_text(binary, sub)), ".fi"]
    parts += ["[SEE ALSO]", "The README and SPEC of the smoothrt source tree.", ""]
    with open(out, "w") as f:
        f.write("\n".join(parts))


if __name__ == "__main__":
    main()
