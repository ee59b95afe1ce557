#!/usr/bin/python3
"""Client example: runs one task episode in Python (omniumi.Env) against a policy server.

It speaks the same protocol as `omniumi run --policy tcp://...` (docs/policy_protocol.md), so it
is the smallest complete client to start from when writing or debugging a server:

  scripts/policy_server.py --policy ref-tactile &
  scripts/policy_client_example.py --task nested_cup_release --server tcp://127.0.0.1:5555
"""
import argparse
import os
import sys

import msgpack
import numpy as np
import zmq

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def encode(arrays):
    return {k: {"dtype": v.dtype.name, "shape": list(v.shape),
                "data": np.ascontiguousarray(v).tobytes()} for k, v in arrays.items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("--task", default="nested_cup_release")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--server", default="tcp://127.0.0.1:5555")
    ap.add_argument("--timeout-s", type=float, default=5.0)
    ap.add_argument("--no-images", action="store_true", help="send neither rgb nor depth")
    ap.add_argument("--module-path", default=os.path.join(REPO, "build", "python"))
    args = ap.parse_args()
    sys.path.insert(0, args.module_path)
    os.environ.setdefault("OMNIUMI_DATA_DIR", REPO)
    import omniumi

    images = not args.no_images
    env = omniumi.Env(args.task, seed=args.seed, rgb=images, depth=images)
    obs, info = env.reset()
    spec = {"version": omniumi.SPEC_VERSION, "horizon": env.horizon, "rgb": images,
            "depth": images, "tactile_z": True, "tactile_markers": True, "execute_steps": 0,
            "timeout_s": args.timeout_s}
    sock = zmq.Context().socket(zmq.REQ)
    sock.setsockopt(zmq.LINGER, 0)
    sock.setsockopt(zmq.RCVTIMEO, int(args.timeout_s * 1000))
    sock.connect(args.server)

    def call(msg):
        sock.send(msgpack.packb(msg, use_bin_type=True))
        try:
            reply = msgpack.unpackb(sock.recv(), raw=False)
        except zmq.Again:
            sys.exit(f"policy timeout: no reply from {args.server} within {args.timeout_s} s")
        if "error" in reply:
            sys.exit(f"policy error: {reply['error']}")
        return reply

    episode = f"example-{os.getpid()}"
    call({"op": "reset", "protocol": 1, "episode": episode, "task": args.task,
          "seed": args.seed, "spec": spec, "context": encode(info["context"])})
    step, done = 0, False
    while not done:
        reply = call({"op": "act", "episode": episode, "step": step, "t": float(obs["t"][-1]),
                      "obs": encode(obs)})
        a = reply["actions"]
        chunk = np.frombuffer(a["data"], dtype=a["dtype"]).reshape(a["shape"])
        obs, reward, terminated, truncated, info = env.step(chunk)
        done = terminated or truncated
        step += 1
    call({"op": "close", "episode": episode})
    print(f"{args.task} seed {args.seed}: {'SUCCESS' if info['success'] else 'FAILURE'} "
          f"({info['outcome']}) after {step} requests, reward {reward}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
