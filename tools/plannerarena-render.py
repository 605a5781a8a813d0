"""Render a served Planner Arena page in headless Chromium and wait, in real time, for its plot.

    PYTHON tools/plannerarena-render.py CHROMIUM URL DOM.html [SCREENSHOT.png] [--wait SECONDS]

Planner Arena is a Shiny app: the page loads at once, and its plot arrives later over a
websocket, after the server has computed it. Chromium's --dump-dom with a virtual time budget
dumps the page when its virtual clock runs out, which on a loaded machine comes before the plot;
so this drives Chromium over the DevTools protocol instead and polls the page until the plot's
image is in it (or --wait seconds pass). Writes the page's DOM, and a screenshot when asked.
Exit 0 when the plot arrived, 1 when it did not, 2 on bad usage. Needs the `websockets` package
(a dependency of Shiny, so in Planner Arena's venv).
"""

import argparse
import asyncio
import base64
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time

import websockets

PLOT_READY = ("(() => { const img = document.querySelector('#performance-plot img');"
              " return !!img && img.src.startsWith('data:image/png'); })()")


async def drive(ws_url, url, dom_path, screenshot, wait):
    async with websockets.connect(ws_url, max_size=None) as ws:
        ids = iter(range(1, 1 << 30))

        async def call(method, params=None, session=None):
            message = {"id": next(ids), "method": method, "params": params or {}}
            if session:
                message["sessionId"] = session
            await ws.send(json.dumps(message))
            while True:
                reply = json.loads(await ws.recv())
                if reply.get("id") == message["id"]:
                    if "error" in reply:
                        raise RuntimeError(f"{method}: {reply['error']}")
                    return reply["result"]

        target = (await call("Target.createTarget", {"url": "about:blank"}))["targetId"]
        session = (await call("Target.attachToTarget", {"targetId": target, "flatten": True}))[
            "sessionId"]
        await call("Emulation.setDeviceMetricsOverride",
                   {"width": 1400, "height": 1000, "deviceScaleFactor": 1, "mobile": False},
                   session)
        await call("Page.navigate", {"url": url}, session)
        deadline = time.monotonic() + wait
        ready = False
        while time.monotonic() < deadline:
            result = await call("Runtime.evaluate", {"expression": PLOT_READY}, session)
            if result.get("result", {}).get("value") is True:
                ready = True
                break
            await asyncio.sleep(1.0)
        html = await call("Runtime.evaluate",
                          {"expression": "document.documentElement.outerHTML"}, session)
        with open(dom_path, "w", encoding="utf-8") as f:
            f.write(html["result"].get("value", ""))
        if ready and screenshot:
            shot = await call("Page.captureScreenshot", {"format": "png"}, session)
            with open(screenshot, "wb") as f:
                f.write(base64.b64decode(shot["data"]))
        return ready


def main():
    parser = argparse.ArgumentParser(description="Render Planner Arena's page, wait for its plot.")
    parser.add_argument("chromium")
    parser.add_argument("url")
    parser.add_argument("dom", help="where the page's DOM is written")
    parser.add_argument("screenshot", nargs="?", help="PNG written once the plot is there")
    parser.add_argument("--wait", type=float, default=300.0, help="seconds to wait for the plot")
    args = parser.parse_args()
    # Chromium's helper processes outlive a killed parent for a moment and may still write into
    # the profile: they are killed as one process group, and a leftover file there is no error.
    with tempfile.TemporaryDirectory(ignore_cleanup_errors=True) as profile:
        browser = subprocess.Popen(
            [args.chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
             f"--user-data-dir={profile}", "--remote-debugging-port=0", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, start_new_session=True)
        try:
            ws_url = None
            for line in browser.stderr:  # the address is among its first lines
                found = re.search(r"DevTools listening on (ws://\S+)", line)
                if found:
                    ws_url = found.group(1)
                    break
            if not ws_url:
                print("plannerarena-render: chromium gave no DevTools address", file=sys.stderr)
                return 1
            # Keep reading what chromium logs, or a full pipe would stall it.
            threading.Thread(target=browser.stderr.read, daemon=True).start()
            ready = asyncio.run(drive(ws_url, args.url, args.dom, args.screenshot, args.wait))
            return 0 if ready else 1
        finally:
            try:
                os.killpg(browser.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            browser.wait()


if __name__ == "__main__":
    sys.exit(main())
