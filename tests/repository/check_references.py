#!/usr/bin/env python3
"""Fails when the repository cites something a reader of it does not have.

Two rules, over every tracked text file (code, tests, scripts, docs):

1. A path the text cites (`docs/PHYSICS.md`, `plugin/src/io/Sto.cpp`, `musclesim/physics/X.h`,
   a Markdown link) must exist, relative to the repository, to the citing file's folder, or to
   one of the include roots. Paths that name what a run makes (`build/`, `results/`, ...) or
   another project's files (`OpenSim/...`, `<Simbody.h>`) are not the repository's and are skipped.
2. Nothing cites the project's internal design notes, its issue tracker or its workspace: those
   are not part of the repository, so a reader cannot follow such a reference.

    python3 tests/repository/check_references.py [REPO_DIR]

Exit 0 when clean; 1 with one line per finding (file:line: what, and why it is refused).
"""

import os
import re
import subprocess
import sys

# Files whose text is data or someone else's: the fuzzer's corpus, the license, the patches to
# Simbody's sources (which name Simbody's own files), and this check, which spells out what it
# refuses. (OpenSim's tables and models in data/ are not text files to this check.)
SKIPPED_PREFIXES = ("fuzz/corpus/", "cmake/simbody-patches/")
SKIPPED_FILES = {"LICENSE", "tests/repository/check_references.py"}
TEXT_SUFFIXES = (".md", ".h", ".hpp", ".cpp", ".py", ".pyi", ".sh", ".cmake", ".txt", ".json",
                 ".sbatch", ".in", ".yml", ".yaml", ".cfg")
TEXT_NAMES = {"CMakeLists.txt", "run", ".clang-format", ".gitignore"}

# What a reader of the repository cannot open.
FORBIDDEN = [
    (re.compile(r"\.\./shared|\bshared/(?:design|reference|seeds|hooks)\b"),
     "the project's workspace is not part of the repository"),
    (re.compile(r"\b(?:MODEL_SPEC|SPASTICITY|EXCITATION_FUNCTIONS|OPENSIM_MODELS|WRAPPING|STYLE|"
                r"DEVELOPERS)(?:\.md)?\b(?:\s*§)?"),
     "an internal design note: cite docs/ or a primary source instead"),
    (re.compile(r"\b[Ii]ssue\s+#?\d+|\b[Tt]he issue(?:'s)?\b|\b[Ii]ssue's\b"),
     "the issue tracker is not part of the repository: say what the bound or choice rests on"),
]

# A cited path: words joined by slashes, ending in a file name with an extension, or a folder of
# the repository ending in a slash.
PATH = re.compile(r"(?<![\w./@:-])((?:\.\.?/)?(?:[\w.+-]+/)+(?:[\w+-][\w.+-]*\.[A-Za-z][\w]*)?)")
FILE_EXTENSIONS = {"md", "h", "hpp", "cpp", "py", "pyi", "sh", "cmake", "txt", "osim", "sto", "mot",
                   "csv", "png", "gif", "json", "sbatch", "in", "patch", "xml"}
TOP_FOLDERS = {"plugin", "apps", "tests", "docs", "data", "models", "benchmarks", "cmake",
               "cluster", "python", "fuzz", ".ci"}
# Paths that name what a command makes, or another project's files: not the repository's.
NOT_OURS = re.compile(r"^(?:build[\w-]*|results|runs|sweep|out|merged|tmp|usr|etc|var|proc|dev|"
                      r"OpenSim|opensim-core|SimTK\w*|simmath|Simbody|CLI|pybind11|gtest|gmock|"
                      r"benchmark|sys|Eigen|tgeijten|scone-core|lib|bin|share|include)/")
# Where a cited path may be rooted besides the repository and the citing file's folder: the include
# folders (`musclesim/io/Sto.h`, `io/Sto.h`) and the folders tests and scripts read from.
INCLUDE_ROOTS = ("plugin/include", "plugin/include/musclesim", "plugin/src", "tests", "data",
                 "models")
# In code, only comments cite; a path in a string is what the code writes or reads at run time.
C_LIKE = (".h", ".hpp", ".cpp")
HASH_COMMENTED = (".py", ".pyi", ".sh", ".cmake", ".sbatch", ".in")
HASH_COMMENTED_NAMES = {"CMakeLists.txt", "run"}


def tracked_files(repo):
    try:
        out = subprocess.run(["git", "-C", repo, "ls-files", "--cached", "--others", "--exclude-standard"], check=True, capture_output=True,
                             text=True).stdout
        return [line for line in out.splitlines() if line]
    except (OSError, subprocess.CalledProcessError):
        found = []
        for root, dirs, files in os.walk(repo):
            dirs[:] = [d for d in dirs if not d.startswith(("build", ".git"))]
            for name in files:
                found.append(os.path.relpath(os.path.join(root, name), repo))
        return found


def is_text(path):
    name = os.path.basename(path)
    return name in TEXT_NAMES or name.endswith(TEXT_SUFFIXES)


