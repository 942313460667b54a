#!/usr/bin/env python3
"""An independent SCR client, in the style of gym_torcs' snakeoil3_gym, against the real
`cpsdrive scr-server` program: identification with snakeoil's 19 custom angles, state parsing
as snakeoil does it, its drive_example policy (steer = angle*10/pi - trackPos*0.10), and the
***shutdown*** at --max-steps. Standard library only.

usage: scr_snakeoil_client.py <path to cpsdrive> [steps]
Exit 0 when every check passes; otherwise a message naming the failed check and exit 1.
"""
import math
import signal
import socket
import subprocess
import sys

STEPS = 400
# snakeoil3_gym's init angles (degrees, negative = left).
ANGLES = "-45 -19 -12 -7 -4 -2.5 -1.7 -1 -.5 0 .5 1 1.7 2.5 4 7 12 19 45"
GROUPS = ["angle", "curLapTime", "damage", "distFromStart", "distRaced", "fuel", "gear",
          "lastLapTime", "opponents", "racePos", "rpm", "speedX", "speedY", "speedZ", "track",
          "trackPos", "wheelSpinVel", "z", "focus"]


def fail(msg):
    print("FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def destringify(s):
    # snakeoil's destringify: a number, or a list of numbers.
    if not s:
        return s
    if isinstance(s, str):
        try:
            return float(s)
        except ValueError:
            return s
    if isinstance(s, list):
        if len(s) < 2:
            return destringify(s[0])
        return [destringify(i) for i in s]
    return s


def parse_server_str(server_string):
    # snakeoil3_gym ServerState.parse_server_str: drop the trailing NUL, split on ')('.
    servstr = server_string.strip()[:-1]
    sslisted = servstr.strip().lstrip('(').rstrip(')').split(')(')
    d, order = {}, []
    for i in sslisted:
        w = i.split(' ')
        d[w[0]] = destringify(w[1:])
        order.append(w[0])
    return d, order


def action_str(d):
    # snakeoil3_gym DriverAction.__repr__: floats as %.3f, lists joined by spaces.
    out = ""
    for k, v in d.items():
        out += '(' + k + ' '
        out += ' '.join(str(x) for x in v) if isinstance(v, list) else '%.3f' % v
        out += ')'
    return out


def drive_example(S, R):
    # snakeoil3_gym's drive_example, unchanged but for the target speed.
    target_speed = 100
    R['steer'] = S['angle'] * 10 / math.pi
    R['steer'] -= S['trackPos'] * .10
    if S['speedX'] < target_speed - (R['steer'] * 50):
        R['accel'] += .01
    else:
        R['accel'] -= .01
    if S['speedX'] < 10:
        R['accel'] += 1 / (S['speedX'] + .1)
    if ((S['wheelSpinVel'][2] + S['wheelSpinVel'][3]) -
            (S['wheelSpinVel'][0] + S['wheelSpinVel'][1]) > 5):
        R['accel'] -= .2
    R['accel'] = min(max(R['accel'], 0.0), 1.0)
    R['gear'] = 1
    for kmh, gear in ((50, 2), (80, 3), (110, 4), (140, 5), (170, 6)):
        if S['speedX'] > kmh:
            R['gear'] = gear


def main():
    if len(sys.argv) < 2:
        fail("usage: scr_snakeoil_client.py <cpsdrive> [steps]")
    steps = int(sys.argv[2]) if len(sys.argv) > 2 else STEPS
    server = subprocess.Popen(
        [sys.argv[1], "scr-server", "--port", "0", "--bind", "127.0.0.1", "--max-steps",
         str(steps), "--timeout-ms", "200", "--quiet"],
        stdout=subprocess.PIPE, text=True)
    try:
        line = server.stdout.readline().strip()
        if not line.startswith("listening on "):
            fail("expected 'listening on <addr>:<port>' on stdout, got %r" % line)
        port = int(line.rsplit(":", 1)[1])
        if not 0 < port < 65536:
            fail("bad port in %r" % line)
        run_client(port, steps)
        rc = server.wait(timeout=10)
        if rc != 0:
            fail("cpsdrive scr-server exited with %d after ***shutdown***" % rc)
    finally:
        if server.poll() is None:
            server.kill()
            server.wait()
    check_sigterm(sys.argv[1])
    print("ok: %d steps driven, shutdown received, server exited 0; SIGTERM: shutdown, exit 0" % steps)


def check_sigterm(cpsdrive):
    """Without --max-steps: SIGTERM must still send ***shutdown*** to the client and exit 0."""
    server = subprocess.Popen([cpsdrive, "scr-server", "--port", "0", "--bind", "127.0.0.1", "--quiet"],
                              stdout=subprocess.PIPE, text=True)
    try:
        port = int(server.stdout.readline().strip().rsplit(":", 1)[1])
        so = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        so.settimeout(2.0)
        so.sendto(b"SCR", ("127.0.0.1", port))  # a bare "SCR" identifies too (default angles)
        if so.recvfrom(1000)[0] != b"***identified***\x00":
            fail("bare SCR not identified")
        for _ in range(5):
            so.recvfrom(1000)
            so.sendto(b"(accel 0.5)(gear 4)", ("127.0.0.1", port))
        server.send_signal(signal.SIGTERM)
        last = None
        try:
            while True:
                last = so.recvfrom(1000)[0]
                if last.startswith(b"***"):
                    break
        except socket.timeout:
            pass
        if last != b"***shutdown***\x00":
            fail("after SIGTERM the last datagram was %r, expected ***shutdown***" % last)
        rc = server.wait(timeout=10)
        if rc != 0:
            fail("exit code %d after SIGTERM" % rc)
    finally:
        if server.poll() is None:
            server.kill()
            server.wait()


def run_client(port, steps):
    so = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    so.settimeout(1.0)
    addr = ("127.0.0.1", port)
    # snakeoil's setup_connection: resend the init every second until identified.
    for _ in range(10):
        so.sendto(("SCR(init %s)" % ANGLES).encode(), addr)
        try:
            data, _ = so.recvfrom(1000)
        except socket.timeout:
            continue
        if data != b"***identified***\x00":
            fail("identification reply %r" % data)
        break
    else:
        fail("never identified")

    R = {'accel': 0.2, 'brake': 0, 'clutch': 0, 'gear': 1, 'steer': 0,
         'focus': [-90, -45, 0, 45, 90], 'meta': 0}
    first = last = None
    states = 0
    while True:
        try:
            data, _ = so.recvfrom(1000)
        except socket.timeout:
            fail("no datagram within 1 s after %d states" % states)
        text = data.decode("utf-8")
        if "***shutdown***" in text:
            if data != b"***shutdown***\x00":
                fail("shutdown message %r" % data)
            break
        if "***" in text:
            fail("unexpected server message %r" % text)
        if not text.endswith("\x00") or len(data) >= 1000:
            fail("state not NUL-terminated or too long (%d bytes)" % len(data))
        S, order = parse_server_str(text)
        if order != GROUPS:
            fail("groups %s" % order)
        if len(S['track']) != 19 or len(S['opponents']) != 36 or len(S['wheelSpinVel']) != 4:
            fail("sensor vector sizes")
        if abs(S['trackPos']) > 1.0 or min(S['track']) < 0:
            fail("left the road at state %d: trackPos %g" % (states, S['trackPos']))
        first = first or S
        last = S
        states += 1
        drive_example(S, R)
        so.sendto(action_str(R).encode(), addr)

    if states != steps:
        fail("%d states before ***shutdown***, expected %d (--max-steps)" % (states, steps))
    if first['distRaced'] != 0.0:
        fail("first distRaced %g, expected 0" % first['distRaced'])
    # At least 15 m/s on average (the car starts at about 126 km/h and aims at 100 km/h).
    min_dist = 15.0 * 0.02 * (steps - 1)
    if last['distRaced'] < min_dist:
        fail("distRaced %g m after %d steps, expected > %g m" % (last['distRaced'], steps, min_dist))
    if not 60.0 < last['speedX'] < 140.0:
        fail("final speedX %g km/h, expected near the 100 km/h target" % last['speedX'])
    if last['gear'] < 2:
        fail("gear %g: the client's gear commands were not applied" % last['gear'])


if __name__ == "__main__":
    main()
