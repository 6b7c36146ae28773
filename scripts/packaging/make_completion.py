#!/usr/bin/env python3
"""Writes the bash completion of smoothrt from its own --help output.

Usage: make_completion.py SMOOTHRT OUT

Each subcommand's options come from `smoothrt SUB --help`, and an option whose
help shows its choices (`TEXT:{a,b,c}`) completes to them, so the completion
follows the CLI without being written twice.
"""
import re
import subprocess
import sys


def help_text(binary, *args):
    # argv[0] "smoothrt", so the usage lines do not name the build folder.
    return subprocess.run(["smoothrt", *args, "--help"], executable=binary, check=True,
                          capture_output=True, text=True).stdout


def subcommands(binary):
    text = help_text(binary)
    section = text.split("Subcommands:", 1)[1]
    return re.findall(r"^  ([a-z][a-z-]*)\s", section, re.M)


def options(binary, sub):
    names, choices = [], {}
    for line in help_text(binary, sub).splitlines():
        m = re.match(r"^  ((?:-\w,)?--[\w-]+)(?: (\S+))?", line)
        if not m:
            continue
        flags = m.group(1).split(",")
        names.extend(flags)
        values = re.search(r":\{([^}]*)\}", m.group(2) or "")
        if values:
            for flag in flags:
                choices[flag] = values.group(1).split(",")
    return names, choices


def main():
    binary, out = sys.argv[1], sys.argv[2]
    subs = subcommands(binary)
    lines = [
        "# bash completion for smoothrt (generated from its --help by",
        "# scripts/packaging/make_completion.py)",
        "_smoothrt() {",
        "  local cur prev sub i",
        '  cur="${COMP_WORDS[COMP_CWORD]}"',
        '  prev="${COMP_WORDS[COMP_CWORD-1]}"',
        "  sub=",
        "  for ((i = 1; i < COMP_CWORD; i++)); do",
        '    case "${COMP_WORDS[i]}" in -*) ;; *) sub="${COMP_WORDS[i]}"; break ;; esac',
        "  done",
        '  if [ -z "$sub" ]; then',
        f'    COMPREPLY=($(compgen -W "{" ".join(subs)} --help --version" -- "$cur"))',
        "    return",
        "  fi",
        '  case "$sub" in',
    ]
    for sub in subs:
        names, choices = options(binary, sub)
        lines.append(f"    {sub})")
        if choices:
            lines.append('      case "$prev" in')
            for flag, values in choices.items():
                lines.append(
                    f'        {flag}) COMPREPLY=($(compgen -W "{" ".join(values)}" -- "$cur")); return ;;')
            lines.append("      esac")
        lines.append('      if [[ "$cur" == -* ]]; then')
        lines.append(f'        COMPREPLY=($(compgen -W "{" ".join(names)}" -- "$cur"))')
        lines.append("      else")
        lines.append('        COMPREPLY=($(compgen -f -- "$cur"))')
        lines.append("      fi")
        lines.append("      ;;")
    lines += ["  esac", "}", "complete -o filenames -F _smoothrt smoothrt", ""]
    with open(out, "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main()
