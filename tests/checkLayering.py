#!/usr/bin/env python3
"""checkLayering.py PROJECT_DIR

The layering of docs/architecture.md, checked: every `#include "<part>/..."` in src/<part>/
must name the part itself or one that the part's row of the table ("may use") lists. Also
that no file outside src/dem and solvers/demChuteFoam includes a LAMMPS header, and that
every folder of src/ has a row. Prints each violation (file:line) and exits 1 when any.
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
doc = (root / "docs" / "architecture.md").read_text()
table = doc.split("<!-- layering", 1)[1]
allowed = {}
for line in table.splitlines():
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) == 3 and re.fullmatch(r"[a-zA-Z]+", cells[0]) and cells[0] != "part":
        allowed[cells[0]] = set(cells[2].split())
    elif allowed and not line.startswith("|"):
        break

problems = []
parts = sorted(p.name for p in (root / "src").iterdir() if (p / "CMakeLists.txt").exists())
for part in parts:
    if part not in allowed:
        problems.append(f"docs/architecture.md: src/{part} has no row in the layering table")
include = re.compile(r'^\s*#\s*include\s*"([a-zA-Z]+)/')
lammps = re.compile(r'^\s*#\s*include\s*[<"](lammps/)?(library|lammps)\.h[>"]')
for folder in ["src", "solvers", "utilities"]:
    for f in sorted((root / folder).rglob("*")):
        if f.suffix not in (".cpp", ".hpp", ".h", ".H"):
            continue
        rel = f.relative_to(root)
        part = rel.parts[1] if folder == "src" else None
        for n, text in enumerate(f.read_text(errors="replace").splitlines(), 1):
            m = include.match(text)
            if m and part in allowed and m.group(1) != part and m.group(1) in parts \
                    and m.group(1) not in allowed[part]:
                problems.append(f"{rel}:{n}: {part} includes {m.group(1)}/, "
                                f"not in its row of docs/architecture.md ({' '.join(sorted(allowed[part])) or 'none'})")
            if lammps.match(text) and not (str(rel).startswith("src/dem/") or
                                           str(rel).startswith("solvers/demChuteFoam/")):
                problems.append(f"{rel}:{n}: a LAMMPS header outside src/dem and solvers/demChuteFoam")
for p in problems:
    print(p)
print(f"checkLayering: {len(parts)} parts, {len(problems)} problems")
sys.exit(1 if problems else 0)
