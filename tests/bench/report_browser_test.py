#!/usr/bin/python3
"""report.html in a real browser: runs a small benchmark (the nested-cup rows, whose
modality-free policy fails), opens its report in headless Chromium through chromedriver and checks
that the page renders without console errors, that the paper tables hold summary.json's numbers,
and that a failure video loads and plays. Keeps a screenshot as a test artifact.

usage: report_browser_test.py OMNIUMI SUITE.yaml ARTIFACT_DIR
       report_browser_test.py --shot RUN_DIR[#SECTION] OUT.png [WIDTHxHEIGHT]   (a picture of a
       run's report, e.g. #videos or #metrics)
Exit 77 (ctest: skipped) with one line saying what is missing when Chromium, chromedriver or
Selenium is not installed (scripts/install-deps installs all three).
"""

import json
import math
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"


def skip(why):
    print(f"SKIP: {why} (scripts/install-deps installs chromium, chromium-driver and "
          "python3-selenium)")
    sys.exit(77)


def wilson(k, n, z=1.959963984540054):
    if n == 0:
        return 0.0, 0.0
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def require():
    """Skips (77) unless Chromium, chromedriver and Selenium are here."""
    for path, what in ((CHROMIUM, "Chromium"), (CHROMEDRIVER, "chromedriver")):
        if not os.access(path, os.X_OK):
            skip(f"{what} is not installed ({path})")
    try:
        import selenium
        del selenium
    except ImportError:
        skip("Selenium for /usr/bin/python3 is not installed")


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Browser:
    """Headless Chromium driven through chromedriver, with the console log kept. Both are started
    here and joined over 127.0.0.1: chromedriver's own launch and Selenium's service connect to
    "localhost", which a minimal Debian without /etc/hosts cannot resolve."""

    def __init__(self, work, size="1280,2400"):
        from selenium import webdriver
        self.procs = []
        self.driver = None
        self.log_path = os.path.join(work, "browser.log")
        self.log = open(self.log_path, "w")
        devtools, port = free_port(), free_port()
        # As root on a closed network: no sandbox, no GPU, nothing that phones home.
        self.spawn([CHROMIUM, "--headless=new", "--no-sandbox", "--disable-gpu",
                    "--disable-dev-shm-usage", "--disable-quic", "--no-first-run",
                    "--disable-background-networking", "--disable-component-update",
                    "--disable-sync", "--mute-audio", "--autoplay-policy=no-user-gesture-required",
                    f"--window-size={size}", f"--user-data-dir={os.path.join(work, 'profile')}",
                    "--remote-debugging-address=127.0.0.1", f"--remote-debugging-port={devtools}",
                    "about:blank"], devtools)
        self.spawn([CHROMEDRIVER, f"--port={port}"], port)
        opts = webdriver.ChromeOptions()
        opts.debugger_address = f"127.0.0.1:{devtools}"
        opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        try:
            self.driver = webdriver.Remote(command_executor=f"http://127.0.0.1:{port}",
                                           options=opts)
        except Exception:
            print("browser log:", self.tail())
            self.close()
            raise

    def spawn(self, argv, port):
        """Starts argv and waits until it listens on 127.0.0.1:port."""
        proc = subprocess.Popen(argv, stdout=self.log, stderr=subprocess.STDOUT)
        self.procs.append(proc)
        deadline = time.time() + 30
        while True:
            try:
                socket.create_connection(("127.0.0.1", port), timeout=0.5).close()
                return
            except OSError:
                if proc.poll() is not None or time.time() > deadline:
                    why = self.tail()
                    self.close()
                    raise RuntimeError(f"{argv[0]} did not start: {why}")
                time.sleep(0.1)

    def tail(self):
        if not self.log.closed:
            self.log.flush()
        with open(self.log_path) as f:
            return f.read()[-2000:]

    def close(self):
        if self.driver is not None:
            self.driver.quit()
            self.driver = None
        for proc in reversed(self.procs):
            if proc.poll() is None:
                proc.terminate()
                try:
                    proc.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    proc.kill()
        self.procs = []
        if not self.log.closed:
            self.log.close()


