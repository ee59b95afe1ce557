#!/usr/bin/python3
"""Policy-server tests driven from ctest (tests/CMakeLists.txt).

  server_test.py same_outcome OMNIUMI REPO  the reference server wrapping ref-grasp-force gives
                                            the episode the built-in policy gives
  server_test.py kill OMNIUMI REPO OUTDIR   the server killed mid-episode: that episode ends with
                                            reason 'policy timeout', the benchmark goes on
"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from free_port import free_port  # noqa: E402

REPO_SERVER = "scripts/policy_server.py"


def start_server(repo, policy, port, extra=()):
    proc = subprocess.Popen([sys.executable, os.path.join(repo, REPO_SERVER), "--policy", policy,
                             "--bind", f"tcp://127.0.0.1:{port}", "--log", *extra],
                            stdout=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    assert "policy_server:" in line, f"server did not start: {line!r}"
    return proc


def run_json(omniumi, args, path):
    subprocess.run([omniumi, "run", *args, "--json", path], check=True, stdout=subprocess.DEVNULL)
    with open(path) as f:
        return json.load(f)


def same_outcome(omniumi, repo):
    port = free_port()
    server = start_server(repo, "ref-grasp-force", port)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            task = ["--task", "bottle_pick_place", "--seed", "3"]
            remote = run_json(omniumi, task + ["--policy", f"tcp://127.0.0.1:{port}"],
                              os.path.join(tmp, "remote.json"))
            local = run_json(omniumi, task + ["--policy", "ref-grasp-force"],
                             os.path.join(tmp, "local.json"))
    finally:
        server.terminate()
        server.wait(10)
    print("remote:", remote["outcome"], remote["reason"])
    print("local: ", local["outcome"], local["reason"])
    assert remote["success"] == local["success"], (remote, local)
    assert remote["outcome"] == local["outcome"], (remote, local)
    assert local["success"], "the built-in policy should place the bottle on this seed"
    # The same observations reach the same policy code: the same episode, to the last bit.
    assert remote["metrics"] == local["metrics"], (remote["metrics"], local["metrics"])
    print("same_outcome: ok")


def kill(omniumi, repo, outdir):
    port = free_port()
    url = f"tcp://127.0.0.1:{port}"
    os.makedirs(outdir, exist_ok=True)
    suite = os.path.join(outdir, "kill_suite.yaml")
    with open(suite, "w") as f:
        f.write("name: kill\nseed: 5\nepisodes: 3\nrows:\n"
                f"  - task: nested_cup_release\n    policy: {url}\n"
                "    params: {rgb: 0, depth: 0, timeout_s: 3}\n")
    out = os.path.join(outdir, "kill_run")
    subprocess.run(["rm", "-rf", out], check=True)
    server = start_server(repo, "hold", port)
    bench = subprocess.Popen([omniumi, "bench", "--suite", suite, "--threads", "1", "--out", out],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    # Kill the server (SIGKILL: no goodbye) in the middle of the first episode, then start a
    # new one for the episodes after it.
    for line in server.stdout:
        if line.startswith("request ") and line.split()[2] == "act" and int(line.split()[3]) == 5:
            break
        assert bench.poll() is None, f"bench ended early:\n{bench.stdout.read()}"
    server.send_signal(signal.SIGKILL)
    server.wait(10)
    # Back up once the first episode has ended (timed out), for the next ones: started earlier,
    # it would answer the dead episode's pending request with "unknown episode".
    records = os.path.join(out, "episodes.jsonl")
    deadline = time.time() + 60
    while not (os.path.exists(records) and open(records).read().strip()):
        assert time.time() < deadline and bench.poll() is None, "no episode record after the kill"
        time.sleep(0.05)
    server = start_server(repo, "hold", port)
    try:
        log, _ = bench.communicate(timeout=300)
    finally:
        server.terminate()
        server.wait(10)
    print(log)
    assert bench.returncode == 0, f"bench exited {bench.returncode}"
    with open(os.path.join(out, "episodes.jsonl")) as f:
        records = [json.loads(x) for x in f if x.strip()]
    assert len(records) == 3, f"{len(records)} episode records, expected 3"
    records.sort(key=lambda r: r["ordinal"])
    first = records[0]
    assert first["outcome"] == "policy_error", first
    assert first["reason"].startswith("policy timeout"), first["reason"]
    for r in records[1:]:
        assert r["outcome"] != "policy_error", r  # the restarted server served these
    assert os.path.exists(os.path.join(out, "summary.json"))
    print("reason:", first["reason"])
    print("kill: ok")


if __name__ == "__main__":
    signal.alarm(600)  # fail rather than hang
    mode = sys.argv[1]
    if mode == "same_outcome":
        same_outcome(sys.argv[2], sys.argv[3])
    elif mode == "kill":
        kill(sys.argv[2], sys.argv[3], sys.argv[4])
    else:
        sys.exit(f"unknown mode {mode}")
