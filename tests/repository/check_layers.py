#!/usr/bin/env python3
"""Fails on any #include that breaks the layer rules of docs/ARCHITECTURE.md.

The rules are read from the table in docs/ARCHITECTURE.md, section "The layers, lowest first": each
row names a layer (backticked, first cell), its folders (backticked paths, second cell) and what it
may include (backticked names, last cell): other layers by name, and external libraries by these
names, each recognised by its headers:

    std        the C++ standard library (<vector>) and the C library's headers (<stdio.h>)
    POSIX      <unistd.h>, <fcntl.h>, <pthread.h>, <sys/...>
    Simbody    <Simbody.h>, <SimTKcommon...>, <SimTKmath...>, <simmath/...>, <simbody/...>
    tinyxml2   <tinyxml2.h>
    CLI11      <CLI/...>
    pybind11   <pybind11/...>
    Eigen      <Eigen/...>

A file may always include its own layer. "musclesim/<layer>/..." belongs to that layer; a quoted
include found beside the including file (or below its folder) belongs to the including file's layer.

    python3 tests/repository/check_layers.py [REPO_DIR]

Exit 0 when every include keeps the rules; 1 with one line per violation (file:line: the include,
its layer or library, and what the file's layer may include); 2 when the table cannot be read.
"""

import os
import re
import sys

SOURCE_SUFFIXES = (".h", ".hpp", ".cpp")
C_LIBRARY = {"assert", "ctype", "errno", "fenv", "float", "inttypes", "limits", "locale", "math",
             "setjmp", "signal", "stdarg", "stddef", "stdint", "stdio", "stdlib", "string", "time",
             "wchar", "wctype"}
POSIX_HEADERS = {"unistd.h", "fcntl.h", "pthread.h", "dirent.h", "poll.h", "spawn.h"}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
TABLE_HEADING = "## The layers, lowest first"


class TableError(Exception):
    """docs/ARCHITECTURE.md's layer table cannot be read."""


def external_of(header):
    """The external library an angle-bracket include belongs to, or None if it is not one."""
    first = header.split("/")[0]
    if "/" not in header and "." not in header:
        return "std"
    if header.endswith(".h") and "/" not in header and header[:-2] in C_LIBRARY:
        return "std"
    if header in POSIX_HEADERS or first in ("sys", "netinet", "arpa"):
        return "POSIX"
    if header == "Simbody.h" or first.startswith(("SimTKcommon", "SimTKmath", "SimTKsimbody")) \
            or first in ("simmath", "simbody", "SimTKcommon", "SimTKmath"):
        return "Simbody"
    if header == "tinyxml2.h":
        return "tinyxml2"
    if first == "CLI":
        return "CLI11"
    if first == "pybind11":
        return "pybind11"
    if first == "Eigen":
        return "Eigen"
    return None


def read_rules(repo):
    """{layer: (folders, allowed names)} from docs/ARCHITECTURE.md's layer table."""
    path = os.path.join(repo, "docs", "ARCHITECTURE.md")
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    try:
        start = lines.index(TABLE_HEADING)
    except ValueError:
        raise TableError(f"{path} has no section '{TABLE_HEADING}'") from None
    rules = {}
    header_seen = False
    for line in lines[start + 1:]:
        if line.startswith("## "):
            break
        if not line.startswith("|"):
            if rules:
                break
            continue
        cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
        if not header_seen:
            header_seen = True
            if cells[0] != "layer" or cells[1] != "folders" or cells[-1] != "may include":
                raise TableError(f"{path}: the layer table's columns must be "
                                 f"'layer | folders | ... | may include', not {cells}")
            continue
        if set(cells[0]) <= set("-: "):
            continue
        names = re.findall(r"`([^`]+)`", cells[0])
        folders = re.findall(r"`([^`]+)`", cells[1])
        allowed = set(re.findall(r"`([^`]+)`", cells[-1]))
        if len(names) != 1 or not folders:
            raise TableError(f"{path}: a row must name one layer and its folders: "
                             f"{line}")
        rules[names[0]] = ([folder.rstrip("/") for folder in folders], allowed)
    if not rules:
        raise TableError(f"{path}: no rows in the layer table")
    for layer, (_, allowed) in rules.items():
        unknown = allowed - set(rules) - {"std", "POSIX", "Simbody", "tinyxml2", "CLI11",
                                          "pybind11", "Eigen"}
        if unknown:
            raise TableError(f"{path}: layer '{layer}' may include unknown names "
                             f"{sorted(unknown)}")
    return rules


def layer_of(path, rules):
    """The layer whose folders hold `path` (relative to the repository), or None."""
    best, best_length = None, -1
    for layer, (folders, _) in rules.items():
        for folder in folders:
            if (path == folder or path.startswith(folder + "/")) and len(folder) > best_length:
                best, best_length = layer, len(folder)
    return best


def included_layer(repo, including, kind, header, rules):
    """What an include brings in: a layer's name, an external library's, or None if unknown."""
    if header.startswith("musclesim/"):
        parts = header.split("/")
        return parts[1] if len(parts) > 2 else None
    if kind == '"':
        beside = os.path.normpath(os.path.join(os.path.dirname(including), header))
        if os.path.isfile(os.path.join(repo, beside)):
            return layer_of(beside, rules)
        return None
    return external_of(header)


def check(repo):
    rules = read_rules(repo)
    findings = []
    for layer, (folders, allowed) in rules.items():
        for folder in folders:
            for root, _, files in os.walk(os.path.join(repo, folder)):
                for name in sorted(files):
                    if not name.endswith(SOURCE_SUFFIXES):
                        continue
                    path = os.path.relpath(os.path.join(root, name), repo)
                    if layer_of(path, rules) != layer:
                        continue  # a deeper folder of another layer holds it
                    with open(os.path.join(repo, path), encoding="utf-8") as f:
                        for number, line in enumerate(f, start=1):
                            match = INCLUDE.match(line)
                            if not match:
                                continue
                            kind, header = match.groups()
                            target = included_layer(repo, path, kind, header, rules)
                            shown = f"{kind}{header}{'>' if kind == '<' else kind}"
                            if target is None:
                                findings.append(f"{path}:{number}: #include {shown}: not a layer "
                                                "or library the table knows")
                            elif target != layer and target not in allowed:
                                findings.append(
                                    f"{path}:{number}: #include {shown}: layer '{layer}' may not "
                                    f"include {target} (it may include: "
                                    f"{', '.join(sorted(allowed)) or 'nothing'}; "
                                    "docs/ARCHITECTURE.md)")
    return findings


def main(argv):
    repo = os.path.abspath(argv[1] if len(argv) > 1 else
                           os.path.join(os.path.dirname(__file__), "..", ".."))
    try:
        findings = check(repo)
    except TableError as error:
        print(f"check_layers: {error}", file=sys.stderr)
        return 2
    for finding in findings:
        print(finding)
    if findings:
        print(f"check_layers: {len(findings)} include(s) against docs/ARCHITECTURE.md's layer rules",
              file=sys.stderr)
        return 1
    print("check_layers: every include keeps the layer rules of docs/ARCHITECTURE.md")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
