#!/usr/bin/python3
"""A policy server that misbehaves at random, for soak tests of the twin's policy client.

It serves the policy protocol (docs/policy_protocol.md) like scripts/policy_server.py, with the
same policies (a reference policy through the bindings, or hold), but each reply to a reset or an
act request is, with probability --fault-rate, replaced by one of these misbehaviours:

  no_reply      the request is never answered
  late          the reply comes --late-s after the request (set it past the client's timeout_s)
  late_in_time  the reply comes after a fifth of --late-s: slow, but in time (not a fault for
                the episode, which must go on as if nothing happened)
  garbage       bytes that are not MessagePack
  wrong_shape   an action array of the wrong shape (act requests only)
  nan           a chunk with a NaN or an infinity in it (act requests only)
  oversized     a valid-looking reply of 2 MiB, above the client's ZMQ_MAXMSGSIZE
  error         an error reply whose text is not UTF-8

Which request misbehaves, and how, depends only on --chaos-seed, the episode's seed and the
request's number in its episode, not on the order requests arrive in. Each reply's fate goes to
--fault-log as one JSON line (appended: a restarted server adds to it), written before the reply
is sent, with the server's pid. scripts/soak reads that log to know what every episode met.

A ROUTER socket: replies can be held back, sent late or never, without blocking other clients.
"""
import argparse
import hashlib
import heapq
import json
import os
import signal
import sys
import time

import msgpack
import numpy as np
import zmq

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import policy_server  # noqa: E402  (the reference server's codecs and policies)

FAULTS_ANY = ["no_reply", "late", "late_in_time", "garbage", "oversized", "error"]
FAULTS_ACT = FAULTS_ANY + ["wrong_shape", "nan"]
OVERSIZED_BYTES = 2 << 20


