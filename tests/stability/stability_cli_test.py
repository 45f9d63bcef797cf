#!/usr/bin/env python3
"""`slopesph stability`: exit 0 with one JSON document (the default slope: validation.md 9), exit 2
with the scenario's errors as JSON, exit 2 with one line on stderr for a missing file or bad options.

usage: stability_cli_test.py SLOPESPH_BINARY SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile


def stability(binary, *args):
    done = subprocess.run([binary, "stability", *args], capture_output=True, text=True, check=False)
    return done.returncode, done.stdout, done.stderr


def main():
    binary, source = sys.argv[1], sys.argv[2]
    del source
    tmp_dir = tempfile.TemporaryDirectory()
    # Every default: validation.md 9's slope (toe platform 30 m) and the seed soil.
    example = os.path.join(tmp_dir.name, "default.json")
    with open(example, "w") as f:
        json.dump({"name": "default-slope"}, f)

    code, out, err = stability(binary, example)
    assert code == 0, (code, out, err)
    report = json.loads(out)
    assert report["method"] == "bishop_simplified", report
    assert abs(report["factor_of_safety"] - 1.57) < 0.03 * 1.57, report  # 3 %: as the library test
    circle = report["critical_circle"]
    for key in ("centre_x_m", "centre_y_m", "radius_m", "entry_x_m", "entry_y_m", "exit_x_m",
                "exit_y_m"):
        assert isinstance(circle[key], float), (key, circle)
    assert abs(report["yield_coefficient_kh"] - 0.33) < 0.02, report
    assert [p["kh"] for p in report["pseudo_static"]] == [0.1, 0.2, 0.3, 0.4, 0.5, 0.6], report
    assert report["trial_circles"] > 1000 and report["elapsed_ms"] > 0, report
    # Spencer beside Bishop (tests/stability/spencer_test.cc, docs/validation.md "Spencer's
    # method"): his least F 1.6136, his k_y 0.3296; none on Bishop's circle, said with its reason.
    spencer = report["spencer"]
    assert spencer["method"] == "spencer", spencer
    assert abs(spencer["factor_of_safety"] - report["factor_of_safety"]) < 0.04 * 1.57, spencer
    ky_difference = spencer["yield_coefficient_kh"] - report["yield_coefficient_kh"]
    assert abs(ky_difference) < 0.02 * 0.33, spencer
    assert isinstance(spencer["interslice_force_angle_deg"], float), spencer
    assert isinstance(spencer["critical_circle"]["radius_m"], float), spencer
    assert spencer["bishop_circle_factor_of_safety"] is None, spencer
    absent = [w for w in report["warnings"] if w["code"] == "spencer_off_bishop_circle"]
    assert len(absent) == 1, report["warnings"]
    assert "no interslice force angle" in absent[0]["message"], absent

    # Progress on stderr, one line a search: static, six k_h, k_y and Spencer's two.
    code, out, err = stability(binary, example, "--progress")
    assert code == 0, (code, out, err)
    lines = err.splitlines()
    assert len(lines) == 10, err
    assert lines[0].startswith("slopesph stability: search 1 of 10 done, "), err
    assert lines[-1].startswith("slopesph stability: search 10 of 10 done, "), err
    # The default slope cuts about 970,000 slices: past --max-slices, exit 2 and no document.
    code, out, err = stability(binary, example, "--max-slices", "500000")
    assert code == 2 and out == "", (code, out, err)
    assert "need more than 500000 slices" in err and "--max-slices" in err, err
    assert stability(binary, example, "--max-slices", "0")[0] == 2  # a count, not "none"

    code, out, err = stability(binary, example, "--kh", "0.25,0.5")
    assert code == 0, (code, out, err)
    pseudo = json.loads(out)["pseudo_static"]
    assert [p["kh"] for p in pseudo] == [0.25, 0.5], pseudo
    assert pseudo[0]["factor_of_safety"] > pseudo[1]["factor_of_safety"], pseudo

    with tempfile.TemporaryDirectory() as tmp:
        invalid = os.path.join(tmp, "invalid.json")
        with open(invalid, "w") as f:
            json.dump({"material": {"poisson_ratio": 0.7}, "colour": "red"}, f)
        code, out, err = stability(binary, invalid)
        assert code == 2, (code, out, err)
        pointers = {e["pointer"] for e in json.loads(out)["errors"]}
        assert pointers == {"/material/poisson_ratio", "/colour"}, pointers

        code, out, err = stability(binary, os.path.join(tmp, "missing.json"))
        assert code == 2 and out == "" and err.startswith("slopesph stability: "), (code, out, err)

    for args in ([], [example, "--kh", "lots"], [example, "--kh", "-1"], [example, "--frobnicate"]):
        code, out, err = stability(binary, *args)
        assert code == 2 and out == "", (args, code, out, err)
    print("stability exit codes, streams and figures as documented")


if __name__ == "__main__":
    main()
