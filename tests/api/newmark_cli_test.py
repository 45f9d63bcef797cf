#!/usr/bin/env python3
"""`slopesph newmark SCENARIO.json --ky K`: the Newmark (1965) block of the scenario's motion as JSON
(exit 0), the scenario's errors as JSON (exit 2), one line on stderr for a missing file or a bad
option (exit 2). The numbers themselves are verified in tests/verification/newmark_*_test.cc; here
the command must reach them through the scenario parser (units, records, the sign option).

usage: newmark_cli_test.py SLOPESPH_BINARY SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile


def newmark(binary, *args):
    done = subprocess.run([binary, "newmark", *args], capture_output=True, text=True, check=False)
    return done.returncode, done.stdout, done.stderr


def displacement(binary, *args):
    code, out, err = newmark(binary, *args)
    assert code == 0, (args, code, out, err)
    return json.loads(out)


def main():
    binary, source = sys.argv[1], sys.argv[2]
    examples = os.path.join(source, "examples")

    # The seed sines: more displacement with amplitude, every one above k_y = 0.33 (0.41-0.61 g).
    sines = [displacement(binary, os.path.join(examples, f"seed-{gal}gal.json"), "--ky", "0.33")
             for gal in (400, 500, 600)]
    values = [s["permanent_displacement_m"] for s in sines]
    assert 0 < values[0] < values[1] < values[2], values
    for s in sines:
        assert s["slid"] and s["sliding_start_s"] > 0 and s["episodes"], s
        assert s["gravity_m_s2"] == 9.80665 and s["downslope"] == "-x", s

    # The Kobe record (gal in the file): the verification test's 0.0771 m for k_y = 0.33, to the
    # four figures it prints (a unit slip would be a factor 100).
    kobe = displacement(binary, os.path.join(examples, "kobe-1995.json"), "--ky", "0.33", "--series")
    assert abs(kobe["permanent_displacement_m"] - 0.0771) < 0.5e-4, kobe["permanent_displacement_m"]
    assert len(kobe["time_s"]) == len(kobe["relative_velocity_m_s"]) >= 1501
    assert min(kobe["relative_velocity_m_s"]) >= 0.0
    assert kobe["relative_displacement_m"][-1] == kobe["permanent_displacement_m"]
    # The opposite face is driven by the record's other polarity (its peak 818 against 579 gal).
    flipped = displacement(binary, os.path.join(examples, "kobe-1995.json"), "--ky", "0.33",
                           "--downslope", "+x")
    assert flipped["permanent_displacement_m"] > kobe["permanent_displacement_m"], flipped

    # Below k_y g: no episode, no start time.
    quiet = displacement(binary, os.path.join(examples, "seed-400gal.json"), "--ky", "0.5")
    assert quiet["permanent_displacement_m"] == 0 and not quiet["slid"], quiet
    assert quiet["sliding_start_s"] is None and quiet["episodes"] == [], quiet

    with tempfile.TemporaryDirectory() as folder:
        bad = os.path.join(folder, "bad.json")
        with open(bad, "w") as handle:
            json.dump({"ground_motion": {"type": "sine", "amplitude_gal": -1}}, handle)
        code, out, err = newmark(binary, bad, "--ky", "0.33")
        assert code == 2 and json.loads(out)["errors"], (code, out, err)
    for args in (["missing.json", "--ky", "0.3"], [os.path.join(examples, "seed-400gal.json")],
                 [os.path.join(examples, "seed-400gal.json"), "--ky", "0"],
                 [os.path.join(examples, "seed-400gal.json"), "--ky", "inf"],
                 [os.path.join(examples, "seed-400gal.json"), "--ky", "nan"],
                 [os.path.join(examples, "seed-400gal.json"), "--ky", "0.3", "--downslope", "up"]):
        code, out, err = newmark(binary, *args)
        assert code == 2 and out == "" and err.strip(), (args, code, out, err)
        assert "terminate" not in err, (args, err)
    print("slopesph newmark: sines, record, polarity, below k_y and errors as documented")


if __name__ == "__main__":
    main()
