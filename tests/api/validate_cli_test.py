#!/usr/bin/env python3
"""Exit codes and streams of `slopesph validate`: 0 + estimate JSON (and the model's warnings on
stderr), 2 + errors JSON, 2 + one line on stderr for a missing file, text that is not JSON, or wrong
options.

usage: validate_cli_test.py SLOPESPH_BINARY SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile


def validate(binary, *args):
    done = subprocess.run([binary, "validate", *args], capture_output=True, text=True, check=False)
    return done.returncode, done.stdout, done.stderr


def expect_one_line_failure(binary, *args):
    code, out, err = validate(binary, *args)
    assert code == 2, (args, code, out, err)
    assert out == "", (args, out)
    assert err.startswith("slopesph validate: "), (args, err)
    assert "Traceback" not in err and "terminate" not in err, (args, err)
    return err.splitlines()[0]


def main():
    binary, source = sys.argv[1], sys.argv[2]
    example = os.path.join(source, "examples", "seed-600gal-2m.json")

    code, out, err = validate(binary, example)
    assert code == 0, (code, out, err)
    estimate = json.loads(out)
    assert estimate["particles"] == estimate["soil_particles"] + estimate["boundary_particles"] > 0
    assert estimate["steps"] == estimate["gravity_steps"] + estimate["shaking_steps"] > 0
    for key in ("time_step_s", "memory_bytes", "wall_time_s"):
        assert estimate[key] > 0, (key, estimate)
    assert err == "", err  # the seed example builds what it means: no model warning

    with tempfile.TemporaryDirectory() as tmp:
        # Valid, but its 3 m crest platform is one particle across at dp = 2 m: exit 0 with the
        # estimate on stdout, and the warning the run's summary would carry on stderr.
        with open(example) as f:
            thin = json.load(f)
        thin["geometry"]["crest_width_m"] = 3
        path = os.path.join(tmp, "thin.json")
        with open(path, "w") as f:
            json.dump(thin, f)
        code, out, err = validate(binary, path)
        assert code == 0, (code, out, err)
        assert json.loads(out)["particles"] > 0, out
        assert err.startswith("slopesph validate: warning [geometry_under_resolved]: "), err
        assert len(err.splitlines()) == 1, err

    # Budgets from the options, with the estimate in the message.
    code, out, _ = validate(binary, example, "--max-particles", "10")
    assert code == 2, out
    errors = json.loads(out)["errors"]
    assert any(str(estimate["particles"]) in e["message"] for e in errors), errors
    code, out, _ = validate(binary, "--max-steps", "1000", example)
    assert code == 2, out
    assert any(str(estimate["steps"]) in e["message"] for e in json.loads(out)["errors"]), out

    with tempfile.TemporaryDirectory() as tmp:
        invalid = os.path.join(tmp, "invalid.json")
        with open(invalid, "w") as f:
            json.dump({"material": {"poisson_ratio": 0.7}, "colour": "red"}, f)
        code, out, err = validate(binary, invalid)
        assert code == 2, (code, out, err)
        pointers = {e["pointer"] for e in json.loads(out)["errors"]}
        assert pointers == {"/material/poisson_ratio", "/colour"}, pointers

        not_json = os.path.join(tmp, "not.json")
        with open(not_json, "w") as f:
            f.write('{"name": "x",')
        assert "is not JSON" in expect_one_line_failure(binary, not_json)
        empty = os.path.join(tmp, "empty.json")
        open(empty, "w").close()
        assert "is not JSON" in expect_one_line_failure(binary, empty)
        assert "cannot open" in expect_one_line_failure(binary, os.path.join(tmp, "missing.json"))
        assert "cannot" in expect_one_line_failure(binary, tmp)  # a directory

    expect_one_line_failure(binary)
    expect_one_line_failure(binary, example, "--max-particles", "many")
    expect_one_line_failure(binary, example, "--max-steps")
    expect_one_line_failure(binary, example, "--frobnicate")
    print("validate exit codes and streams as documented")


if __name__ == "__main__":
    main()
