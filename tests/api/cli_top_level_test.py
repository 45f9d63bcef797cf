"""`slopesph --help`, `slopesph COMMAND --help` and `--version` answer on stdout with exit 0 (a
pipeline reads them); a mistake (no command, an unknown one, an unknown option, a missing or bad
value, no scenario file) gets one line naming it on stderr, then a hint, nothing on stdout and
exit 2. The solver's OpenMP threads sleep at barriers by default (OMP_WAIT_POLICY=passive, set by
re-executing), unless the environment chose a policy."""
import os
import re
import shutil
import subprocess
import sys
import tempfile

# Each command with what it needs besides options: an unknown option is reported once they are
# there (CLI11 reports a missing requirement first).
REQUIRED = {"serve": (), "run": ("scenario.json", "--out", "results"),
            "validate": ("scenario.json",), "stability": ("scenario.json",), "bench": ()}
COMMANDS = tuple(REQUIRED)

def run(binary, *args):
    return subprocess.run([binary, *args], capture_output=True, text=True, timeout=30)


def main():
    binary = sys.argv[1]
    for flag in ("--help", "-h", "help"):
        done = run(binary, flag)
        assert done.returncode == 0, (flag, done)
        assert "Usage: slopesph [OPTIONS] COMMAND\n" in done.stdout, (flag, done.stdout)
        assert all("\n  %s " % command in done.stdout for command in COMMANDS), done.stdout
        assert done.stderr == "", (flag, done.stderr)
    for flag in ("--version", "version"):
        version = run(binary, flag)
        assert version.returncode == 0 and version.stderr == "", (flag, version)
        assert re.fullmatch(r"slopesph \d+\.\d+(\.\d+)? \(commit [0-9a-f]{7,}(-dirty)?\)\n|"
                            r"slopesph \d+\.\d+(\.\d+)? \(commit unknown\)\n",
                            version.stdout), (flag, version.stdout)
    expect_mistake(binary, (), "slopesph: a command is needed")
    expect_mistake(binary, ("frobnicate",), "slopesph: 'frobnicate' is not a command")
    for command in COMMANDS:
        done = run(binary, command, "--help")
        assert done.returncode == 0, (command, done)
        assert done.stdout.splitlines()[1].startswith("Usage: slopesph %s " % command), done.stdout
        assert done.stderr == "", (command, done.stderr)
        expect_mistake(binary, (command, *REQUIRED[command], "--frobnicate"),
                       "The following argument was not expected: --frobnicate")
    expect_mistake(binary, ("run", "scenario.json"), "--out is required")
    expect_mistake(binary, ("run", "--out", "results"), "SCENARIO.json is required")
    expect_mistake(binary, ("run", "scenario.json", "--out"), "--out")
    expect_mistake(binary, ("run", "scenario.json", "--out", "results", "--threads", "0"),
                   "--threads: Value 0 not in range 1 to 1024")
    expect_mistake(binary, ("validate",), "SCENARIO.json is required")
    expect_mistake(binary, ("validate", "x.json", "--max-steps", "-3"),
                   "--max-steps: needs a number > 0, got '-3'")
    for number in ("nan", "inf", "-inf"):  # strtod reads them; no option means them
        expect_mistake(binary, ("validate", "x.json", "--max-steps", number),
                       "--max-steps: needs a number > 0, got '%s'" % number)
        expect_mistake(binary, ("run", "x.json", "--out", "r", "--checkpoint-interval-s", number),
                       "--checkpoint-interval-s: needs a number >= 0, got '%s'" % number)
        expect_mistake(binary, ("stability", "x.json", "--kh", "0.1," + number),
                       "--kh: needs a number in [0, 2], got '%s'" % number)
    expect_mistake(binary, ("bench", "--repeat", "4"), "--repeat: Value 4 not in range 5 to 1000")
    expect_mistake(binary, ("serve", "--listen", "localhost"), "--listen: needs HOST:PORT")
    expect_mistake(binary, ("serve", "--token-file", "/nonexistent/tokens"),
                   "--token-file: File does not exist")
    expect_mistake(binary, ("serve", "--job-timeout-s", "soon"), "--job-timeout-s")
    for given, expected in ((None, b"passive"), ("active", b"active")):
        assert wait_policy_of_serve(binary, given) == expected, (given, expected)
    print("ok")


def expect_mistake(binary, args, wanted):
    """Exit 2, nothing on stdout, and on stderr the mistake (naming `wanted`), then the hint."""
    done = run(binary, *args)
    assert done.returncode == 2, (args, done)
    assert done.stdout == "", (args, done.stdout)
    command = " ".join(["slopesph"] + [a for a in args[:1] if a in COMMANDS])
    mistake, hint = done.stderr.splitlines()
    assert mistake.startswith(command + ": ") and wanted in mistake, (args, mistake)
    assert hint == "Run '%s --help' for usage." % command, (args, hint)


def wait_policy_of_serve(binary, given):
    """OMP_WAIT_POLICY in the environment of a running `slopesph serve` started with `given`."""
    environment = {k: v for k, v in os.environ.items() if k != "OMP_WAIT_POLICY"}
    if given is not None:
        environment["OMP_WAIT_POLICY"] = given
    data = tempfile.mkdtemp(prefix="slopesph-cli-test-")
    server = subprocess.Popen([binary, "serve", "--listen", "127.0.0.1:0", "--data", data],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=environment)
    try:
        assert server.stdout.readline().startswith(b"listening on http://")
        with open("/proc/%d/environ" % server.pid, "rb") as environ:
            for variable in environ.read().split(b"\0"):
                if variable.startswith(b"OMP_WAIT_POLICY="):
                    return variable.split(b"=", 1)[1]
        return None
    finally:
        server.kill()
        server.wait(timeout=30)
        shutil.rmtree(data, ignore_errors=True)


if __name__ == "__main__":
    main()
