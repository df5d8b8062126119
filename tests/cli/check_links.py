#!/usr/bin/env python3
"""Every relative link and image in README.md and docs/*.md must exist; a link to a heading of a
Markdown page (page.md#anchor) must name a heading that page has (GitHub's anchor rule); and every
repository path a page names in code style (`kernels/...`, `tests/...`, ...) must exist, so a file
that moves cannot leave its old name behind (the changelog, which names the past, excepted).
usage: check_links.py SOURCE_DIR"""
import os
import re
import sys

root = sys.argv[1]
pages = [os.path.join(root, "README.md")] + sorted(
    os.path.join(root, "docs", f) for f in os.listdir(os.path.join(root, "docs")) if f.endswith(".md"))
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def strip_code(text):
    text = re.sub(r"```.*?```", "", text, flags=re.S)
    return re.sub(r"`[^`\n]*`", "", text)


def anchors(path):
    out = set()
    seen = {}
    for line in open(path, encoding="utf-8"):
        m = re.match(r"^#{1,6}\s+(.*?)\s*$", line)
        if not m:
            continue
        a = m.group(1).strip().lower()
        a = re.sub(r"[^\w\- ]", "", a)  # GitHub: drop punctuation but hyphens and underscores
        a = a.replace(" ", "-")
        n = seen.get(a, 0)
        seen[a] = n + 1
        out.add(a if n == 0 else f"{a}-{n}")
    return out


bad = []
count = 0
for page in pages:
    text = strip_code(open(page, encoding="utf-8").read())
    for target in LINK.findall(text):
        if re.match(r"^[a-z]+:", target) or target.startswith("mailto:"):
            continue  # an absolute URL: not checked here (no network)
        count += 1
        path, _, frag = target.partition("#")
        full = os.path.normpath(os.path.join(os.path.dirname(page), path)) if path else page
        rel = os.path.relpath(page, root)
        if not os.path.exists(full):
            bad.append(f"{rel}: link to '{target}': {os.path.relpath(full, root)} does not exist")
        elif frag and full.endswith(".md") and frag not in anchors(full):
            bad.append(f"{rel}: link to '{target}': no heading '#{frag}' in {os.path.relpath(full, root)}")
PATH = re.compile(r"`((?:kernels|drivers|tools|tests|benchmarks|inputs|ci|docs)/[A-Za-z0-9_./*-]+)`")
for page in pages:
    if os.path.basename(page) == "changelog.md":
        continue
    for p in PATH.findall(open(page, encoding="utf-8").read()):
        count += 1
        p = p.rstrip(".")
        full = os.path.join(root, p)
        if "*" in p:
            import glob
            if not glob.glob(full):
                bad.append(f"{os.path.relpath(page, root)}: names `{p}`: nothing matches")
        elif not os.path.exists(full):
            bad.append(f"{os.path.relpath(page, root)}: names `{p}`: it does not exist")
for b in bad:
    print(b)
print(f"{count} relative links and named paths in {len(pages)} pages, {len(bad)} broken")
sys.exit(1 if bad else 0)
