#!/usr/bin/env python3
"""Every example validates against the committed JSON Schema, and so does what the parser makes of
it (`slopesph validate --normalized`); the committed schema is the one the parser's declarations
write (`slopesph validate --schema`).

usage: examples_schema_test.py SLOPESPH_BINARY SOURCE_DIR
"""
import glob
import json
import os
import subprocess
import sys

from jsonschema import Draft202012Validator


def run_json(binary, *args):
    done = subprocess.run([binary, "validate", *args], capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise AssertionError(f"slopesph validate {' '.join(args)} exited {done.returncode}: "
                             f"{done.stdout}{done.stderr}")
    return json.loads(done.stdout)


def main():
    binary, source = sys.argv[1], sys.argv[2]
    with open(os.path.join(source, "api", "schema", "scenario.schema.json")) as f:
        schema = json.load(f)
    Draft202012Validator.check_schema(schema)
    assert schema == run_json(binary, "--schema"), \
        "api/schema/scenario.schema.json is stale: regenerate it with 'slopesph validate --schema'"
    validator = Draft202012Validator(schema)

    examples = sorted(glob.glob(os.path.join(source, "examples", "*.json")))
    assert len(examples) >= 9, f"expected the seed and Kobe examples, found {examples}"
    failures = []
    for path in examples:
        with open(path) as f:
            document = json.load(f)
        normalized = run_json(binary, "--normalized", path)
        for label, doc in (("example", document), ("normalized", normalized)):
            for error in validator.iter_errors(doc):
                failures.append(f"{os.path.basename(path)} ({label}) at "
                                f"{error.json_path}: {error.message}")

    # The schema is as strict as the parser where the parser says no.
    for bad in ({"bogus": 1}, {"material": {"poisson_ratio": 0.5}},
                {"ground_motion": {"type": "record", "time_step_s": 0.01}},
                {"discretization": {"side_boundary": "sideways"}}):
        if validator.is_valid(bad):
            failures.append(f"the schema accepts {json.dumps(bad)}")

    if failures:
        print("\n".join(failures))
        sys.exit(1)
    print(f"{len(examples)} examples and their normalized forms validate")


if __name__ == "__main__":
    main()
