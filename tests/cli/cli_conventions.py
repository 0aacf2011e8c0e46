#!/usr/bin/python3
"""The command line's conventions, and docs/cli.md against the program.

    cli_conventions.py GRANMOVIE DOCS/CLI.MD

- `granmovie --version` prints "granmovie X.Y.Z";
- `granmovie --help` lists the commands; `granmovie help CMD` prints what
  `granmovie CMD --help` prints, and every option and argument there has a
  description;
- a misspelt command is named, with the list of commands, exit 2; so is
  `granmovie help` of one; no command at all is exit 2;
- a usage error (an unknown option, a missing argument) is one line on
  stderr, "granmovie CMD: ...", exit 2;
- docs/cli.md has a table row for every option `granmovie CMD --help` lists, in
  the section "## CMD", and no row for an option the program does not have.

Every failure is listed (not only the first); exit 1 if there is any.
"""
import re
import subprocess
import sys

WIDTH = 30  # CLI11's column for descriptions


def run(*args):
    p = subprocess.run(list(args), capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout, p.stderr


def commands_of(main_help):
    names, inside = [], False
    for line in main_help.splitlines():
        if line.strip() == "Subcommands:":
            inside = True
        elif inside and line.startswith("  ") and line[2] != " ":
            names.append(line.split()[0])
        elif inside and line.strip() == "":
            if names:
                break
    return names


def entries_of(help_text):
    """(names, description) of each option and positional that CLI11's help lists."""
    lines = help_text.splitlines()
    out, section = [], None
    for k, line in enumerate(lines):
        if line in ("Options:", "Positionals:"):
            section = line
            continue
        if not line.strip():
            continue
        if section and line.startswith("  ") and line[2] != " ":
            names = line.split()[0].split(",")
            if len(line) > WIDTH and line[WIDTH - 1] == " ":
                description = line[WIDTH:].strip()
            else:  # the names filled the column: the description is on the next line
                following = lines[k + 1] if k + 1 < len(lines) else ""
                description = following.strip() if following.startswith(" " * WIDTH) else ""
            out.append((names, description, section))
        elif not line.startswith(" "):
            section = None
    return out


def documented(docs, command):
    """The options named in the first column of the tables of section '## command'."""
    match = re.search(rf"^## {re.escape(command)}\s*$(.*?)(?=^## |\Z)", docs, re.M | re.S)
    if not match:
        return None
    names = set()
    for line in match.group(1).splitlines():
        if line.startswith("|") and not re.match(r"^\|\s*-+", line):
            first = re.split(r"(?<!\\)\|", line)[1]  # cells end at pipes that are not escaped
            for code in re.findall(r"`([^`]*)`", first):
                names.update(re.findall(r"(?<![\w-])(--?[A-Za-z][\w-]*)", code))
    return names


def main():
    granmovie, docs_path = sys.argv[1], sys.argv[2]
    docs = open(docs_path, encoding="utf-8").read()
    failures = []

    code, out, err = run(granmovie, "--version")
    if code != 0 or not re.fullmatch(r"granmovie \d+\.\d+\.\d+\n", out):
        failures.append(f"--version: exit {code}, printed {out!r}")

    code, main_help, _ = run(granmovie, "--help")
    commands = commands_of(main_help)
    if code != 0 or "run" not in commands or "help" not in commands:
        failures.append(f"--help: exit {code}, commands {commands}")
    listed = ", ".join(commands)

    for args in (["frobnicate"], ["frobnicate", "--help"], ["help", "frobnicate"]):
        code, out, err = run(granmovie, *args)
        want = f'granmovie: unknown command "frobnicate" (commands: {listed})\n'
        if code != 2 or err != want:
            failures.append(f"granmovie {' '.join(args)}: exit {code}, said {err!r}, expected {want!r}")
    code, out, err = run(granmovie)
    if code != 2 or not err.startswith("granmovie: no command given") or err.count("\n") != 1:
        failures.append(f"granmovie alone: exit {code}, said {err!r}")

    for command in commands:
        code, text, err = run(granmovie, command, "--help")
        if code != 0:
            failures.append(f"{command} --help: exit {code}")
            continue
        code, via_help, _ = run(granmovie, "help", command)
        if code != 0 or via_help != text:
            failures.append(f"granmovie help {command}: exit {code}, and not the text of {command} --help")
        entries = entries_of(text)
        if not entries:
            failures.append(f"{command} --help: no options found in {text!r}")
        for names, description, _ in entries:
            if not description:
                failures.append(f"{command} --help: {','.join(names)} has no description")

        code, out, err = run(granmovie, command, "--no-such-option")
        if code != 2 or not err.startswith(f"granmovie {command}: ") or err.count("\n") != 1:
            failures.append(f"{command} --no-such-option: exit {code}, said {err!r}")

        in_docs = documented(docs, command)
        if in_docs is None:
            failures.append(f"{docs_path}: no section '## {command}'")
            continue
        if not re.search(rf"^\| \[`{re.escape(command)}`\]\(#{re.escape(command)}\)", docs, re.M):
            failures.append(f"{docs_path}: the table of subcommands has no row for {command}")
        options = {n for names, _, section in entries if section == "Options:" for n in names} - {"-h", "--help"}
        missing = sorted(options - in_docs)
        if missing:
            failures.append(f"{docs_path} '## {command}': not documented: {', '.join(missing)} "
                            f"(granmovie {command} --help lists them)")
        stale = sorted(in_docs - options)
        if stale:
            failures.append(f"{docs_path} '## {command}': documented but not options of granmovie {command}: "
                            f"{', '.join(stale)}")

    for f in failures:
        print(f"FAIL: {f}")
    if failures:
        sys.exit(1)
    print(f"cli conventions ok: {len(commands)} commands, every option documented in {docs_path}")


if __name__ == "__main__":
    main()
