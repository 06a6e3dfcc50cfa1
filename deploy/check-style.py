#!/usr/bin/env python3
"""deploy/check-style.py — the C++ lines changed since the style base comply with .clang-format and
.clang-tidy (docs/testing.md, "Style").

"Changed" means: every line of a tracked .cpp/.hpp file that differs between the commit recorded in
.ci/style-base and the working tree (so on a fresh clone in CI: every line landed since the base;
in a developer's checkout: that, plus uncommitted edits). Lines older than the base are not checked:
the tree is not reformatted wholesale, it converges as files are touched.

  deploy/check-style.py [--build-dir DIR] [--fix] [--no-tidy] [--jobs N]

  --fix       rewrite the changed lines with clang-format (clang-tidy findings are only listed)
  --no-tidy   clang-format only (clang-tidy needs a configured build: compile_commands.json and the
              generated IDL headers; deploy/run-tests.sh --style builds first)

Exit codes: 0 every changed line complies, 1 a check failed, 2 bad arguments or no usable base.
"""
import argparse
import concurrent.futures
import json
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BASE_FILE = os.path.join(ROOT, ".ci", "style-base")
EXTENSIONS = (".cpp", ".hpp")


def say(text):
    print("[style] " + text, flush=True)


def fail_input(text):
    sys.stderr.write("check-style: error: %s\n" % text)
    sys.exit(2)


def git(*args, check=True):
    r = subprocess.run(["git", "-C", ROOT] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if check and r.returncode != 0:
        fail_input("git %s: %s" % (" ".join(args), r.stderr.strip()))
    return r


def tool(*names):
    for n in names:
        path = shutil.which(n)
        if path:
            return path
    fail_input("none of %s is installed (apt-get install clang-format clang-tidy)" % ", ".join(names))


def read_base():
    try:
        with open(BASE_FILE) as f:
            lines = [l.split("#")[0].strip() for l in f]
    except OSError as e:
        fail_input("%s: %s" % (BASE_FILE, e.strerror))
    commits = [l for l in lines if l]
    if len(commits) != 1 or not re.fullmatch(r"[0-9a-f]{40}", commits[0]):
        fail_input("%s: expected one 40-digit commit hash (comments after #)" % os.path.relpath(BASE_FILE, ROOT))
    base = commits[0]
    if git("cat-file", "-e", base + "^{commit}", check=False).returncode != 0:
        fail_input("%s: commit %s is not in this clone (a shallow clone? fetch more history)" % (
            os.path.relpath(BASE_FILE, ROOT), base))
    return base


def changed_lines(base):
    """{file: [(first, last), ...]} of added or modified lines since base, tracked C++ files only."""
    tracked = set(git("ls-files").stdout.split())
    diff = git("diff", "-U0", "--no-color", "--no-ext-diff", "--diff-filter=ACMR", base, "--", "*.cpp", "*.hpp").stdout
    ranges, current = {}, None
    for line in diff.splitlines():
        if line.startswith("+++ "):
            name = line[4:]
            current = name[2:] if name.startswith("b/") else None
            if current and (current not in tracked or not current.endswith(EXTENSIONS)):
                current = None
        elif line.startswith("@@") and current:
            m = re.match(r"@@ -\S+ \+(\d+)(?:,(\d+))? @@", line)
            first, count = int(m.group(1)), int(m.group(2) or "1")
            if count > 0:
                ranges.setdefault(current, []).append((first, first + count - 1))
    return ranges


def check_format(base, files, fix):
    git_clang_format = tool("git-clang-format-14", "git-clang-format")
    binary = tool("clang-format-14", "clang-format")
    args = [git_clang_format, "--binary", binary, "--extensions", "cpp,hpp"]
    args.append("--force" if fix else "--diff")  # --force: also files with unstaged edits
    r = subprocess.run(args + [base, "--"] + files, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    out = r.stdout
    if fix:
        say("clang-format: " + (out.strip() or "done"))
        return True
    if "diff --git" in out or r.returncode not in (0, 1):
        print(out, end="")
        say("clang-format: the changed lines above do not comply; `deploy/check-style.py --fix` rewrites them")
        return False
    say("clang-format: %d changed files comply" % len(files))
    return True


def translation_units(build_dir, ranges):
    """The compiled files to run clang-tidy on: changed .cpp files, and for each changed header one
    compiled file of the build that includes it (its changed lines are checked through it)."""
    db_path = os.path.join(build_dir, "compile_commands.json")
    try:
        with open(db_path) as f:
            db = json.load(f)
    except OSError:
        fail_input("%s: no compilation database (configure the build first: deploy/bootstrap.sh)" % db_path)
    compiled = sorted({os.path.relpath(os.path.realpath(e["file"]), ROOT) for e in db
                       if os.path.realpath(e["file"]).startswith(ROOT + os.sep)})
    compiled = [c for c in compiled if not c.startswith("build")]
    units = [f for f in ranges if f.endswith(".cpp") and f in compiled]
    for header in (f for f in ranges if f.endswith(".hpp")):
        rel = header.split("/", 1)[1] if header.startswith(("common/", "services/")) else header
        include = re.compile(r'#include\s+"(%s|%s)"' % (re.escape(rel), re.escape(os.path.basename(header))))
        if any(include.search(read(u)) for u in units):
            continue
        for c in compiled:
            if include.search(read(c)):
                units.append(c)
                break
    return sorted(set(units))


def read(path):
    with open(os.path.join(ROOT, path), errors="replace") as f:
        return f.read()


def check_tidy(build_dir, ranges, jobs):
    binary = tool("clang-tidy-14", "clang-tidy")
    units = translation_units(build_dir, ranges)
    line_filter = json.dumps([{"name": os.path.join(ROOT, f), "lines": [list(r) for r in rs]} for f, rs in ranges.items()])

    def run(unit):
        r = subprocess.run([binary, "-p", build_dir, "--quiet", "--line-filter=" + line_filter, os.path.join(ROOT, unit)],
                           cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        findings = [l for l in r.stdout.splitlines() if re.search(r": (warning|error): ", l)]
        return unit, r.returncode, findings, r.stdout

    say("clang-tidy: %d translation units for %d changed files (-j%d)" % (len(units), len(ranges), jobs))
    ok, reported = True, set()
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for unit, code, findings, text in pool.map(run, units):
            new = [f for f in findings if f not in reported]
            reported.update(findings)
            if code != 0 or new:
                ok = False
                print(text, end="" if text.endswith("\n") else "\n")
    say("clang-tidy: " + ("changed lines comply" if ok else "findings above (.clang-tidy lists the checks)"))
    return ok


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build-dir", default=os.environ.get("CURVETRACK_BUILD_DIR", os.path.join(ROOT, "build")))
    parser.add_argument("--fix", action="store_true")
    parser.add_argument("--no-tidy", action="store_true")
    parser.add_argument("--jobs", type=int, default=int(os.environ.get("CURVETRACK_JOBS", os.cpu_count() or 2)))
    args = parser.parse_args(argv)
    base = read_base()
    ranges = changed_lines(base)
    files = sorted(ranges)
    say("base %s (.ci/style-base): %d changed C++ files, %d changed lines" % (
        base[:12], len(files), sum(b - a + 1 for rs in ranges.values() for a, b in rs)))
    if not files:
        return 0
    ok = check_format(base, files, args.fix)
    if not args.no_tidy:
        ok = check_tidy(os.path.abspath(args.build_dir), ranges, max(1, args.jobs)) and ok
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
