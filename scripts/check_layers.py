"""The solver's folders stand in layers: a file may include files of its own
folder and of the folders below it, never of one above (scripts/lint.sh
passes the order, lowest first). Prints each upward include as
`FILE:LINE: includes TARGET (layer B) from layer A` and exits 1 if there is
one; a folder missing from the order is an error too (exit 2).

    python3 scripts/check_layers.py SRC_DIR LAYER [LAYER ...]
"""

import re
import sys
from pathlib import Path

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def upward_includes(src, layers):
    """(file, line, target, its layer, target's layer) of every include that
    runs up; raises ValueError naming a folder not in `layers`."""
    src = Path(src).resolve()
    rank = {name: i for i, name in enumerate(layers)}
    found = []
    for path in sorted(src.rglob("*")):
        if path.suffix not in (".cpp", ".hpp", ".h") or not path.is_file():
            continue
        rel = path.relative_to(src)
        if len(rel.parts) < 2:
            raise ValueError(f"{rel}: a file outside every layer's folder")
        own = rel.parts[0]
        if own not in rank:
            raise ValueError(f"{rel}: folder {own}/ is not in the layer order")
        for number, text in enumerate(path.read_text().splitlines(), 1):
            m = INCLUDE.match(text)
            if not m:
                continue
            target = None
            for base in (path.parent, src):  # relative to the file, then to src/ (the include path)
                t = (base / m.group(1)).resolve()
                if t.is_file() and src in t.parents:
                    target = t.relative_to(src)
                    break
            if target is None or len(target.parts) < 2:
                continue  # a generated header (version.hpp) or a library's
            theirs = target.parts[0]
            if theirs not in rank:
                raise ValueError(f"{target}: folder {theirs}/ is not in the layer order")
            if rank[theirs] > rank[own]:
                found.append((str(rel), number, str(target), own, theirs))
    return found


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        found = upward_includes(argv[0], argv[1:])
    except ValueError as e:
        print(f"check_layers: {e}", file=sys.stderr)
        return 2
    for rel, number, target, own, theirs in found:
        print(f"{rel}:{number}: includes {target} (layer {theirs}) from layer {own}, below it", file=sys.stderr)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
