#!/usr/bin/env python3
"""Validates one MaterialX document with the PyPI `materialx` package.

Reads FILE.mtlx, imports the standard data libraries, runs `doc.validate()`, and checks that
every node has a node definition in those libraries and that every `filename` input names a
file that exists relative to the document. Prints what it checked; exits 1 on any problem, 2
when the document cannot be read.

    python3 tools/validators/validate_mtlx.py FILE.mtlx
"""

import os
import sys

import MaterialX as mx


def main(argv):
    if len(argv) != 2:
        print("usage: validate_mtlx.py FILE.mtlx", file=sys.stderr)
        return 2
    path = argv[1]
    doc = mx.createDocument()
    try:
        mx.readFromXmlFile(doc, path)
    except mx.Exception as e:
        print(f"cannot read {path}: {e}", file=sys.stderr)
        return 2

    # The document's own elements, listed before the standard libraries are imported into it.
    own = [e.getNamePath() for e in doc.traverseTree()]

    stdlib = mx.createDocument()
    mx.loadLibraries(mx.getDefaultDataLibraryFolders(), mx.getDefaultDataSearchPath(), stdlib)
    doc.importLibrary(stdlib)

    problems = []
    valid, message = doc.validate()
    if not valid:
        problems.append(f"validate(): {message.strip()}")

    base = os.path.dirname(os.path.abspath(path))
    nodes = 0
    files = []
    for name_path in own:
        elem = doc.getDescendant(name_path)
        if elem is None:
            continue
        if elem.isA(mx.Node):
            nodes += 1
            if elem.getNodeDef() is None:
                problems.append(f"node {name_path} ({elem.getCategory()}) has no nodedef")
        if elem.isA(mx.Input) and elem.getType() == "filename":
            name = elem.getResolvedValueString()
            files.append(name)
            if not name or not os.path.isfile(os.path.join(base, name)):
                problems.append(f"{name_path} names {name!r}, which is not a file beside {path}")

    materials = [m.getName() for m in doc.getMaterialNodes()]
    if not materials:
        problems.append("the document has no material")
    print(f"MaterialX {mx.getVersionString()}: {path}: version {doc.getVersionString()}, "
          f"{nodes} nodes, materials {materials}, files {files}")
    for p in problems:
        print(f"error: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
