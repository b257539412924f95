"""Headless Chromium for the report tests: lay a page out at a given size, let a small inline script write what it
measured into the DOM (``--dump-dom``), take screenshots. Not a test module (imported by ``test_report_*``)."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest

CHROMIUM = next((p for p in map(shutil.which, ("chromium", "chromium-browser", "google-chrome")) if p), None)
needs_chromium = pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (apt-get install chromium)")

#: Measures the laid-out page once it has loaded and writes it as JSON into ``body[data-measure]``: the
#: viewport, the page's scroll width, every table or image running past the viewport (or scrolling inside), and
#: where the first screen's parts end.
MEASURE_SCRIPT = """<script>
window.addEventListener("load", () => {
  const vw = document.documentElement.clientWidth, out = [];
  const name = (el) => {
    let h = el; while (h && !/^H[1-3]$/.test(h.tagName)) h = h.previousElementSibling || h.parentElement;
    return el.tagName.toLowerCase() + " after " + (h ? h.textContent.slice(0, 50) : "?");
  };
  for (const el of document.querySelectorAll("table, img")) {
    const r = el.getBoundingClientRect();
    if (r.left < -0.5 || r.right > vw + 0.5 || el.scrollWidth > el.clientWidth + 1) out.push(name(el));
  }
  const bottom = (sel) => Array.from(document.querySelectorAll(sel), (e) => e.getBoundingClientRect().bottom);
  document.body.setAttribute("data-measure", JSON.stringify({
    vw: vw, vh: window.innerHeight, page: document.documentElement.scrollWidth, overflow: out,
    rates: bottom("table.rates"), map: bottom("img[alt='network map of conflicts']"),
    lines: Array.from(document.querySelectorAll("p.line"), (e) => [e.textContent.split(":")[0],
                                                                 e.getBoundingClientRect().bottom])}));
});
</script>"""


def run_chromium(tmp: Path, *args: str) -> subprocess.CompletedProcess:
    cmd = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync", "--hide-scrollbars",
           f"--user-data-dir={tmp / 'chromium-profile'}", "--virtual-time-budget=10000", *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120, check=True)


def measure(page: Path, tmp: Path, width: int, height: int) -> dict:
    """What :data:`MEASURE_SCRIPT` saw of ``page`` laid out in a ``width`` x ``height`` viewport.

    The page is framed (``srcdoc``, so the host may read it) at that size: a headless window is at least 500 px
    wide and its ``--dump-dom`` viewport shorter than the window, a frame is exactly what it is told."""
    import html

    from lxml import html as lxml_html

    framed = page.read_text().replace("</body>", MEASURE_SCRIPT + "</body>")
    host = tmp / f"measured-{width}.html"
    host.write_text(f"<!DOCTYPE html><html><body style='margin:0'><iframe id='f' width='{width}' height='{height}' "
                    f"style='border:0' srcdoc=\"{html.escape(framed, quote=True)}\"></iframe><script>"
                    "window.addEventListener('load', () => document.body.setAttribute('data-measure', "
                    "document.getElementById('f').contentDocument.body.getAttribute('data-measure')));"
                    "</script></body></html>")
    dom = run_chromium(tmp, f"--window-size={max(width, 500) + 20},{height + 50}", "--dump-dom", host.as_uri()).stdout
    return json.loads(lxml_html.fromstring(dom).body.get("data-measure"))


def screenshot(page: Path, tmp: Path, width: int, height: int) -> Path:
    """A ``width`` x ``height`` screenshot of ``page`` (PNG)."""
    shot = tmp / f"{page.stem}-{width}x{height}.png"
    run_chromium(tmp, f"--screenshot={shot}", f"--window-size={width},{height}", page.as_uri())
    return shot
