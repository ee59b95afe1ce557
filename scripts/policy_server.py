#!/usr/bin/python3
"""Reference policy server for omniumi's policy protocol (docs/policy_protocol.md).

The twin (`omniumi run|bench --policy tcp://HOST:PORT`) is the client: per episode it sends
"reset" (task, seed, spec, calibration context), then "act" with the observation arrays whenever
it needs an action chunk, then "close". This server answers with [N, 13] float64 chunks from

  --policy ref-NAME   a built-in reference policy through the Python bindings (import omniumi;
                      build them with scripts/test or cmake, see --module-path)
  --policy hold       hold the episode-start pose and the commanded width (pure numpy: the
                      place where a learned model's inference goes)
  --checkpoint DIR    a diffusion policy trained by scripts/learn train (src/learn, Debian's
                      python3-torch): DDIM inference per chunk, exec_steps rows per reply

Uses Debian's python3-zmq, python3-msgpack and python3-numpy.
"""
import argparse
import os
import signal
import sys
import time

import msgpack
import numpy as np
import zmq

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PROTOCOL = 1


def decode_arrays(m):
    """{name: {dtype, shape, data}} -> {name: numpy array} (no copy)."""
    out = {}
    for k, v in m.items():
        out[k] = np.frombuffer(v["data"], dtype=np.dtype(v["dtype"])).reshape(v["shape"])
    return out


def encode_array(a):
    a = np.ascontiguousarray(a)
    return {"dtype": a.dtype.name, "shape": list(a.shape), "data": a.tobytes()}


class HoldPolicy:
    """Holds the start pose: the template for a learned policy (obs -> [N, 13] chunk)."""

    def __init__(self, task, seed, spec, context):
        self.horizon = int(spec.get("horizon", 1))

    def act(self, obs):
        width = float(obs["gripper_command"][-1, 0])
        a = np.zeros((8, 13))
        a[:, 3] = 1.0  # r6d of the identity: first two columns of R
        a[:, 7] = 1.0
        a[:, 12] = width
        return a


class ReferencePolicy:
    """A built-in reference policy acting on the spec's observations (through the bindings)."""

    def __init__(self, name, params, task, seed, spec, context):
        import omniumi  # noqa: deferred so that 'hold' needs no bindings

        self.policy = omniumi.ReferencePolicy(name, **params)
        self.policy.reset(seed)
        self.context = context

    def act(self, obs):
        return self.policy.act(obs, self.context)


CHECKPOINT = "checkpoint:"
_checkpoints = {}  # loaded once per process, shared by the episodes


class CheckpointPolicy:
    """A trained checkpoint (src/learn/omniumi_learn) for one episode."""

    def __init__(self, ckpt, task, seed, spec):
        from omniumi_learn.policy import LearnedPolicy

        ckpt.check_episode(task, spec)
        self.policy = LearnedPolicy(ckpt)
        self.policy.reset(seed)

    def act(self, obs):
        return self.policy.act(obs)


def load_checkpoint(path, threads):
    """None if the checkpoint in `path` loads, else why not (one line)."""
    sys.path.insert(0, os.path.join(REPO, "src", "learn"))
    try:
        from omniumi_learn.policy import Checkpoint, CheckpointError
    except ImportError as e:
        return f"cannot import omniumi_learn ({e}): install python3-torch (scripts/install-deps)"
    try:
        _checkpoints[path] = Checkpoint(path, threads=threads)
    except CheckpointError as e:
        return str(e)
    return None


def add_server_args(ap):
    """The flags every server over the protocol has (this one, chaos_policy_server.py)."""
    ap.add_argument("--bind", default="tcp://127.0.0.1:5555", help="ZeroMQ address to serve on")
    ap.add_argument("--policy", default="hold", help="ref-NAME (see 'omniumi list') or hold")
    ap.add_argument("--module-path", default=os.path.join(REPO, "build", "python"),
                    help="directory holding the omniumi module (default: build/python)")
    ap.add_argument("--checkpoint", metavar="DIR",
                    help="serve a checkpoint of scripts/learn train instead of --policy")
    ap.add_argument("--threads", type=int, default=1,
                    help="torch threads for --checkpoint inference (default 1)")


