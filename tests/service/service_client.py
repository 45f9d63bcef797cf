"""Starts a `serve` process on a free loopback port and talks HTTP to it (stdlib only)."""
import gzip
import http.client
import json
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import threading
import time
import unittest
import sys
import urllib.parse

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "results"))
from published_files import published_files  # noqa: E402,F401  (the tests' one list of result files)


class Response:
    def __init__(self, status, headers, body):
        self.status = status
        self.headers = headers  # lower-case names
        self.body = body

    def json(self):
        return json.loads(self.body)

    def header(self, name):
        return self.headers.get(name.lower())


class Server:
    """One server process. `command` is the executable and its fixed arguments (e.g. [slopesph, serve])."""

    def __init__(self, command, data_dir=None, extra=(), host="127.0.0.1"):
        self.command = list(command)
        self.host = host  # an IPv6 address without brackets, e.g. "::1"
        self.owns_data = data_dir is None
        self.data_dir = data_dir or tempfile.mkdtemp(prefix="slopesph-service-test-")
        self.extra = list(extra)
        self.process = None
        self.port = None
        self.log = None

    def start(self):
        args = self.command + ["--listen", self.authority(0), "--data", self.data_dir] + self.extra
        # The log goes to a file: a pipe nobody reads would fill and block the server's writes.
        self.log = tempfile.TemporaryFile(mode="w+", prefix="slopesph-serve-log-")
        self.process = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=self.log, text=True)
        line = self.process.stdout.readline()
        self.start_line = line.rstrip("\n")
        if not line.startswith("listening on http://"):
            self.process.wait(timeout=10)
            raise RuntimeError("server did not start: %r %s" % (line, self.log_text()))
        self.port = int(line.strip().rsplit(":", 1)[1])
        self.wait_until(lambda: self.request("GET", "/readyz").status == 200, "ready")
        return self

    def stop(self, sig=signal.SIGTERM):
        """Sends `sig` and returns the exit code."""
        if self.process is None:
            return None
        self.process.send_signal(sig)
        code = self.process.wait(timeout=30)
        self.process.stdout.close()
        self.process = None
        return code

    def log_text(self):
        """Everything the server wrote to stderr so far (its structured log, one JSON per line)."""
        self.log.seek(0)
        return self.log.read()

    def close(self):
        if self.process is not None:
            self.stop(signal.SIGKILL)
        if self.owns_data:
            shutil.rmtree(self.data_dir, ignore_errors=True)

    @property
    def url(self):
        return "http://" + self.authority(self.port)

    def authority(self, port):
        """HOST:PORT as in a URL, an IPv6 address in brackets."""
        return ("[%s]" % self.host if ":" in self.host else self.host) + ":%d" % port

    def target(self, href):
        """The request target of `href`: a path as it is, or the path and query of a link, which
        names this server absolutely."""
        parts = urllib.parse.urlsplit(href)
        if not parts.scheme:
            return href
        if parts.scheme + "://" + parts.netloc != self.url:
            raise AssertionError("a link to another server: " + href)
        return urllib.parse.urlunsplit(("", "", parts.path, parts.query, ""))

    def request(self, method, path, body=None, headers=None, raw=False, content_type="application/json"):
        """`path` may be a link's href. A body is sent as `content_type` (None: no Content-Type
        header) unless `headers` names one."""
        connection = http.client.HTTPConnection(self.host, self.port, timeout=30)
        headers = dict(headers or {})
        if body is not None and not raw and not isinstance(body, (bytes, str)):
            body = json.dumps(body)
        if body is not None and content_type is not None:
            headers.setdefault("Content-Type", content_type)
        connection.request(method, self.target(path), body=body, headers=headers)
        reply = connection.getresponse()
        result = Response(reply.status, {k.lower(): v for k, v in reply.getheaders()}, reply.read())
        connection.close()
        return result

    def send_chunked(self, path, chunks, headers=None):
        """POST with Transfer-Encoding: chunked, written by hand."""
        connection = http.client.HTTPConnection(self.host, self.port, timeout=30)
        connection.putrequest("POST", path)
        fixed = {"Content-Type": "application/json", **(headers or {}), "Transfer-Encoding": "chunked"}
        for name, value in fixed.items():
            connection.putheader(name, value)
        connection.endheaders()
        try:
            for chunk in chunks:
                connection.send(b"%x\r\n%s\r\n" % (len(chunk), chunk))
            connection.send(b"0\r\n\r\n")
        except (BrokenPipeError, ConnectionResetError):
            pass  # the server may answer 413 and close before the body ends
        reply = connection.getresponse()
        result = Response(reply.status, {k.lower(): v for k, v in reply.getheaders()}, reply.read())
        connection.close()
        return result

    def wait_until(self, condition, what, limit_s=60.0):
        """Polls `condition` (a hang guard, not a timing assertion)."""
        deadline = time.monotonic() + limit_s
        while True:
            try:
                if condition():
                    return
            except (ConnectionError, OSError):
                pass
            if time.monotonic() > deadline:
                raise AssertionError("gave up waiting for: " + what)
            time.sleep(0.02)

    def job(self, job_id, headers=None):
        return self.request("GET", "/jobs/" + urllib.parse.quote(job_id), headers=headers).json()

    def wait_for_status(self, job_id, statuses, headers=None):
        self.wait_until(lambda: self.job(job_id, headers)["status"] in statuses,
                        "job %s to be %s" % (job_id, statuses))
        return self.job(job_id, headers)

    def metric(self, name):
        """An unlabelled value from /metrics."""
        for line in self.request("GET", "/metrics").body.decode().splitlines():
            if line.startswith(name + " "):
                return float(line.split()[1])
        raise AssertionError("/metrics has no " + name)

    def result_files(self, job_id):
        """What the data directory holds for the job: its published and partial directories."""
        jobs = os.path.join(self.data_dir, "jobs")
        return sorted(name for name in os.listdir(jobs) if name.split(".")[0] == job_id)


