#!/usr/bin/env python3
"""Every relative link of the documents resolves, and every document the code names exists.

Checks, from the repository root given as the first argument (default: two folders up):
  1. each Markdown link or image in README.md, docs/*.md and Resources/**/README.md whose target is
     relative: the file exists inside the repository, and a #fragment names a heading of it; and
     no path in a code span (`../x`) climbs out of the repository, as a link that cannot resolve
     on another machine;
  2. the README links every document in docs/;
  3. each docs/... path named in the sources, scripts and build files (comments, --help texts)
     exists.
Links to other sites (http:, https:, mailto:) are not followed. Prints one line per broken link
and exits 1 if there is any.
"""

import os
import re
import sys

# Documents another branch is writing; a link to one is allowed to dangle until it lands, and is
# checked like any other once it exists. Remove an entry when its document is merged.
PENDING: set[str] = set()

LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
FENCE = re.compile(r"^\s*(```|~~~)")
CODE_SPAN = re.compile(r"`[^`]*`")
NAMED_DOC = re.compile(r"\bdocs/[A-Za-z0-9_./-]*[A-Za-z0-9_]\.(?:md|png|json|csv)\b")
SOURCE_DIRS = ["Source", "Standalone", "Plugin", "PluginTests", "Tests", "scripts", "cmake", ".ci"]
SOURCE_EXT = (".h", ".hpp", ".cpp", ".c", ".cmake", ".sh", ".py", ".txt", "")


def slug(heading):
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"[`*_]", "", heading)  # emphasis and code marks are not part of the anchor
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = text.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def markdown_lines(path):
    """The file's lines outside fenced code blocks, with their numbers."""
    inside = False
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if FENCE.match(line):
                inside = not inside
                continue
            if not inside:
                yield number, line


def anchors(path, cache={}):
    if path not in cache:
        seen = {}
        result = set()
        for _, line in markdown_lines(path):
            m = HEADING.match(line)
            if m:
                base = slug(m.group(2))
                n = seen.get(base, 0)
                seen[base] = n + 1
                result.add(base if n == 0 else f"{base}-{n}")
        cache[path] = result
    return cache[path]


def documents(root):
    yield os.path.join(root, "README.md")
    for name in sorted(os.listdir(os.path.join(root, "docs"))):
        if name.endswith(".md"):
            yield os.path.join(root, "docs", name)
    for folder, _, files in sorted(os.walk(os.path.join(root, "Resources"))):
        if "README.md" in files:
            yield os.path.join(folder, "README.md")


def check_links(root, problems):
    count = 0
    for doc in documents(root):
        here = os.path.relpath(doc, root)
        for number, line in markdown_lines(doc):
            for span in CODE_SPAN.findall(line):
                for path in re.findall(r"(?:^|[\s`(])((?:\.\./)+[^\s`)]*)", span):
                    resolved = os.path.normpath(os.path.join(os.path.dirname(doc), path))
                    if os.path.relpath(resolved, root).startswith(".."):
                        problems.append(f"{here}:{number}: '{path}' names a path outside the repository")
            for target in LINK.findall(CODE_SPAN.sub("", line)):
                if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                    continue  # another site
                count += 1
                path, _, fragment = target.partition("#")
                resolved = os.path.normpath(os.path.join(os.path.dirname(doc), path)) if path else doc
                name = os.path.relpath(resolved, root)
                where = f"{here}:{number}: '{target}'"
                if name.startswith(".."):
                    problems.append(f"{where} points outside the repository")
                elif not os.path.exists(resolved):
                    if name not in PENDING:
                        problems.append(f"{where}: no file {name}")
                elif fragment and resolved.endswith(".md") and fragment not in anchors(resolved):
                    problems.append(f"{where}: {name} has no heading with anchor #{fragment}")
    return count


def check_readme_lists_every_document(root, problems):
    readme = os.path.join(root, "README.md")
    linked = set()
    for _, line in markdown_lines(readme):
        for target in LINK.findall(CODE_SPAN.sub("", line)):
            linked.add(os.path.normpath(target.partition("#")[0]))
    for name in sorted(os.listdir(os.path.join(root, "docs"))):
        if name.endswith(".md") and os.path.join("docs", name) not in linked:
            problems.append(f"README.md does not link docs/{name}")


def check_named_documents(root, problems):
    count = 0
    for top in SOURCE_DIRS:
        for folder, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith(SOURCE_EXT) and name != "CMakeLists.txt":
                    continue
                path = os.path.join(folder, name)
                try:
                    with open(path, encoding="utf-8") as f:
                        text = f.read()
                except (UnicodeDecodeError, OSError):
                    continue
                for number, line in enumerate(text.splitlines(), 1):
                    for named in NAMED_DOC.findall(line):
                        count += 1
                        if not os.path.exists(os.path.join(root, named)) and named not in PENDING:
                            problems.append(f"{os.path.relpath(path, root)}:{number}: names {named}, which does not exist")
    return count


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
    problems = []
    links = check_links(root, problems)
    check_readme_lists_every_document(root, problems)
    named = check_named_documents(root, problems)
    for p in problems:
        print(p)
    print(f"{links} relative links in the documents, {named} documents named in the code: "
          f"{len(problems)} broken")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