def resolve_policy(args):
    """(policy name, None) to serve, or (None, why not): --checkpoint wins over --policy."""
    if args.checkpoint:
        if args.threads < 1:
            return None, f"--threads {args.threads}: must be at least 1"
        why = load_checkpoint(args.checkpoint, args.threads)
        return (None, f"--checkpoint {why}") if why else (CHECKPOINT + args.checkpoint, None)
    why = check_policy(args.policy, args.module_path)
    return (None, why) if why else (args.policy, None)


def check_policy(policy, module_path):
    """None if `policy` can be served here, else why not (one line): a ref-NAME needs the
    bindings importable from module_path and the name known to them."""
    if policy == "hold":
        return None
    sys.path.insert(0, module_path)
    os.environ.setdefault("OMNIUMI_DATA_DIR", REPO)
    try:
        import omniumi
    except ImportError as e:
        return (f"cannot import omniumi from {module_path} ({e}): build it first (scripts/test) "
                "or pass --module-path")
    known = [p[0] for p in omniumi.policies()]
    if policy not in known:
        return f"--policy {policy}: unknown (known: hold, {', '.join(known)})"
    return None


def make_policy(policy, params, req):
    """The policy of one episode, from its reset request."""
    context = decode_arrays(req["context"])
    if policy.startswith(CHECKPOINT):
        return CheckpointPolicy(_checkpoints[policy[len(CHECKPOINT):]], req["task"], req["seed"],
                                req["spec"])
    if policy == "hold":
        return HoldPolicy(req["task"], req["seed"], req["spec"], context)
    return ReferencePolicy(policy, params, req["task"], req["seed"], req["spec"], context)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    add_server_args(ap)
    ap.add_argument("--param", action="append", default=[], metavar="KEY=VALUE",
                    help="reference policy parameter (repeatable)")
    ap.add_argument("--log", action="store_true", help="one stdout line per request")
    args = ap.parse_args()

    params = {}
    for kv in args.param:
        k, sep, v = kv.partition("=")
        try:
            params[k] = float(v)
        except ValueError:
            sep = ""
        if not sep or not k:
            print(f"policy_server: --param {kv}: expected KEY=NUMBER", file=sys.stderr)
            return 2
    policy, why = resolve_policy(args)
    if why:
        print(f"policy_server: {why}", file=sys.stderr)
        return 2

    ctx = zmq.Context()
    sock = ctx.socket(zmq.REP)
    try:
        sock.bind(args.bind)
    except zmq.ZMQError as e:
        print(f"policy_server: --bind {args.bind}: {e}", file=sys.stderr)
        return 2
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    print(f"policy_server: {policy} on {args.bind}", flush=True)

    episodes = {}
    served = 0
    try:
        while True:
            raw = sock.recv()
            t0 = time.perf_counter()
            try:
                req = msgpack.unpackb(raw, raw=False)
                op = req["op"]
                if op == "reset":
                    if req.get("protocol") != PROTOCOL:
                        raise ValueError(f"protocol {req.get('protocol')}, this server speaks "
                                         f"{PROTOCOL}")
                    episodes[req["episode"]] = make_policy(policy, params, req)
                    while len(episodes) > 1000:  # clients that never closed
                        episodes.pop(next(iter(episodes)))
                    reply = {"ok": True}
                elif op == "act":
                    pol = episodes.get(req["episode"])
                    if pol is None:
                        raise ValueError(f"unknown episode {req['episode']} (no reset)")
                    actions = np.asarray(pol.act(decode_arrays(req["obs"])), dtype=np.float64)
                    reply = {"actions": encode_array(actions)}
                elif op == "close":
                    episodes.pop(req["episode"], None)
                    reply = {"ok": True}
                else:
                    raise ValueError(f"unknown op '{op}'")
            except Exception as e:  # the client gets the reason; the server goes on
                reply = {"error": f"{type(e).__name__}: {e}"}
                op = req.get("op", "?") if isinstance(req, dict) else "?"
            sock.send(msgpack.packb(reply, use_bin_type=True))
            served += 1
            if args.log:
                step = req.get("step", "") if isinstance(req, dict) else ""
                print(f"request {served} {op} {step} {1e3 * (time.perf_counter() - t0):.2f} ms"
                      + (f" error {reply['error']}" if "error" in reply else ""), flush=True)
    except KeyboardInterrupt:
        pass
    finally:
        sock.close(0)
        ctx.term()
    return 0


if __name__ == "__main__":
    sys.exit(main())
