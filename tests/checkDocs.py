#!/usr/bin/env python3
"""check-docs: fail when an executable or a dictionary keyword read by the code is not documented.

Executables: every utilities/<name>/ and solvers/<name>/ with a CMakeLists.txt must be named in
docs/ (a docs/<name>.md page, or a mention in another page).
Keywords: every key passed as a string literal to a Dictionary lookup (lookup, lookupOrDefault,
lookupQuantity, lookupChoice[OrDefault], subDict, subOrEmptyDict, found, isDict) in src/,
solvers/ and utilities/ must appear in docs/dictionaries.md in backquotes (`key`).
Usage: checkDocs.py [SOURCE_DIR]
"""
import pathlib
import re
import sys

top = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[1])
docs = top / "docs"
allDocs = "\n".join(p.read_text(errors="replace") for p in sorted(docs.rglob("*.md")))
dictionaries = (docs / "dictionaries.md").read_text(errors="replace") if (docs / "dictionaries.md").exists() else ""

problems = []

for kind in ("utilities", "solvers"):
    for folder in sorted((top / kind).glob("*/CMakeLists.txt")):
        name = folder.parent.name
        if not (docs / f"{name}.md").exists() and not re.search(rf"\b{re.escape(name)}\b", allDocs):
            problems.append(f"{kind}/{name}: executable '{name}' is not documented in docs/")

lookup = re.compile(
    r"(?P<receiver>[A-Za-z_][A-Za-z0-9_\.\->\(\)]*?)\s*(?:\.|->)\s*"
    r"(?P<call>lookup|lookupOrDefault|lookupQuantity|lookupChoice|lookupChoiceOrDefault|subDict|"
    r"subOrEmptyDict|found|isDict)\s*(?:<[^;()]*?>)?\s*\(\s*\"(?P<key>[A-Za-z][A-Za-z0-9_]*)\"")
documented = set(re.findall(r"`([A-Za-z][A-Za-z0-9_]*)`", dictionaries))
skipFolders = {"caseDict", "caseTree", "gfDictionary"}
for kind in ("src", "solvers", "utilities"):
    for source in sorted((top / kind).rglob("*.[ch]pp")):
        if skipFolders & set(source.parts):
            continue
        text = source.read_text(errors="replace")
        for match in lookup.finditer(text):
            receiver = match.group("receiver").lower()
            if "arg" in receiver:   # ArgList::found("option") is a command-line option
                continue
            key = match.group("key")
            if key not in documented:
                line = text.count("\n", 0, match.start()) + 1
                problems.append(f"{source.relative_to(top)}:{line}: keyword '{key}' is read"
                                f" ({match.group('call')}) but not in docs/dictionaries.md")

if problems:
    print("check-docs: %d problem(s)" % len(problems))
    for p in problems:
        print("  " + p)
    sys.exit(1)
print("check-docs: every executable and dictionary keyword is documented")
