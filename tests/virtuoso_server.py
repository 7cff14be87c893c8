"""A real OpenLink Virtuoso 7 for tests (Debian's virtuoso-opensource; .ci/run installs it).

The fixture `virtuoso` starts `virtuoso-t` in the foreground on two free loopback ports with its
database in a temporary folder, grants the anonymous `SPARQL` user SPARQL_UPDATE (as a plant's
data hub would for a writer), creates a user `ap` for the digest-authenticated `/sparql-auth`
endpoint, yields a `Virtuoso` with the URLs, and stops the server after the module.
Without the package the tests fail in CI ($CI set) and skip elsewhere.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import time
import urllib.request
from dataclasses import dataclass

import pytest

from oxigraph_server import free_port

VIRTUOSO = shutil.which("virtuoso-t")
ISQL = shutil.which("isql-vt") or shutil.which("isql")
USER, PASSWORD = "ap", "s3cret-Pw"


@dataclass
class Virtuoso:
    sparql: str  # anonymous endpoint (query and update)
    auth: str  # digest-authenticated endpoint


INI = """[Database]
DatabaseFile = {d}/virtuoso.db
ErrorLogFile = {d}/virtuoso.log
LockFile = {d}/virtuoso.lck
TransactionFile = {d}/virtuoso.trx
xa_persistent_file = {d}/virtuoso.pxa
[TempDatabase]
DatabaseFile = {d}/virtuoso-temp.db
TransactionFile = {d}/virtuoso-temp.trx
[Parameters]
ServerPort = 127.0.0.1:{sql}
DisableUnixSocket = 1
CaseMode = 2
DirsAllowed = .
NumberOfBuffers = 10000
MaxDirtyBuffers = 6000
ThreadsPerQuery = 2
[HTTPServer]
ServerPort = 127.0.0.1:{http}
ServerRoot = {d}
ServerThreads = 4
[SPARQL]
ResultSetMaxRows = 1000000
MaxQueryExecutionTime = 120
"""


@pytest.fixture(scope="module")
def virtuoso(tmp_path_factory):
    if not VIRTUOSO or not ISQL:
        message = "Virtuoso (Debian package virtuoso-opensource) is not installed"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    d = tmp_path_factory.mktemp("virtuoso")
    sql, http = free_port(), free_port()
    (d / "virtuoso.ini").write_text(INI.format(d=d, sql=sql, http=http))
    proc = subprocess.Popen([VIRTUOSO, "+foreground", "+configfile", str(d / "virtuoso.ini")],
                            cwd=d, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    base = f"http://127.0.0.1:{http}"
    deadline = time.monotonic() + 120
    while True:
        try:
            urllib.request.urlopen(base + "/sparql?query=ASK%7B%7D", timeout=2).read()
            break
        except OSError:
            if time.monotonic() > deadline or proc.poll() is not None:
                proc.kill()
                log = (d / "virtuoso.log").read_text(errors="replace")[-800:] if (d / "virtuoso.log").exists() else ""
                pytest.fail(f"virtuoso-t did not start: {log}")
            time.sleep(0.3)
    grants = (f'GRANT SPARQL_UPDATE TO "SPARQL"; DB.DBA.USER_CREATE(\'{USER}\', \'{PASSWORD}\'); '
              f'GRANT SPARQL_SELECT TO "{USER}"; GRANT SPARQL_UPDATE TO "{USER}";')
    res = subprocess.run([ISQL, f"127.0.0.1:{sql}", "dba", "dba", f"exec={grants}"], capture_output=True, text=True, timeout=60)
    if res.returncode != 0:
        proc.kill()
        pytest.fail(f"isql could not grant the SPARQL rights: {res.stdout[-400:]} {res.stderr[-400:]}")
    try:
        yield Virtuoso(sparql=base + "/sparql", auth=base + "/sparql-auth")
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
