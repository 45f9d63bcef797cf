"""The OGC document checks of ogc_documents_test.py against `slopesph serve` with the real solver
(the process description then carries the real scenario schema)."""
import json
import os
import sys

import ogc_documents_test

if __name__ == "__main__":
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios", "tiny-2m.json")) as f:
        ogc_documents_test.main(sys.argv, json.load(f))
