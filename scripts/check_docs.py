#!/usr/bin/python3
"""Checks that the documentation's links and named paths exist: every relative Markdown link
[text](path) and every repository path named in backquotes (`docs/...`, `scripts/...`,
`robots/...`, `tasks/...`, `src/...`, `tests/...`) in README.md, docs/*.md and the sweep reports'
report.md. Paths under runs/ and build/ (made by commands) and ones with glob or placeholder
parts are not checked.

    scripts/check_docs.py [ROOT]      # exit 1 and one line per broken reference
"""
import glob
import os
import re
import sys

LINK = re.compile(r"\]\(([^)\s#]+)(?:#[^)]*)?\)")
NAMED = re.compile(r"`((?:docs|scripts|robots|tasks|src|tests|render|python)/[^`\s]*)`")
PLACEHOLDER = re.compile(r"[*<>{}$]|\.\.\.|/X\b|_X\b|\bFILE\b|\bDIR\b|\bNAME\b")


def documents(root):
    paths = [os.path.join(root, "README.md")]
    paths += sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    paths += sorted(glob.glob(os.path.join(root, "docs", "reports", "*", "report.md")))
    return [p for p in paths if os.path.exists(p)]


def broken_references(root, path):
    """(line number, kind, reference) of each reference in `path` that does not resolve."""
    out = []
    here = os.path.dirname(path)
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    fence = False
    for number, line in enumerate(lines, 1):
        if line.lstrip().startswith("```"):
            fence = not fence
            continue
        for m in LINK.finditer(line):
            target = m.group(1)
            if re.match(r"[a-z]+:", target) or PLACEHOLDER.search(target):
                continue
            if not os.path.exists(os.path.join(here, target)):
                out.append((number, "link", target))
        if fence:
            continue  # commands in code blocks name files that they make
        for m in NAMED.finditer(line):
            target = m.group(1).rstrip(".,;:").split(":")[0]  # file:line names the file
            if PLACEHOLDER.search(target):
                continue
            if not os.path.exists(os.path.join(root, target)):
                out.append((number, "path", target))
    return out


def main(argv):
    root = argv[1] if len(argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    failures = 0
    for path in documents(root):
        for number, kind, target in broken_references(root, path):
            print(f"{os.path.relpath(path, root)}:{number}: {kind} {target} does not exist")
            failures += 1
    if failures:
        print(f"check_docs: {failures} broken reference(s)")
        return 1
    print(f"check_docs: {len(documents(root))} documents, every link and named path exists")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
