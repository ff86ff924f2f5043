#!/usr/bin/env python3
"""Check that the documentation's links and quoted paths exist:  python3 scripts/check-links.py

Reads README.md and doc/**/*.md and checks
  * every relative Markdown link or image, [text](target) or ![](target), against the file's own
    folder (URLs, mail addresses and in-page anchors are left out; a target's #anchor is dropped);
  * every path quoted in the text that starts with a top folder of the repository (benchmarks/,
    doc/, pkg/, py/, scripts/, stress/, tests/, cmake/), against the repository root.
Left out: paths with a glob or a placeholder (`*`, `<name>`, `[_skin<s>]`, `{x}`), run outputs under
out/ and /tmp/ (a quoted path must start the word), and names that stop at a `/` (`a.csv/json` is
read as a.csv and a.json, `a.csv/json/png` likewise). Plain python3, no YADE. Prints one line per missing path, FILE:LINE:
PATH, then "links: N checked, M missing"; exit status 1 when any is missing.
"""
import glob
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TOP = ('benchmarks', 'doc', 'pkg', 'py', 'scripts', 'stress', 'tests', 'cmake')
LINK = re.compile(r'!?\[[^\]]*\]\(([^)\s]+)(?:\s+"[^"]*")?\)')
# A quoted path: a top folder at the start of a word (not inside another path or a URL).
PATH = re.compile(r'(?<![\w./\-~$])((?:%s)/[\w.\-/]*)' % '|'.join(TOP))
TEMPLATE = re.compile(r'[*<\[{]')


def docs():
    files = [os.path.join(ROOT, 'README.md')]
    files += sorted(glob.glob(os.path.join(ROOT, 'doc', '**', '*.md'), recursive=True))
    return [f for f in files if os.path.isfile(f)]


def exists(path):
    if os.path.exists(path):
        return True
    # "name.csv/json/png": the same name with each extension.
    m = re.match(r'^(.*?)\.(\w+(?:/\w+)+)$', path)
    return bool(m) and all(os.path.exists(m.group(1) + '.' + ext) for ext in m.group(2).split('/'))


def check(path):
    """The (line, target, resolved path) of every link and quoted path in one file."""
    here = os.path.dirname(path)
    with open(path, encoding='utf-8') as f:
        lines = f.read().split('\n')
    for n, line in enumerate(lines, 1):
        found = []
        for m in LINK.finditer(line):
            target = m.group(1)
            if re.match(r'^[a-z][a-z0-9+.\-]*:', target, re.I) or target.startswith('#'):
                continue  # a URL, mailto:, or an anchor in this page
            target = target.split('#', 1)[0]
            if target and not TEMPLATE.search(target):
                found.append((target, os.path.normpath(os.path.join(here, target))))
        for m in PATH.finditer(line):
            target = m.group(1).rstrip('.,:;')
            rest = line[m.end(1):]
            if TEMPLATE.match(rest) or '//' in target:
                continue  # a glob or a placeholder follows: a pattern, not a file
            found.append((target, os.path.normpath(os.path.join(ROOT, target))))
        seen = set()  # a link's target is also a quoted path: once per line
        for target, resolved in found:
            if resolved not in seen:
                seen.add(resolved)
                yield n, target, resolved


def main():
    checked, missing = 0, []
    for path in docs():
        rel = os.path.relpath(path, ROOT)
        for n, target, resolved in check(path):
            checked += 1
            if not exists(resolved):
                missing.append('%s:%d: %s' % (rel, n, target))
    for m in missing:
        print(m)
    print('links: %d checked, %d missing' % (checked, len(missing)))
    return 1 if missing else 0


if __name__ == '__main__':
    sys.exit(main())
