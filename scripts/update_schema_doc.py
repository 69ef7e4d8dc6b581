"""Paste the output of `triax schema` into solver/README.md between the
schema markers (tests/python/test_docs.py checks that they agree)."""

import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
triax = sys.argv[1] if len(sys.argv) > 1 else str(REPO / "build" / "solver" / "triax")
table = subprocess.run([triax, "schema"], capture_output=True, text=True, check=True).stdout
readme = REPO / "solver" / "README.md"
text = readme.read_text()
new = re.sub(
    r"(<!-- schema:begin -->\n).*?(<!-- schema:end -->)", lambda m: m.group(1) + table + m.group(2), text, flags=re.S
)
readme.write_text(new)
print("solver/README.md: schema table", "updated" if new != text else "already current")
