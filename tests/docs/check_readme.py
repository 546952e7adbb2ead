#!/usr/bin/env python3
"""Checks that every code block of README.md is compiled or run by the test suite.

Each fenced block carries an info string:
  cpp, cmake, python, sh  code: the block must be marked by an HTML comment on the line before it,
                          either <!-- checked by: PATH --> (every non-blank line of the block,
                          stripped, appears in PATH in the same order; PATH is a file the suite
                          compiles or runs, or .ci/run) or <!-- run --> (this script runs each
                          line in the repository, with build/ meaning the build directory, and
                          needs exit code 0);
  console                 a session: each "$ command" line is run (csc3d is the CLI under test)
                          and its output must be the lines that follow, exactly;
  text                    output or a synopsis, not code: not checked.
Exits 1 with one line per problem, naming README's line.
"""

import argparse
import os
import re
import shlex
import subprocess
import sys

CODE = {"cpp", "cmake", "python", "sh"}
KINDS = CODE | {"console", "text"}
FENCE = re.compile(r"^```(\S*)\s*$")
MARK = re.compile(r"^<!--\s*(checked by:\s*(\S+)|run)\s*-->\s*$")


def blocks(lines):
    """Yields (line number of the fence, info string, marker match or None, body lines)."""
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        start, info = i, m.group(1)
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        k = start - 1
        while k >= 0 and not lines[k].strip():
            k -= 1
        mark = MARK.match(lines[k].strip()) if k >= 0 else None
        yield start + 1, info, mark, lines[start + 1 : j]
        i = j + 1


def appears_in_order(body, path):
    """The first line of body (stripped, non-blank) not found in order in path, or None."""
    with open(path, encoding="utf-8") as f:
        have = [l.strip() for l in f.read().splitlines()]
    pos = 0
    for line in body:
        want = line.strip()
        if not want:
            continue
        try:
            pos = have.index(want, pos) + 1
        except ValueError:
            return want
    return None


def run(command, cwd, build_dir):
    """Runs a README command line: build/ is the build directory, python3 the interpreter this
    script runs in (the one the build's Python module is for)."""
    command = re.sub(r"(?<![\w/.-])build/", build_dir.rstrip("/") + "/", command)
    command = re.sub(r"(?<![\w/.-])python3(?![\w.-])", sys.executable, command)
    return subprocess.run(command, shell=True, cwd=cwd, capture_output=True, text=True, timeout=600)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source-dir", required=True)
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--cli", help="the csc3d program; console blocks are skipped without it")
    ap.add_argument("--python-module", choices=("yes", "no"), default="yes",
                    help="no: this build has no Python module; run lines that use it are skipped")
    a = ap.parse_args()

    readme = os.path.join(a.source_dir, "README.md")
    with open(readme, encoding="utf-8") as f:
        lines = f.read().splitlines()
    problems, checked = [], 0
    for line, info, mark, body in blocks(lines):
        where = f"README.md:{line}"
        if info not in KINDS:
            problems.append(f"{where}: block without a known info string ({info or 'none'}; one of {sorted(KINDS)})")
            continue
        if info in CODE:
            if not mark:
                problems.append(f"{where}: {info} block with no <!-- checked by: PATH --> or <!-- run --> before it")
                continue
            if mark.group(2):
                path = os.path.join(a.source_dir, mark.group(2))
                if not os.path.isfile(path):
                    problems.append(f"{where}: checked by {mark.group(2)}, which does not exist")
                    continue
                missing = appears_in_order(body, path)
                if missing is not None:
                    problems.append(f"{where}: line not in {mark.group(2)} (in order): {missing}")
                    continue
            else:
                for cmd in (l.strip() for l in body):
                    if not cmd or cmd.startswith("#"):
                        continue
                    if a.python_module == "no" and "python" in cmd:
                        print(f"{where}: skipped (no Python module in this build): {cmd}")
                        continue
                    r = run(cmd, a.source_dir, a.build_dir)
                    if r.returncode != 0:
                        problems.append(f"{where}: `{cmd}` exited {r.returncode}: {r.stderr.strip()[-300:]}")
            checked += 1
        elif info == "console":
            if not a.cli:
                print(f"{where}: skipped (no command line in this build)")
                continue
            session, cmd, expected = [], None, []
            for l in body + ["$ "]:
                if l.startswith("$ "):
                    if cmd:
                        session.append((cmd, expected))
                    cmd, expected = l[2:].strip(), []
                else:
                    expected.append(l.rstrip())
            for cmd, expected in session:
                argv = shlex.split(cmd)
                if argv[0] == "csc3d":
                    argv[0] = a.cli
                r = subprocess.run(argv, cwd=a.source_dir, capture_output=True, text=True, timeout=600)
                got = [l.rstrip() for l in r.stdout.splitlines()]
                while expected and not expected[-1]:
                    expected.pop()
                if r.returncode != 0 or got != expected:
                    problems.append(f"{where}: `{cmd}` (exit {r.returncode}) printed:\n" + "\n".join(got))
            checked += 1
    for p in problems:
        print(p)
    print(f"README.md: {checked} blocks checked, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