def draw(chaos_seed, episode_seed, step, op, rate):
    """The fate of one request: (None or a fault name, the hash its details come from)."""
    h = hashlib.sha256(f"{chaos_seed}/{episode_seed}/{step}".encode()).digest()
    if int.from_bytes(h[:8], "little") / 2.0**64 >= rate:
        return None, h
    choices = FAULTS_ACT if op == "act" else FAULTS_ANY
    return choices[int.from_bytes(h[8:16], "little") % len(choices)], h


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    policy_server.add_server_args(ap)
    ap.add_argument("--fault-rate", type=float, default=0.005,
                    help="probability that a reset or act reply misbehaves (default 0.005)")
    ap.add_argument("--chaos-seed", type=int, default=1, help="seed of the misbehaviours")
    ap.add_argument("--late-s", type=float, default=2.0,
                    help="delay of a late reply, s (default 2; past the client's timeout_s)")
    ap.add_argument("--fault-log", required=True, help="JSON-lines log of every reply's fate")
    args = ap.parse_args()
    if not 0.0 <= args.fault_rate <= 1.0:
        print(f"chaos_policy_server: --fault-rate {args.fault_rate}: expected 0..1",
              file=sys.stderr)
        return 2
    if not args.late_s > 0.0:
        print(f"chaos_policy_server: --late-s {args.late_s}: expected > 0", file=sys.stderr)
        return 2
    policy, why = policy_server.resolve_policy(args)
    if why:
        print(f"chaos_policy_server: {why}", file=sys.stderr)
        return 2

    ctx = zmq.Context()
    sock = ctx.socket(zmq.ROUTER)
    sock.setsockopt(zmq.LINGER, 0)
    try:
        sock.bind(args.bind)
    except zmq.ZMQError as e:
        print(f"chaos_policy_server: --bind {args.bind}: {e}", file=sys.stderr)
        return 2
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    log = open(args.fault_log, "a", buffering=1)
    pid = os.getpid()
    print(f"chaos_policy_server: {policy} on {args.bind}, fault rate {args.fault_rate}",
          flush=True)

    episodes = {}  # episode id -> (seed, policy, requests so far)
    pending = []  # heap of (due time, sequence, frames)
    sequence = 0
    poller = zmq.Poller()
    poller.register(sock, zmq.POLLIN)
    try:
        while True:
            now = time.monotonic()
            while pending and pending[0][0] <= now:
                sock.send_multipart(heapq.heappop(pending)[2])
            wait_ms = 200 if not pending else max(0, int(1000 * (pending[0][0] - now)) + 1)
            if not poller.poll(wait_ms):
                continue
            frames = sock.recv_multipart()
            ident, payload = frames[:-1], frames[-1]
            op, eid, seed, step, fault = "?", None, None, None, None
            try:
                req = msgpack.unpackb(payload, raw=False)
                op, eid = req["op"], req["episode"]
                if op == "reset":
                    seed = int(req["seed"])
                    if req.get("protocol") != policy_server.PROTOCOL:
                        raise ValueError(f"protocol {req.get('protocol')}")
                    episodes[eid] = [seed, policy_server.make_policy(policy, {}, req), 0]
                    while len(episodes) > 1000:
                        episodes.pop(next(iter(episodes)))
                    reply = {"ok": True}
                elif op == "act":
                    if eid not in episodes:
                        raise ValueError(f"unknown episode {eid} (no reset)")
                    seed, pol, _ = episodes[eid]
                    actions = np.asarray(pol.act(policy_server.decode_arrays(req["obs"])),
                                         dtype=np.float64)
                    reply = {"actions": policy_server.encode_array(actions)}
                elif op == "close":
                    if eid in episodes:
                        seed = episodes.pop(eid)[0]
                    reply = {"ok": True}
                else:
                    raise ValueError(f"unknown op '{op}'")
                if op in ("reset", "act") and eid in episodes:
                    step = episodes[eid][2]
                    episodes[eid][2] += 1
                    fault, h = draw(args.chaos_seed, seed, step, op, args.fault_rate)
            except Exception as e:  # the client gets the reason; the server goes on
                reply = {"error": f"{type(e).__name__}: {e}"}
            log.write(json.dumps({"pid": pid, "op": op, "episode": eid, "seed": seed,
                                  "step": step, "fault": fault,
                                  "error": reply.get("error")}) + "\n")
            if fault == "no_reply":
                continue
            if fault == "garbage":
                body = b"\xc1" + hashlib.sha256(payload).digest()  # 0xc1: never used in msgpack
            elif fault == "wrong_shape":
                rows = reply["actions"]
                a = np.frombuffer(rows["data"], dtype=rows["dtype"]).reshape(rows["shape"])
                bad = a[:, :12] if h[16] % 2 else a.reshape(-1)
                body = msgpack.packb({"actions": policy_server.encode_array(bad)},
                                     use_bin_type=True)
            elif fault == "nan":
                rows = reply["actions"]
                a = np.frombuffer(rows["data"], dtype=rows["dtype"]).reshape(rows["shape"]).copy()
                a[h[17] % a.shape[0], h[18] % a.shape[1]] = np.nan if h[19] % 2 else np.inf
                body = msgpack.packb({"actions": policy_server.encode_array(a)},
                                     use_bin_type=True)
            elif fault == "oversized":
                body = msgpack.packb({"ok": True, "pad": bytes(OVERSIZED_BYTES)},
                                     use_bin_type=True)
            elif fault == "error":
                body = msgpack.packb({"error": b"model \xff\xfe crashed"}, use_bin_type=False)
            else:
                body = msgpack.packb(reply, use_bin_type=True)
            out = ident + [body]
            if fault in ("late", "late_in_time"):
                delay = args.late_s if fault == "late" else args.late_s / 5.0
                sequence += 1
                heapq.heappush(pending, (time.monotonic() + delay, sequence, out))
            else:
                sock.send_multipart(out)
    except KeyboardInterrupt:
        pass
    finally:
        log.close()
        sock.close(0)
        ctx.term()
    return 0


if __name__ == "__main__":
    sys.exit(main())
