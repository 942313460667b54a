#!/usr/bin/env python3
"""`cpsdrive scr-server --json` end to end: with --json the "listening on" line moves to stderr and,
after ***shutdown*** at --max-steps, stdout holds exactly one JSON document with the end-of-run
counters. A plain UDP client drives it (standard library only).

usage: scr_server_json.py <path to cpsdrive>
Exit 0 when every check passes; otherwise a message naming the failed check and exit 1.
"""
import json
import socket
import subprocess
import sys

STEPS = 30


def fail(msg):
    print("FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def main():
    if len(sys.argv) != 2:
        fail("usage: scr_server_json.py <cpsdrive>")
    server = subprocess.Popen(
        [sys.argv[1], "scr-server", "--port", "0", "--bind", "127.0.0.1", "--max-steps", str(STEPS),
         "--timeout-ms", "200", "--quiet", "--json"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = server.stderr.readline().strip()
        if not line.startswith("listening on 127.0.0.1:"):
            fail("expected 'listening on 127.0.0.1:<port>' on stderr, got %r" % line)
        port = int(line.rsplit(":", 1)[1])
        so = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        so.settimeout(5.0)
        so.sendto(b"SCR(init -90 -60 -30 0 30 60 90)", ("127.0.0.1", port))
        if so.recvfrom(1000)[0] != b"***identified***\x00":
            fail("not identified")
        states = 0
        while True:
            data = so.recvfrom(1000)[0]
            if data.startswith(b"***shutdown***"):
                break
            states += 1
            so.sendto(b"(accel 0.6)(brake 0)(gear 1)(steer 0)", ("127.0.0.1", port))
        out, err = server.communicate(timeout=10)
    finally:
        if server.poll() is None:
            server.kill()
            server.wait()
    if server.returncode != 0:
        fail("exit %d after ***shutdown***; stderr: %s" % (server.returncode, err))
    try:
        doc = json.loads(out)  # the whole of stdout: a stray line would not parse
    except ValueError as e:
        fail("stdout is not one JSON document (%s): %r" % (e, out))
    expect = {"command": "scr-server", "port": port, "bind_address": "127.0.0.1", "steps": STEPS,
              "identifications": 1, "restarts": 0, "takeovers": 0}
    for key, value in expect.items():
        if doc.get(key) != value:
            fail("%s: expected %r, got %r in %s" % (key, value, doc.get(key), out))
    for key in ("episode_steps", "timeouts", "ignored_datagrams", "controls_received", "wall_seconds", "steps_per_second"):
        if key not in doc:
            fail("key %s missing in %s" % (key, out))
    if states != STEPS:
        fail("the client saw %d states, expected %d" % (states, STEPS))
    if not 0 < doc["controls_received"] <= STEPS:
        fail("controls_received %r not in 1..%d" % (doc["controls_received"], STEPS))
    print("ok: %d steps, JSON counters %s" % (STEPS, json.dumps(doc, sort_keys=True)))


if __name__ == "__main__":
    main()
