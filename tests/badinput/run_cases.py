#!/usr/bin/env python3
"""run_cases.py NP LMP CASES [MPIEXEC ARGS...]

The bad-input suite: every case of the table CASES runs `LMP -in INPUT -var NAME VALUE ...` in
tests/cli (on NP ranks: NP 1 runs LMP directly, otherwise through the MPIEXEC command line) and
must stop with a LAMMPS error - exit code 1, no crash, abort or hang (60 s) - whose message
matches the case's regular expression (after "ERROR: " or "ERROR on proc N: ").

A table line is   INPUT | NAME=VALUE ; NAME=VALUE ... | REGEX   ('#' starts a comment line).
A VALUE may ask for files, written first; their names take the places of:
  @edit{FILE:N:TEXT}   FILE with its line N replaced by TEXT,
  @file{TEXT}          a file holding TEXT (\\n for new lines).
Cases run several at a time (they mostly wait for MPI start-up and shutdown); the output lists
every case that failed, with its command and last lines."""
import concurrent.futures
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
CLI = os.path.join(os.path.dirname(HERE), "cli")


def parse(path):
    cases = []
    for lineno, line in enumerate(open(path), 1):
        line = line.rstrip("\n")
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        parts = line.split(" | ", 2)
        if len(parts) != 3:
            sys.exit(f"{path}:{lineno}: expected 'INPUT | NAME=VALUE ; ... | REGEX'")
        inp, assigns, regex = (p.strip() for p in parts)
        variables = []
        for a in assigns.split(" ; "):
            a = a.strip()
            if not a:
                continue
            if "=" not in a:
                sys.exit(f"{path}:{lineno}: '{a}' is not NAME=VALUE")
            name, value = a.split("=", 1)
            variables.append((name.strip(), value.strip()))
        cases.append((lineno, inp, variables, regex))
    return cases


def materialize(value, tag):
    """Files a value asks for, written in tests/cli and named after the case; the value gets
    their names in their place."""
    count = [0]

    def new_name(suffix):
        count[0] += 1
        return f"tmp.badinput_{tag}_{count[0]}{suffix}"

    def edit(m):
        src, n, text = m.group(1).split(":", 2)
        lines = open(os.path.join(CLI, src)).read().split("\n")
        lines[int(n) - 1] = text
        name = new_name("." + os.path.basename(src))
        open(os.path.join(CLI, name), "w").write("\n".join(lines))
        return name

    def text(m):
        name = new_name(".txt")
        open(os.path.join(CLI, name), "w").write(m.group(1).replace("\\n", "\n") + "\n")
        return name

    value = re.sub(r"@edit\{(.*?)\}", edit, value)
    return re.sub(r"@file\{(.*?)\}", text, value)


def run(case, np_, lmp, mpiexec):
    lineno, inp, variables, regex = case
    tag = f"np{np_}_{lineno}"
    cmd = ([] if np_ == 1 else mpiexec + ["-np", str(np_)]) + [lmp, "-log", "none", "-echo",
                                                              "none", "-in", inp]
    for name, value in variables:
        cmd += ["-var", name, materialize(value, tag)]
    try:
        p = subprocess.run(cmd, cwd=CLI, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=60)
        out, rc = p.stdout.decode(errors="replace"), p.returncode
    except subprocess.TimeoutExpired as e:
        out, rc = (e.stdout or b"").decode(errors="replace"), "timeout"
    problems = []
    if rc != 1:
        problems.append(f"exit code {rc}, expected 1 (a LAMMPS error)")
    if not re.search(r"^ERROR(?: on proc \d+)?: .*" + regex, out, re.M):
        problems.append(f"no error message matching: {regex}")
    return lineno, cmd, problems, out


def main():
    np_, lmp, table = int(sys.argv[1]), sys.argv[2], sys.argv[3]
    mpiexec = sys.argv[4:]
    cases = parse(table)
    failed = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=8) as pool:
        for lineno, cmd, problems, out in pool.map(lambda c: run(c, np_, lmp, mpiexec), cases):
            if problems:
                failed += 1
                print(f"FAIL {os.path.basename(table)}:{lineno}: " + "; ".join(problems))
                print("  " + " ".join(cmd))
                for line in out.strip().split("\n")[-4:]:
                    print("  | " + line)
    print(f"{len(cases) - failed} of {len(cases)} bad-input cases on {np_} rank(s) stop with the "
          f"expected error")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
