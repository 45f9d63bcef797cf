"""`slopesph --help` and `--version` answer on stdout with exit 0 (a pipeline reads them); a
mistake (no command, an unknown one) gets the usage on stderr and exit 2."""
import re
import subprocess
import sys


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
    print("ok")


if __name__ == "__main__":
    main()