def citing_text(path, lines):
    """(line number, the part of the line that can cite) for each line of a file."""
    name = os.path.basename(path)
    in_block = False
    for number, line in enumerate(lines, start=1):
        if path.endswith(C_LIKE):
            text = ""
            rest = line
            while rest:
                if in_block:
                    end = rest.find("*/")
                    text += rest if end < 0 else rest[:end]
                    if end < 0:
                        break
                    in_block, rest = False, rest[end + 2:]
                else:
                    line_comment, block = rest.find("//"), rest.find("/*")
                    if line_comment >= 0 and (block < 0 or line_comment < block):
                        text += rest[line_comment + 2:]
                        break
                    if block < 0:
                        break
                    in_block, rest = True, rest[block + 2:]
            yield number, text
        elif path.endswith(HASH_COMMENTED) or name in HASH_COMMENTED_NAMES:
            hash_at = line.find("#")
            yield number, "" if hash_at < 0 or line.startswith("#!") else line[hash_at + 1:]
        else:
            yield number, line


# A Markdown link's target: `[text](target)`, a relative file of the repository unless it is a
# URL or an anchor on the same page.
MARKDOWN_LINK = re.compile(r"\]\(([^)\s#]+)(?:#[^)]*)?\)")


def cited_paths(line, markdown=False):
    """The paths a line cites, as written."""
    if markdown:
        for match in MARKDOWN_LINK.finditer(line):
            target = match.group(1)
            if not re.match(r"[a-z]+:", target):
                yield target
    for match in PATH.finditer(line):
        token = match.group(1).rstrip(".")
        end = match.end(1)
        if end < len(line) and line[end] in "<*{$%([":
            continue  # a pattern (`runs/<n>/...`, `docs/*.md`), not one file
        start = match.start(1)
        if start > 0 and line[start - 1] in "<*{$%~":
            continue  # `<Simbody.h>`, `~/x`, `${dir}/x`: not a path of the repository
        if token.startswith("/") or re.match(r"[A-Z_]+/", token):
            continue  # absolute, or a placeholder (`OUT/run.sto`, `BUILD_DIR/bin`)
        if token.endswith("/"):
            if token.split("/")[0] not in TOP_FOLDERS:
                continue
        else:
            extension = token.rsplit(".", 1)[-1]
            if extension not in FILE_EXTENSIONS:
                continue
        yield token


def resolves(repo, citing_file, token):
    if NOT_OURS.match(token.lstrip("./")):
        return True
    candidates = [os.path.join(os.path.dirname(citing_file), token), token]
    candidates += [os.path.join(root, token) for root in INCLUDE_ROOTS]
    return any(os.path.exists(os.path.join(repo, c)) for c in candidates)


# A section of one of the docs, cited by number: `docs/PHYSICS.md §5.2`.
SECTION = re.compile(r"((?:docs/)?[A-Z_]+\.md) §(\d+(?:\.\d+)*)")


def section_numbers(repo, doc):
    """The section numbers a doc's headings carry ('## 5. One evaluation', '### 5.2 Fiber ...')."""
    path = os.path.join(repo, doc if doc.startswith("docs/") else os.path.join("docs", doc))
    if not os.path.isfile(path):
        return None
    numbers = set()
    with open(path, encoding="utf-8") as f:
        for line in f:
            heading = re.match(r"#+\s+(\d+(?:\.\d+)*)\.?\s", line)
            if heading:
                numbers.add(heading.group(1))
    return numbers


def check(repo):
    findings = []
    for path in tracked_files(repo):
        if path in SKIPPED_FILES or path.startswith(SKIPPED_PREFIXES) or not is_text(path):
            continue
        full = os.path.join(repo, path)
        if not os.path.isfile(full):
            continue
        with open(full, encoding="utf-8", errors="replace") as f:
            lines = f.read().splitlines()
        for number, line in enumerate(lines, start=1):
            for pattern, why in FORBIDDEN:
                found = pattern.search(line)
                if found:
                    findings.append(f"{path}:{number}: '{found.group(0)}': {why}")
        for number, text in citing_text(path, lines):
            for doc, section in SECTION.findall(text):
                numbers = section_numbers(repo, doc)
                if numbers is not None and section not in numbers:
                    findings.append(f"{path}:{number}: '{doc} §{section}': {doc} has no section "
                                    f"{section}")
            for token in dict.fromkeys(cited_paths(text, markdown=path.endswith(".md"))):
                if not resolves(repo, path, token):
                    findings.append(f"{path}:{number}: '{token}': no such file in the repository")
    return findings


def main(argv):
    repo = os.path.abspath(argv[1] if len(argv) > 1 else
                           os.path.join(os.path.dirname(__file__), "..", ".."))
    findings = check(repo)
    for finding in findings:
        print(finding)
    if findings:
        print(f"check_references: {len(findings)} reference(s) a reader of the repository cannot "
              "follow", file=sys.stderr)
        return 1
    print("check_references: every cited path exists; nothing cites what the repository lacks")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
