"""Every kb command against real SPARQL 1.1 servers on 127.0.0.1: `oxigraph serve` and
OpenLink Virtuoso 7 (with its digest-authenticated endpoint), plus HTTP basic authentication in
front of oxigraph, credentials from the environment or a netrc, URL joining and exit codes."""

from __future__ import annotations

import base64
import http.server
import threading
import urllib.request

import pytest

from assemplanner.knowledge.store import RemoteKnowledgeBase
from kbtools import cli, cli_json, write

from oxigraph_server import endpoint, free_port  # noqa: F401
from virtuoso_server import PASSWORD, USER, virtuoso  # noqa: F401


def every_command(url: str, paper_dir, tmp_path, env: dict | None = None) -> None:
    valve = paper_dir / "QA" / "data_valve.txt"
    kw = {"env": env} if env else {}
    res = cli_json("kb", "ingest", str(valve), "--endpoint", url, **kw)
    assert res["results"][0]["status"] == "added"
    assert cli_json("kb", "ingest", str(valve), "--endpoint", url, **kw)["results"][0]["status"] == "unchanged"
    listed = cli_json("kb", "list", "--endpoint", url, **kw)
    assert [d["name"] for d in listed["documents"]] == ["data_valve.txt"] and len(listed["products"]) == 19
    shown = cli_json("kb", "show", "cn3", "--endpoint", url, **kw)
    assert [s["operation"] for s in shown["steps"]][:2] == ["Install steel ball", "Install spring"]
    q = cli_json("kb", "query", "SELECT (COUNT(DISTINCT ?p) AS ?n) WHERE { GRAPH ?g { ?p a ap:Product } }", "--endpoint", url, **kw)
    assert q["results"]["bindings"][0]["n"]["value"] == "19"
    stats = cli_json("kb", "stats", "--endpoint", url, **kw)
    assert stats["products"] == 19 and stats["documents"] == 1
    answer = cli_json("qa", "What parts are needed for step 2 of check valve cn3?", "--endpoint", url, **kw)
    assert "p91" in answer["answer"] and "p107" in answer["answer"]
    out = tmp_path / "export.nq"
    assert cli("kb", "export", "-f", "nquads", "-o", str(out), "--endpoint", url, **kw).returncode == 0
    assert len(out.read_text().splitlines()) == stats["triples"]
    bad = write(tmp_path / "bad.txt", "Assembly Process for pump x1\n1. A: a. After: 3.\n")
    res = cli("kb", "ingest", str(bad), "--endpoint", url, **kw)
    assert res.returncode == 2 and f"{bad}:2" in res.stderr
    assert cli_json("kb", "stats", "--endpoint", url, **kw)["triples"] == stats["triples"]
    pump = write(tmp_path / "pump.txt", "Assembly Process for pump pm1\n1. Insert shaft: in. Part: 1 shaft p1. Time: 10 s.\n")
    assert cli_json("kb", "ingest", str(pump), "--endpoint", url, **kw)["results"][0]["status"] == "added"
    write(pump, "Assembly Process for pump pm1\n1. Insert shaft: in. Part: 1 lip seal p3. Time: 7 s.\n")
    assert cli_json("kb", "ingest", str(pump), "--endpoint", url, **kw)["results"][0]["status"] == "replaced"
    step = cli_json("kb", "show", "pm1", "--endpoint", url, **kw)["steps"][0]
    assert step["duration"] == 7 and [u["part_number"] for u in step["parts"]] == ["p3"]
    for name in ("data_valve.txt", "pump.txt"):
        assert cli_json("kb", "remove", name, "--endpoint", url, **kw)["removed"]["name"] == name
    assert cli_json("kb", "stats", "--endpoint", url, **kw)["triples"] == 0


def test_every_command_through_oxigraph(endpoint, paper_dir, tmp_path):
    assert cli_json("kb", "stats", "--endpoint", endpoint)["location"] == endpoint
    every_command(endpoint, paper_dir, tmp_path)


def test_every_command_through_virtuoso(virtuoso, paper_dir, tmp_path):
    env = {"ASSEMPLANNER_ENDPOINT_QUERY": virtuoso.sparql, "ASSEMPLANNER_ENDPOINT_UPDATE": virtuoso.sparql}
    every_command(virtuoso.sparql, paper_dir, tmp_path, env)


