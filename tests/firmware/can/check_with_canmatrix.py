#!/usr/bin/python3
"""Independent check of the cpsdrive CAN codec with canmatrix (Debian python3-canmatrix 0.9.5).

Runs the encode_examples tool, loads firmware/can/cpsdrive.dbc with canmatrix, decodes every frame
the tool printed and compares each physical value with the one the frame was encoded from
(tolerance: half a resolution step). Also recomputes the E2E CRC of protected frames (CRC-8 poly
0x1D, init 0, over DataID low, DataID high, bytes 1..7; DataID from the DBC's E2EDataID attribute)
and requires every DBC message to appear at least once. Exit status 0 = all consistent.

Usage: check_with_canmatrix.py <dbc> <encode_examples> [tool arguments...]
Must run under Debian's /usr/bin/python3 (the pyenv python3 first on PATH does not see python3-*).
"""
import subprocess
import sys

try:
    import canmatrix
    import canmatrix.formats
except ImportError as err:  # pragma: no cover - environment problem, reported clearly
    sys.exit(f"cannot import canmatrix ({err}); install python3-canmatrix and run with /usr/bin/python3")


def crc8_profile1(data):
    crc = 0
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1D) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
    return crc


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    dbc_path, tool = sys.argv[1], sys.argv[2]
    db = canmatrix.formats.loadp_flat(dbc_path)
    output = subprocess.run([tool] + sys.argv[3:], check=True, capture_output=True, text=True).stdout
    errors = []
    seen = set()
    checked = 0
    for line in output.splitlines():
        fields = line.split()
        frame_id_text, data_text = fields[0].split("#")
        frame_id = int(frame_id_text, 16)
        data = bytes.fromhex(data_text)
        expected = dict(item.split("=", 1) for item in fields[1:])
        frame = db.frame_by_id(canmatrix.ArbitrationId(frame_id))
        if frame is None:
            errors.append(f"{frame_id_text}: not in the DBC")
            continue
        seen.add(frame.name)
        if len(data) != frame.size:
            errors.append(f"{frame.name}: {len(data)} bytes, DBC DLC {frame.size}")
            continue
        decoded = frame.decode(data)
        names = {s.name for s in frame.signals}
        if set(expected) != names:
            errors.append(f"{frame.name}: printed {sorted(expected)} but the DBC has {sorted(names)}")
        for name, want_text in expected.items():
            if name not in decoded:
                errors.append(f"{frame.name}.{name}: not decoded by canmatrix")
                continue
            sig = decoded[name]
            factor = float(sig.signal.factor)
            if want_text == "NONE":
                ok = sig.signal.values.get(int(sig.raw_value)) is not None and float(sig.raw_value) > float(
                    (sig.signal.max - sig.signal.offset) / sig.signal.factor)
                got = f"raw {sig.raw_value} ({sig.signal.values.get(int(sig.raw_value))})"
            else:
                got_value = float(sig.phys_value)
                ok = abs(got_value - float(want_text)) <= factor / 2 + 1e-6 * max(1.0, abs(got_value))
                got = repr(got_value)
            checked += 1
            if not ok:
                errors.append(f"MISMATCH {frame.name}.{name}: encoded {want_text}, canmatrix decodes {got}")
        data_id = frame.attributes.get("E2EDataID")
        if data_id is not None:
            data_id = int(data_id)
            crc = crc8_profile1(bytes([data_id & 0xFF, data_id >> 8]) + data[1:])
            if crc != data[0]:
                errors.append(f"MISMATCH {frame.name}: CRC byte {data[0]:#04x}, recomputed {crc:#04x}")
            if data[1] & 0x0F == 0x0F:
                errors.append(f"{frame.name}: alive counter 15 is invalid")
    missing = sorted({f.name for f in db.frames} - seen)
    if missing:
        errors.append(f"no example frame for {missing}")
    for e in errors:
        print(e)
    print(f"{checked} signal values in {len(output.splitlines())} frames checked, {len(errors)} problems")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
