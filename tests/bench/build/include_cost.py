#!/usr/bin/env python3
"""What a translation unit of the build costs to compile: the headers it opens, how many of them
are Fast DDS' or Fast CDR's, and its compile time (no ccache), from the build's
compile_commands.json. Prints one line per file and run.

    tests/bench/build/include_cost.py [--build-dir build] [--runs 3] FILE.cpp ...
    e.g. tests/bench/build/include_cost.py services/controller/controller_node.cpp services/sim/sim_node.cpp
"""
import argparse
import json
import os
import shlex
import subprocess
import sys
import time


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build-dir", default="build")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("files", nargs="+")
    args = parser.parse_args()
    database = os.path.join(args.build_dir, "compile_commands.json")
    try:
        with open(database) as f:
            commands = json.load(f)
    except OSError as e:
        print("include_cost.py: cannot read %s: %s (configure the build first)" % (database, e), file=sys.stderr)
        return 2
    status = 0
    for wanted in args.files:
        entry = next((e for e in commands if os.path.normpath(e["file"]).endswith(os.path.normpath(wanted))), None)
        if entry is None:
            print("include_cost.py: %s is not in %s" % (wanted, database), file=sys.stderr)
            status = 2
            continue
        argv, skip = [], False
        for a in shlex.split(entry["command"]):
            if skip:
                skip = False
            elif a == "-o":
                skip = True
            elif a != "-c" and "ccache" not in a:
                argv.append(a)
        for _ in range(args.runs):
            start = time.monotonic()
            r = subprocess.run(argv + ["-H", "-c", "-o", os.devnull], cwd=entry["directory"], capture_output=True,
                               text=True)
            seconds = time.monotonic() - start
            if r.returncode != 0:
                print("include_cost.py: %s does not compile:\n%s" % (wanted, r.stderr[-2000:]), file=sys.stderr)
                status = 1
                break
            headers = [line.lstrip(". ") for line in r.stderr.splitlines() if line.startswith(".")]
            fast = [h for h in headers if any(k in h for k in ("/fastdds/", "/fastrtps/", "/fastcdr/"))]
            print("%s: %d headers, %d of Fast DDS/Fast CDR, compile %.1f s" % (wanted, len(headers), len(fast),
                                                                             seconds))
    return status


if __name__ == "__main__":
    sys.exit(main())