def shot(run, out, size):
    run, _, anchor = run.partition("#")  # RUN_DIR#videos: scrolled to that section
    work = tempfile.mkdtemp(prefix="omniumi_report_shot_")
    try:
        b = Browser(work, size.replace("x", ","))
        driver = b.driver
        try:
            driver.get("file://" + os.path.abspath(os.path.join(run, "report.html")) +
                       ("#" + anchor if anchor else ""))
            time.sleep(1.5)
            driver.save_screenshot(out)
        finally:
            b.close()
        print("screenshot:", out)
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main():
    require()
    if len(sys.argv) in (4, 5) and sys.argv[1] == "--shot":
        return shot(sys.argv[2], sys.argv[3], sys.argv[4] if len(sys.argv) == 5 else "1280x1800")
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    omniumi, suite, artifacts = sys.argv[1:]
    work = tempfile.mkdtemp(prefix="omniumi_report_browser_")
    try:
        run = os.path.join(work, "run")
        res = subprocess.run([omniumi, "bench", "--suite", suite, "--threads", "2", "--out", run],
                             capture_output=True, text=True)
        if res.returncode != 0:
            print(res.stdout, res.stderr)
            print("FAIL: omniumi bench exited", res.returncode)
            return 1
        with open(os.path.join(run, "summary.json")) as f:
            summary = json.load(f)

        b = Browser(work)
        driver = b.driver
        from selenium.webdriver.common.by import By
        failures = []
        try:
            driver.set_script_timeout(30)
            driver.get("file://" + os.path.join(run, "report.html"))
            # Tables: every summary row's counts and its rate text with the Wilson interval.
            for row in summary["rows"]:
                sel = f'table.paper tr[data-key="{row["key"]}"]'
                trs = driver.find_elements(By.CSS_SELECTOR, sel)
                if len(trs) != 1:
                    failures.append(f"{row['key']}: {len(trs)} table rows")
                    continue
                tr = trs[0]
                k, n = row["successes"], row["episodes"]
                if (tr.get_attribute("data-successes"), tr.get_attribute("data-episodes")) != (
                        str(k), str(n)):
                    failures.append(f"{row['key']}: data attributes differ from summary.json")
                lo, hi = row["ci95"]
                want = f"{100.0 * k / n:.0f} % [{100 * lo:.0f}, {100 * hi:.0f}] ({k}/{n})"
                lo2, hi2 = wilson(k, n)
                if abs(lo - lo2) > 1e-9 or abs(hi - hi2) > 1e-9:
                    failures.append(f"{row['key']}: summary's interval is not Wilson's")
                got = tr.find_element(By.CSS_SELECTOR, "td.success").text
                if got != want:
                    failures.append(f"{row['key']}: success cell '{got}', summary says '{want}'")
            # A failure video: loads, decodes and plays.
            videos = driver.find_elements(By.CSS_SELECTOR, "#videos ~ .videos video")
            if not videos:
                failures.append("the report has no video although a row fails")
            else:
                state = driver.execute_async_script("""
                    const v = arguments[0], done = arguments[arguments.length - 1];
                    const t0 = performance.now();
                    const report = (why) => done({why, readyState: v.readyState,
                        duration: v.duration, currentTime: v.currentTime,
                        width: v.videoWidth, height: v.videoHeight,
                        error: v.error ? v.error.code : null});
                    v.muted = true;
                    v.play().catch((e) => report('play() rejected: ' + e));
                    const poll = () => {
                      if (v.error) return report('error');
                      if (v.currentTime > 0.3) return report('playing');
                      if (performance.now() - t0 > 20000) return report('timeout');
                      setTimeout(poll, 50);
                    };
                    poll();
                """, videos[0])
                print("video:", videos[0].get_attribute("src"), state)
                if state["why"] != "playing" or state["error"] is not None:
                    failures.append(f"the failure video does not play: {state}")
                elif not (state["width"] > 0 and state["duration"] > 1.0):
                    failures.append(f"the failure video has no picture: {state}")
            svgs = driver.find_elements(By.CSS_SELECTOR, "svg.chart")
            if len(svgs) < 2:
                failures.append(f"{len(svgs)} plots rendered")
            verdict = driver.find_element(By.ID, "verdict").text
            driver.execute_script("window.scrollTo(0, 0)")
            time.sleep(0.2)
            os.makedirs(artifacts, exist_ok=True)
            png = os.path.join(artifacts, "report.png")
            driver.save_screenshot(png)
            print("screenshot:", png, "| verdict:", verdict, "| plots:", len(svgs))
            # Console: nothing at error level (a missing file, a bad tag, a script error).
            for entry in driver.get_log("browser"):
                if entry.get("level") == "SEVERE":
                    failures.append("console: " + entry.get("message", ""))
        finally:
            b.close()
        for f in failures:
            print("FAIL:", f)
        print(f"report browser test: {len(summary['rows'])} rows checked, "
              f"{len(failures)} problems")
        return 1 if failures else 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
