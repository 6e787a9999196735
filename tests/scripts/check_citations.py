#!/usr/bin/env python3
"""Check that the repository cites only documents inside it.

Comments and documentation may cite the method as "doc/method.md section N"
(or a Markdown link to it from a page in doc/); they must not point at files
outside the repository (a sibling folder of notes, an absolute path on one
machine). This script fails, listing file:line, if a file under the scanned
folders

  * names the folder of notes beside the repository (dot-dot, slash, the
    word shared) or its absolute path (slash work slash shared);
  * cites the method page without the "doc/" prefix that makes it the
    repository's own doc/method.md (a relative Markdown link target inside
    doc/ is allowed: it resolves there);
  * cites a section of doc/method.md that the page does not have.

    check_citations.py [--root DIR]      # default: the repository of this script
    check_citations.py --self-test       # the checker on good and bad examples

The forbidden strings are assembled at run time so that this file does not
contain them itself.
"""

import argparse
import os
import re
import sys
import tempfile

SCANNED = ["include", "source", "tests", "doc", "contrib", "prm", ".ci",
           "README.md", "CMakeLists.txt"]
TEXT_SUFFIXES = {".h", ".cc", ".cpp", ".py", ".md", ".txt", ".prm", ".csv",
                 ".cmake", ".sh", ".in", ""}

METHOD = "method" + ".md"
# The notes folder beside the repository, and the names of its files (the
# repository has no file of either name, so a citation of one points there).
OUTSIDE = [".." + "/shared", "/work" + "/shared", "references" + ".md", "conventions" + ".md"]
METHOD_RE = re.compile(re.escape(METHOD))
SECTION_RE = re.compile(
    r"^\)?\s*,?\s*sections?\s+((?:\d+(?:\.\d+)?)(?:(?:\s*,\s*|\s+and\s+|-)\d+(?:\.\d+)?)*)")
HEADING_RE = re.compile(r"^#{2,}\s+(\d+(?:\.\d+)?)\.?\s")


def method_sections(root):
    """The section numbers that doc/method.md has (as headings)."""
    path = os.path.join(root, "doc", METHOD)
    if not os.path.isfile(path):
        return None
    sections = set()
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = HEADING_RE.match(line)
            if m:
                sections.add(m.group(1))
    return sections


def files(root):
    for entry in SCANNED:
        path = os.path.join(root, entry)
        if os.path.isfile(path):
            yield path
        elif os.path.isdir(path):
            for folder, dirs, names in os.walk(path):
                dirs[:] = sorted(d for d in dirs if d not in ("build", "__pycache__"))
                for name in sorted(names):
                    if os.path.splitext(name)[1] in TEXT_SUFFIXES:
                        yield os.path.join(folder, name)


def check_file(path, root, sections):
    """Problems of one file as (line, message)."""
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except (UnicodeDecodeError, OSError):
        return []
    relative = os.path.relpath(path, root).replace(os.sep, "/")
    in_doc = relative.startswith("doc/") and relative.endswith(".md")
    problems = []

    def line_of(offset):
        return text.count("\n", 0, offset) + 1

    for outside in OUTSIDE:
        for m in re.finditer(re.escape(outside), text):
            problems.append((line_of(m.start()),
                             "refers to '%s', outside the repository" % outside))
    for m in METHOD_RE.finditer(text):
        before = text[max(0, m.start() - 4):m.start()]
        if before == "doc/":
            # The sections it cites must exist.
            after = text[m.end():m.end() + 120]
            after = re.sub(r"\n\s*(//+|\*|#)?", " ", after)
            after = re.sub(r"\s+", " ", after)
            cited = SECTION_RE.match(after)
            if cited and sections is not None:
                for number in re.findall(r"\d+(?:\.\d+)?", cited.group(1)):
                    if number not in sections:
                        problems.append((line_of(m.start()),
                                         "cites doc/%s section %s, which it does not have"
                                         % (METHOD, number)))
            continue
        if in_doc and (before.endswith("](") or before == "](./"):
            continue  # a relative Markdown link from doc/: resolves to doc/method.md
        problems.append((line_of(m.start()),
                         "cites '%s' without 'doc/': cite the repository's doc/%s"
                         % (METHOD, METHOD)))
    return problems


def check(root):
    sections = method_sections(root)
    problems = []
    if sections is None:
        problems.append(("doc/" + METHOD, 0, "is missing"))
    for path in files(root):
        for line, message in check_file(path, root, sections):
            problems.append((os.path.relpath(path, root), line, message))
    return problems


def self_test():
    """The checker on a small tree with good and bad citations."""
    good = {
        "doc/" + METHOD: "# M\n\n## 1. One\n\n### 1.1 Sub\n\n## 2. Two\n",
        "doc/other.md": "See doc/%s section 2 and [it](%s#section-1).\n" % (METHOD, METHOD),
        "include/a.h": "/**\n * The law (doc/%s\n * sections 1, 2; the paper's eq. 30).\n */\n"
                       % METHOD,
        "source/a.cc": "// doc/%s section 1.1\n" % METHOD,
    }
    bad = {
        "include/b.h": "/** (%s section 5) */\n" % METHOD,
        "source/b.cc": "// see %s\n" % (".." + "/shared/" + METHOD),
        "tests/b.py": "# %s/seed\n" % ("/work" + "/shared"),
        "doc/b.md": "(doc/%s section 7)\n" % METHOD,
        "prm/b.prm": "# Reference (%s): Nu = 4.88\n" % ("references" + ".md"),
    }
    with tempfile.TemporaryDirectory() as root:
        for name, text in list(good.items()) + list(bad.items()):
            path = os.path.join(root, name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
        found = {(p.replace(os.sep, "/"), line) for p, line, _ in check(root)}
    expected = {("include/b.h", 1), ("source/b.cc", 1), ("tests/b.py", 1), ("doc/b.md", 1),
                ("prm/b.prm", 1)}
    # source/b.cc has two problems on one line (outside folder, no doc/).
    ok = found == expected
    print("self test:", "passed" if ok else "FAILED: found %s, expected %s"
          % (sorted(found), sorted(expected)))
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", default=os.path.dirname(os.path.dirname(
        os.path.dirname(os.path.abspath(__file__)))))
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        return 0 if self_test() else 1
    problems = check(a.root)
    for path, line, message in problems:
        print("%s:%d: %s" % (path, line, message))
    if problems:
        print("%d citation problem(s): comments and documents may cite only files "
              "inside the repository (doc/%s section N)" % (len(problems), METHOD))
        return 1
    print("citations: every reference stays inside the repository")
    return 0


if __name__ == "__main__":
    sys.exit(main())
