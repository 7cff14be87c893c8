"""The report in a real browser: headless Chromium (Debian's `chromium`) over the DevTools protocol.

The browser is driven through `--remote-debugging-pipe` (JSON messages on file descriptors
3 and 4), so the test needs no websocket library and opens no port. It checks what a person
opening the file would meet: the page loads with no console error and no network request,
the station filter works, and a screenshot is written (kept under the test's tmp folder;
docs/report-prv1.png is one of them, looked at by a person).
"""

from __future__ import annotations

import base64
import json
import os
import select
import shutil
import subprocess
import time
from pathlib import Path
from typing import Any, Optional

import pytest

from assemplanner.report import build_report
from test_report_fixtures import blocked_plan, prv1_plan, write_generated

BROWSER = shutil.which("chromium") or shutil.which("chromium-browser") or shutil.which("google-chrome")
needs_browser = pytest.mark.skipif(
    BROWSER is None and not os.environ.get("CI"),
    reason="headless Chromium is not installed (apt-get install chromium; .ci/run installs it)")


def _high(fd: int) -> int:
    import fcntl

    new = fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 10)
    os.close(fd)
    return new


class Browser:
    """One headless Chromium with one page, spoken to over the DevTools pipe."""

    def __init__(self, width: int = 1280, height: int = 900):
        assert BROWSER, "chromium is not installed (CI installs it in .ci/run)"
        # Pipe ends above 10 and close-on-exec, so that the child's dup2 onto 3 and 4 clobbers
        # none of them and only 3 and 4 survive the exec.
        to_browser_r, to_browser_w = (_high(fd) for fd in os.pipe())
        from_browser_r, from_browser_w = (_high(fd) for fd in os.pipe())
        self._w, self._r = to_browser_w, from_browser_r

        def fds() -> None:
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)

        self.proc = subprocess.Popen(
            [BROWSER, "--headless", "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe", "--no-first-run",
             "--no-default-browser-check", "--disable-extensions", "--disable-background-networking",
             "--disable-component-update", "--disable-sync", "--hide-scrollbars", "--mute-audio",
             f"--window-size={width},{height}", f"--user-data-dir={os.environ.get('TMPDIR', '/tmp')}/report-chromium-{os.getpid()}-{id(self)}",
             "about:blank"],
            preexec_fn=fds, close_fds=False,  # close_fds would close 3 and 4 after the dup
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buf = b""
        self._id = 0
        self.events: list[dict[str, Any]] = []
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Runtime", "Log", "Network", "Page"):
            self.call(f"{domain}.enable", session=True)

    def _send(self, msg: dict[str, Any]) -> None:
        os.write(self._w, json.dumps(msg).encode() + b"\0")

    def _recv(self, timeout: float) -> Optional[dict[str, Any]]:
        end = time.monotonic() + timeout
        while b"\0" not in self._buf:
            left = end - time.monotonic()
            if left <= 0 or not select.select([self._r], [], [], left)[0]:
                return None
            chunk = os.read(self._r, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed the DevTools pipe")
            self._buf += chunk
        raw, self._buf = self._buf.split(b"\0", 1)
        return json.loads(raw)

    def call(self, method: str, params: Optional[dict[str, Any]] = None, session: bool = False,
             timeout: float = 60) -> dict[str, Any]:
        self._id += 1
        msg: dict[str, Any] = {"id": self._id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = self.session
        self._send(msg)
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            got = self._recv(end - time.monotonic())
            if got is None:
                break
            if got.get("id") == self._id:
                if "error" in got:
                    raise RuntimeError(f"{method}: {got['error']}")
                return got.get("result", {})
            self.events.append(got)
        raise TimeoutError(f"no answer to {method} in {timeout} s")

    def wait_for(self, method: str, timeout: float = 60) -> dict[str, Any]:
        for e in self.events:
            if e.get("method") == method:
                return e
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            got = self._recv(end - time.monotonic())
            if got is None:
                break
            self.events.append(got)
            if got.get("method") == method:
                return got
        raise TimeoutError(f"no {method} in {timeout} s")

    def open(self, url: str) -> None:
        self.call("Page.navigate", {"url": url}, session=True)
        self.wait_for("Page.loadEventFired")
        self.evaluate("1")  # let queued console events arrive
        time.sleep(0.3)
        while (got := self._recv(0.2)) is not None:
            self.events.append(got)

    def evaluate(self, expression: str) -> Any:
        res = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True}, session=True)
        if "exceptionDetails" in res:
            raise RuntimeError(res["exceptionDetails"])
        return res["result"].get("value")

    def errors(self) -> list[str]:
        out = []
        for e in self.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                out.append(str(p.get("exceptionDetails", {}).get("text")))
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert", "warning"):
                out.append(" ".join(str(a.get("value")) for a in p.get("args", [])))
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") in ("error", "warning"):
                out.append(p["entry"].get("text", ""))
        return out

    def requests(self) -> list[str]:
        return [e["params"]["request"]["url"] for e in self.events if e.get("method") == "Network.requestWillBeSent"]

    def screenshot(self, path: Path, selector: Optional[str] = None, full: bool = True) -> Path:
        if selector:
            rect = self.evaluate(f"(function(){{var r=document.querySelector({json.dumps(selector)}).getBoundingClientRect();"
                                 "return {x:r.left+scrollX,y:r.top+scrollY,width:r.width,height:r.height};})()")
            clip = {**rect, "scale": 1}
        else:
            size = self.call("Page.getLayoutMetrics", session=True)["cssContentSize"]
            clip = {"x": 0, "y": 0, "width": size["width"], "height": size["height"] if full else 900, "scale": 1}
        data = self.call("Page.captureScreenshot", {"format": "png", "clip": clip, "captureBeyondViewport": True},
                         session=True)["data"]
        path.write_bytes(base64.b64decode(data))
        return path

    def close(self) -> None:
        try:
            self.call("Browser.close", timeout=10)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        os.close(self._w)
        os.close(self._r)

    def __enter__(self) -> "Browser":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


def _png_size(path: Path) -> tuple[int, int]:
    head = path.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def _page(tmp_path: Path, plan: dict[str, Any], name: str) -> Path:
    p = tmp_path / f"{name}.json"
    p.write_text(json.dumps(plan), encoding="utf-8")
    return build_report(p, tmp_path / f"{name}.html").output


def _assert_clean(b: Browser, url: str) -> None:
    assert b.errors() == [], b.errors()
    others = [u for u in b.requests() if u != url and not u.startswith("data:")]
    assert others == [], f"the page fetched {others}"


@needs_browser
def test_prv1_report_loads_clean_in_chromium_and_the_filter_works(tmp_path):
    page = _page(tmp_path, prv1_plan(), "prv1")
    url = page.resolve().as_uri()
    with Browser() as b:
        b.open(url)
        _assert_clean(b, url)
        assert b.evaluate("document.title") == "Assembly plan: prv1 (pressure reducing valve)"
        assert b.evaluate("document.querySelectorAll('svg').length") == 4
        # The station filter: station 2 only, then all again.
        total = b.evaluate("document.querySelectorAll('#subtask-table tbody tr').length")
        shown = b.evaluate("(function(){var s=document.getElementById('station-filter');s.value='2';"
                           "s.dispatchEvent(new Event('change'));"
                           "return Array.from(document.querySelectorAll('#subtask-table tbody tr')).filter(r=>!r.hidden)"
                           ".map(r=>r.getAttribute('data-station'));})()")
        assert shown and set(shown) == {"2"} and len(shown) < total
        assert b.evaluate("document.getElementById('subtask-count').textContent") == f"{len(shown)} of {total} subtasks shown"
        # Every chart is laid out with a real size (not collapsed by CSS).
        sizes = b.evaluate("Array.from(document.querySelectorAll('svg')).map(s=>[s.id,s.getBoundingClientRect().width,"
                           "s.getBoundingClientRect().height])")
        assert all(w > 100 and h > 50 for _, w, h in sizes), sizes
        shot = b.screenshot(tmp_path / "prv1.png")
        b.screenshot(tmp_path / "prv1-scene.png", selector="#scene")
    w, h = _png_size(shot)
    assert w >= 1000 and h > 2000
    assert shot.stat().st_size > 50_000  # a page with charts, not a blank image


@needs_browser
def test_blocked_report_loads_clean_and_shows_the_missing_in_red(tmp_path):
    page = _page(tmp_path, blocked_plan(), "blocked")
    url = page.resolve().as_uri()
    with Browser() as b:
        b.open(url)
        _assert_clean(b, url)
        colour = b.evaluate("getComputedStyle(document.querySelector('#missing-table .bad')).color")
        assert colour == "rgb(176, 0, 32)"
        flagged = b.evaluate("Array.from(document.querySelectorAll('#steps-table tr.flagged')).map(r=>r.id)")
        assert flagged == ["step-6", "step-7", "step-12"]
        b.screenshot(tmp_path / "blocked.png")
    assert _png_size(tmp_path / "blocked.png")[1] > 900


@needs_browser
def test_300_step_report_loads_clean(tmp_path):
    paths = write_generated(tmp_path, 300)
    report = build_report(paths["plan"], tmp_path / "line300.html")
    url = report.output.resolve().as_uri()
    with Browser() as b:
        b.open(url)
        _assert_clean(b, url)
        rows = b.evaluate("document.querySelectorAll('#steps-table tbody tr').length")
        assert rows == 300
        b.screenshot(tmp_path / "line300.png", full=False)