class ServerCase(unittest.TestCase):
    """Test cases sharing one server per class, started from `command` (the script's main sets
    ServerCase.command from its arguments) with the class's `extra` arguments."""
    command = []
    extra = ()

    @classmethod
    def setUpClass(cls):
        cls.server = Server(cls.command, extra=cls.extra).start()

    @classmethod
    def tearDownClass(cls):
        cls.server.close()


def assert_stopped_after_dismissal(case, server, job_id):
    """DELETE answers before the solver has stopped. Waits until no solver runs and none is queued,
    then checks that no more steps are taken, the job stays dismissed and none of its files are left."""
    server.wait_until(lambda: server.metric("slopesph_workers_busy") == 0
                      and server.metric("slopesph_queue_depth") == 0, "the solvers to stop")
    steps = server.metric("slopesph_solver_steps_total")
    time.sleep(0.3)
    case.assertEqual(server.metric("slopesph_solver_steps_total"), steps)
    case.assertEqual(server.job(job_id)["status"], "dismissed")
    case.assertEqual(server.request("GET", "/jobs/%s/results" % job_id).status, 404)
    case.assertEqual(server.result_files(job_id), [])


def read_until_closed(sock, limit_s=5.0):
    """Everything the server sends on `sock` until it closes the connection or `limit_s` passes."""
    sock.settimeout(0.5)
    received, deadline = b"", time.monotonic() + limit_s
    while time.monotonic() < deadline:
        try:
            chunk = sock.recv(65536)
        except socket.timeout:
            continue
        except ConnectionResetError:
            break
        if not chunk:
            break
        received += chunk
    return received


def resident_kib(pid):
    """The process's resident set, KiB (/proc/PID/status VmRSS)."""
    with open("/proc/%d/status" % pid) as status:
        return next(int(line.split()[1]) for line in status if line.startswith("VmRSS:"))


class SlowLoris:
    """`count` connections that send a request line, then one header line a second and never the
    blank line that ends the block, as a slow-loris client does: `with SlowLoris(port) as slow:`;
    `slow.sockets` are the connections."""

    def __init__(self, port, count=20):
        self.sockets = []
        for _ in range(count):
            s = socket.create_connection(("127.0.0.1", port))
            s.sendall(b"GET /jobs HTTP/1.1\r\n")
            self.sockets.append(s)
        self._stop = threading.Event()
        self._sender = threading.Thread(target=self._trickle)

    def _trickle(self):
        line = 0
        while not self._stop.wait(1.0):
            line += 1
            for s in self.sockets:
                try:
                    s.sendall(b"X-Slow-%d: 1\r\n" % line)
                except OSError:
                    pass  # the server has answered 408 and closed it

    def __enter__(self):
        self._sender.start()
        return self

    def __exit__(self, *exception):
        self._stop.set()
        self._sender.join()
        for s in self.sockets:
            s.close()


def gzipped(data):
    return gzip.compress(data.encode() if isinstance(data, str) else data)


def command_from_argv(argv):
    """Test scripts take the server command as their arguments: SERVER [ARGS...]."""
    if len(argv) < 2:
        raise SystemExit("usage: %s SERVER_COMMAND..." % argv[0])
    return argv[1:]
