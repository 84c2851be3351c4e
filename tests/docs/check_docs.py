#!/usr/bin/env python3
"""The manual stays true to the repository.

    check_docs.py SOURCE_DIR RESCUE_BINARY

1. Every relative link in README.md, docs/*.md and the folders' README.md files points to
   a file that exists, and every #anchor to a heading of that page (GitHub's slugs).
2. Every example in docs/examples/ runs: scenarios with `rescue run`, campaigns with
   `rescue campaign run` (into a scratch folder), graphs with `rescue graph metrics`;
   each must exit 0.
3. tools/validate accepts the examples and names a misspelt key in a bad copy.
Prints one line per problem and exits 1 if there is any.
"""
import glob
import json
import os
import re
import subprocess
import sys
import tempfile

LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*$")


def slug(heading):
    s = re.sub(r"[`*]", "", heading.strip().lower())
    s = re.sub(r"[^\w\- ]", "", s)
    return s.replace(" ", "-")


def anchors(path):
    out, fence = set(), False
    for line in open(path, encoding="utf-8"):
        if line.startswith("```"):
            fence = not fence
        m = None if fence else HEADING.match(line)
        if m:
            out.add(slug(m.group(2)))
    return out


def check_links(src):
    problems = []
    pages = sorted(set(os.path.normpath(p) for p in [os.path.join(src, "README.md")] +
                       glob.glob(os.path.join(src, "docs", "*.md")) +
                       glob.glob(os.path.join(src, "*", "**", "README.md"), recursive=True)
                       if "/build" not in p))
    for page in pages:
        fence = False
        for no, line in enumerate(open(page, encoding="utf-8"), 1):
            if line.startswith("```"):
                fence = not fence
            if fence:
                continue
            for target in LINK.findall(line):
                if re.match(r"^[a-z]+://|^mailto:", target):
                    continue
                file, _, anchor = target.partition("#")
                dest = os.path.normpath(os.path.join(os.path.dirname(page), file)) if file else page
                where = f"{os.path.relpath(page, src)}:{no}"
                if not os.path.exists(dest):
                    problems.append(f"{where}: link to {target}: no such file")
                elif anchor and dest.endswith(".md") and anchor not in anchors(dest):
                    problems.append(f"{where}: link to {target}: no heading #{anchor}")
    return problems, len(pages)


def kind(path):
    try:
        v = json.load(open(path))
    except (ValueError, OSError):
        return None
    if not isinstance(v, dict):
        return None
    if "nodes" in v and "edges" in v:
        return "graph"
    if "repetitions" in v:
        return "campaign"
    if "agents" in v:
        return "scenario"
    return None


def check_examples(src, rescue):
    problems, ran = [], 0
    with tempfile.TemporaryDirectory() as tmp:
        for path in sorted(glob.glob(os.path.join(src, "docs", "examples", "*.json"))):
            k = kind(path)
            if k == "scenario":
                args = [rescue, "run", path]
            elif k == "campaign":
                args = [rescue, "campaign", "run", path, "--out",
                        os.path.join(tmp, os.path.basename(path)), "--quiet"]
            elif k == "graph":
                args = [rescue, "graph", "metrics", path]
            else:
                problems.append(f"{os.path.relpath(path, src)}: not a scenario, campaign or graph")
                continue
            r = subprocess.run(args, capture_output=True, text=True)
            ran += 1
            if r.returncode != 0:
                problems.append(f"{os.path.relpath(path, src)}: `{' '.join(args[1:3])}` exited "
                                f"{r.returncode}: {r.stderr.strip()}")
    return problems, ran


def check_validate(src):
    """tools/validate (docs/schema/README.md) passes the examples and names a misspelt key."""
    problems = []
    tool = os.path.join(src, "tools", "validate")
    examples = sorted(p for p in glob.glob(os.path.join(src, "docs", "examples", "*.json"))
                      if kind(p) in ("scenario", "campaign"))
    r = subprocess.run([tool] + examples, capture_output=True, text=True)
    if r.returncode != 0:
        problems.append(f"tools/validate on docs/examples exited {r.returncode}: {r.stdout}{r.stderr}")
    with tempfile.TemporaryDirectory() as tmp:
        bad = json.load(open(os.path.join(src, "docs", "examples", "minimal.json")))
        bad["control"]["gama"] = bad["control"].pop("gamma")
        path = os.path.join(tmp, "typo.json")
        json.dump(bad, open(path, "w"))
        r = subprocess.run([tool, path], capture_output=True, text=True)
        if r.returncode != 1 or "control:" not in r.stdout or "'gama'" not in r.stdout:
            problems.append(f"tools/validate on a misspelt control.gamma: exit {r.returncode}, "
                            f"printed {r.stdout!r}")
    return problems


def main():
    src, rescue = sys.argv[1], sys.argv[2]
    links, pages = check_links(src)
    examples, ran = check_examples(src, rescue)
    validate = check_validate(src)
    for p in links + examples + validate:
        print(p)
    print(f"docs: {pages} pages' links checked, {ran} examples run, tools/validate checked, "
          f"{len(links) + len(examples) + len(validate)} problems")
    return 1 if links or examples or validate else 0


if __name__ == "__main__":
    sys.exit(main())