def test_virtuoso_digest_login_from_the_environment_or_a_netrc(virtuoso, paper_dir, tmp_path):
    urls = {"ASSEMPLANNER_ENDPOINT_QUERY": virtuoso.auth, "ASSEMPLANNER_ENDPOINT_UPDATE": virtuoso.auth}
    # No credentials: refused, one clear sentence.
    res = cli("kb", "list", "--endpoint", virtuoso.auth, env=dict(urls, NETRC=str(tmp_path / "none")))
    assert res.returncode == 2 and "refused access (HTTP 401)" in res.stderr and "Traceback" not in res.stderr
    # Wrong password: refused, and the password is never printed.
    wrong = dict(urls, ASSEMPLANNER_ENDPOINT_USER=USER, ASSEMPLANNER_ENDPOINT_PASSWORD="not-" + PASSWORD)
    res = cli("kb", "ingest", str(paper_dir / "QA" / "data_valve.txt"), "--endpoint", virtuoso.auth, env=wrong)
    assert res.returncode == 2 and "refused access" in res.stderr and PASSWORD not in res.stderr + res.stdout
    # From the environment.
    env = dict(urls, ASSEMPLANNER_ENDPOINT_USER=USER, ASSEMPLANNER_ENDPOINT_PASSWORD=PASSWORD)
    every_command(virtuoso.auth, paper_dir, tmp_path, env)
    # From a netrc.
    netrc = write(tmp_path / "netrc", f"machine 127.0.0.1 login {USER} password {PASSWORD}\n")
    netrc.chmod(0o600)
    res = cli_json("kb", "ingest", str(paper_dir / "QA" / "data_valve.txt"), "--endpoint", virtuoso.auth, env=dict(urls, NETRC=str(netrc)))
    assert res["results"][0]["status"] == "added"
    res = cli("kb", "remove", "data_valve.txt", "--endpoint", virtuoso.auth, env=dict(urls, NETRC=str(netrc)))
    assert res.returncode == 0 and PASSWORD not in res.stdout + res.stderr


class _BasicAuthProxy(http.server.BaseHTTPRequestHandler):
    """HTTP basic authentication in front of a real oxigraph server (as a reverse proxy would)."""

    target = ""
    expected = ""
    seen_bodies: list = []

    def do_POST(self):  # noqa: N802 - http.server's naming
        body = self.rfile.read(int(self.headers.get("Content-Length", 0)))
        if self.headers.get("Authorization") != self.expected:
            self.send_response(401)
            self.send_header("WWW-Authenticate", 'Basic realm="plant"')
            self.send_header("Content-Length", "0")
            self.end_headers()
            return
        self.seen_bodies.append((self.headers.get("Content-Type"), body[:40]))
        req = urllib.request.Request(self.target + self.path, data=body, method="POST",
                                     headers={"Content-Type": self.headers["Content-Type"], "Accept": self.headers.get("Accept", "*/*")})
        try:
            with urllib.request.urlopen(req, timeout=30) as resp:
                data, status, ctype = resp.read(), resp.status, resp.headers.get("Content-Type", "")
        except urllib.error.HTTPError as exc:
            data, status, ctype = exc.read(), exc.code, "text/plain"
        self.send_response(status)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def log_message(self, *args):
        pass


def test_basic_login_and_form_encoded_requests(endpoint, paper_dir, tmp_path):
    handler = type("H", (_BasicAuthProxy,), {"target": endpoint, "seen_bodies": [],
                                             "expected": "Basic " + base64.b64encode(f"{USER}:{PASSWORD}".encode()).decode()})
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        url = f"http://127.0.0.1:{server.server_address[1]}"
        res = cli("kb", "list", "--endpoint", url)
        assert res.returncode == 2 and "refused access (HTTP 401)" in res.stderr
        every_command(url, paper_dir, tmp_path, {"ASSEMPLANNER_ENDPOINT_USER": USER, "ASSEMPLANNER_ENDPOINT_PASSWORD": PASSWORD})
        kinds = {(ctype.split(";")[0], body.split(b"=")[0]) for ctype, body in handler.seen_bodies}
        assert kinds == {("application/x-www-form-urlencoded", b"query"), ("application/x-www-form-urlencoded", b"update")}
    finally:
        server.shutdown()


def test_endpoint_urls_are_joined_as_urls(monkeypatch):
    for url, query, update in (
        ("http://h:1/ds?x=1", "http://h:1/ds/query?x=1", "http://h:1/ds/update?x=1"),
        ("http://h:1/", "http://h:1/query", "http://h:1/update"),
        ("http://h:1/ds/sparql/", "http://h:1/ds/query", "http://h:1/ds/update"),
        ("https://h/a/b/query?k=v#frag", "https://h/a/b/query?k=v", "https://h/a/b/update?k=v"),
    ):
        kb = RemoteKnowledgeBase(url)
        assert (kb.query_url, kb.update_url) == (query, update), url


def test_credentials_never_on_the_command_line():
    res = cli("kb", "list", "--endpoint", "http://ap:hunter22@127.0.0.1:9/")
    assert res.returncode == 2 and "--endpoint" in res.stderr and "hunter22" not in res.stderr


def test_unreachable_endpoint_is_one_clear_error():
    res = cli("kb", "list", "--endpoint", f"http://127.0.0.1:{free_port()}")
    assert res.returncode == 3  # unavailable, not bad input
    assert "cannot reach the SPARQL server" in res.stderr and "Traceback" not in res.stderr
    res = cli("kb", "list", "--endpoint", "ftp://nowhere")
    assert res.returncode == 2 and "--endpoint" in res.stderr
