#!/usr/bin/env python3
"""The layout test: every room's sources include only headers of the rooms it links, and
every room it links directly is included somewhere in it (no link without a use).

    check_rooms.py BUILD_DIR/rooms.json SOURCE_DIR

rooms.json (written by the top-level CMakeLists.txt) gives each room's folder and the
rooms its target links. A room may include its own headers and those of every room it
reaches through its links; anything else is an upward or sideways dependency that the
link line does not declare, and fails the test with the file, the line and the rooms.
"""
import json
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def main():
    rooms = json.load(open(sys.argv[1]))
    src = sys.argv[2]

    def reach(room, seen=None):
        seen = set() if seen is None else seen
        if room in seen:
            return seen
        seen.add(room)
        for l in rooms[room]["links"]:
            reach(l, seen)
        return seen

    # Longest folder first: experiments/run is not experiments.
    by_dir = sorted(((r["dir"], name) for name, r in rooms.items()), key=lambda x: -len(x[0]))

    def owner(path):
        for d, name in by_dir:
            if path.startswith(d + "/"):
                return name
        return None

    problems = []
    for name, r in rooms.items():
        allowed = reach(name)
        used = set()
        top = os.path.join(src, r["dir"])
        for dirpath, dirnames, files in os.walk(top):
            rel_dir = os.path.relpath(dirpath, src)
            # Sub-rooms are checked as rooms of their own.
            dirnames[:] = [d for d in dirnames
                           if owner(os.path.join(rel_dir, d) + "/x") in (name, None)]
            for f in files:
                if not f.endswith((".cpp", ".hpp")):
                    continue
                rel = os.path.join(rel_dir, f)
                if owner(rel) != name:
                    continue
                for no, line in enumerate(open(os.path.join(src, rel)), 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    target = owner(m.group(1))
                    used.add(target)
                    if target is not None and target not in allowed:
                        problems.append(f"{rel}:{no}: includes {m.group(1)} of {target}, "
                                        f"which {name} does not link (it reaches: "
                                        f"{', '.join(sorted(allowed))})")
        for l in r["links"]:
            if l not in used:
                problems.append(f"{r['dir']}/CMakeLists.txt: {name} links {l} but includes "
                                f"none of its headers")
    for p in problems:
        print(p)
    print(f"layout: {len(rooms)} rooms, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
