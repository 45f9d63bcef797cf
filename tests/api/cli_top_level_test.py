"""`slopesph --help` and `--version` answer on stdout with exit 0 (a pipeline reads them); a
mistake (no command, an unknown one) gets the usage on stderr and exit 2. The solver's OpenMP
threads sleep at barriers by default (OMP_WAIT_POLICY=passive, set by re-executing), unless the
environment chose a policy."""
import os
import re
import shutil
import subprocess
import sys
import tempfile


def run(binary, *args):
    return subprocess.run([binary, *args], capture_output=True, text=True, timeout=30)


def main():
    binary = sys.argv[1]
    for flag in ("--help", "-h", "help"):
        done = run(binary, flag)
        assert done.returncode == 0, (flag, done)
        assert done.stdout.startswith("usage: slopesph <command>"), (flag, done.stdout)
        assert done.stderr == "", (flag, done.stderr)
    version = run(binary, "--version")
    assert version.returncode == 0, version
    assert re.fullmatch(r"slopesph \d+\.\d+(\.\d+)? \(commit [0-9a-f]{7,}(-dirty)?\)\n|"
                        r"slopesph \d+\.\d+(\.\d+)? \(commit unknown\)\n", version.stdout), version.stdout
    for args in ((), ("frobnicate",)):
        done = run(binary, *args)
        assert done.returncode == 2, (args, done)
        assert done.stdout == "", (args, done.stdout)
        assert "usage: slopesph <command>" in done.stderr, (args, done.stderr)
    for given, expected in ((None, b"passive"), ("active", b"active")):
        assert wait_policy_of_serve(binary, given) == expected, (given, expected)
    print("ok")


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
