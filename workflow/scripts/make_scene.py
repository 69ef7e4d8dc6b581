"""The scene rules' entry point: triaxdem.scene composes the scene of one run
of this checkout (its studies/ and config/scales/, whichever triaxdem the
interpreter imports).

    make_scene.py STUDY CASE SCALE -o scene.yaml"""

import sys
from pathlib import Path

from triaxdem.scene import main

if __name__ == "__main__":
    sys.exit(main(root=Path(__file__).resolve().parents[2]))
