#!/usr/bin/python3
"""Generates the firmware's CAN message set code from the DBC (the single definition of the set).

Usage: gen_can_db.py <dbc> <out_dir>
Writes, into out_dir:
  include/cpsdrive/fw/can_db.h   identifiers, value-table enums, signal/message tables, raw and
                                 physical message structs, their codec declarations, receive traits
  can_db_raw.cpp                 integer-only encode/decode of every message (the firmware's path)
  can_db_phys.cpp                float encode/decode on top of the raw path (the host's path)

Reads the DBC with canmatrix (Debian python3-canmatrix; run with Debian's /usr/bin/python3). The
output depends only on the DBC's content (messages in identifier order, signals in DBC order, exact
decimal arithmetic for the raw limits), so two runs produce identical bytes. Every rule the code
relies on is checked here and reported as "<dbc>: MESSAGE.signal: problem" with exit status 1.
"""
import contextlib
import decimal
import io
import logging
import os
import re
import sys

try:
    # canmatrix prints a line per optional format it cannot load ("xlsx is not supported"): noise here.
    logging.disable(logging.WARNING)
    with contextlib.redirect_stdout(io.StringIO()):
        import canmatrix.formats
    logging.disable(logging.NOTSET)
except ImportError as err:  # an environment problem: say what to install
    sys.exit(f"gen_can_db.py: cannot import canmatrix ({err}); install python3-canmatrix and run "
             "this script with Debian's /usr/bin/python3")

D = decimal.Decimal
E2E_COUNTER_MAX = 14
IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
# Unit -> field-name suffix of the physical structs ("Units are in the names", docs/can-messages.md).
UNIT_SUFFIX = {"m": "_m", "m/s": "_mps", "m/s^2": "_mps2", "rad": "_rad", "rad/s": "_radps",
               "ms": "_ms", "us": "_us", "s": "_s", "deg": "_deg"}


class DbcError(Exception):
    pass


def c_uint_type(bits):
    return "uint8_t" if bits <= 8 else "uint16_t" if bits <= 16 else "uint32_t"


def c_int_type(bits):
    return "int8_t" if bits <= 8 else "int16_t" if bits <= 16 else "int32_t"


def exact_steps(value, offset, factor, where):
    steps = (value - offset) / factor
    if steps != steps.to_integral_value():
        raise DbcError(f"{where}: {value} is not offset + a whole number of factor steps")
    return int(steps)


def c_double(value):
    text = format(value.normalize(), "f")
    return text if "." in text else text + ".0"


class Signal:
    def __init__(self, msg, s):
        self.msg = msg
        self.name = s.name
        where = f"{msg.name}.{s.name}"
        self.where = where
        if not IDENT.match(s.name):
            raise DbcError(f"{where}: the name is not a C identifier")
        self.little = bool(s.is_little_endian)
        self.start = int(s.start_bit) if self.little else int(s.get_startbit(bit_numbering=1))
        self.length = int(s.size)
        self.signed = bool(s.is_signed)
        self.factor = D(str(s.factor))
        self.offset = D(str(s.offset))
        self.min = D(str(s.min))
        self.max = D(str(s.max))
        self.unit = s.unit or ""
        if not 1 <= self.length <= 32:
            raise DbcError(f"{where}: length {self.length} is outside 1..32")
        if self.factor <= 0:
            raise DbcError(f"{where}: factor must be positive")
        if self.min > self.max:
            raise DbcError(f"{where}: min > max")
        self.raw_min = exact_steps(self.min, self.offset, self.factor, where)
        self.raw_max = exact_steps(self.max, self.offset, self.factor, where)
        lo = -(1 << (self.length - 1)) if self.signed else 0
        hi = (1 << (self.length - 1)) - 1 if self.signed else (1 << self.length) - 1
        if self.raw_min < lo or self.raw_max > hi:
            raise DbcError(f"{where}: range [{self.min}, {self.max}] does not fit {self.length} bits")
        values = {int(k): str(v) for k, v in s.values.items()}
        # A single value-table entry beyond max is a sentinel ("not available"), not an enumeration.
        self.none_raw = -1
        self.none_label = None
        self.enum = None
        if len(values) == 1 and next(iter(values)) > self.raw_max:
            self.none_raw, self.none_label = next(iter(values.items()))
            if self.none_raw > hi:
                raise DbcError(f"{where}: the sentinel {self.none_raw} does not fit {self.length} bits")
        elif values:
            for raw, label in values.items():
                if raw < self.raw_min or raw > self.raw_max:
                    raise DbcError(f"{where}: VAL_ {raw} {label} is outside the range")
            self.enum = sorted(values.items())
        obs = s.attributes.get("ObservationIndex")
        self.obs_index = int(obs) if obs is not None else -1
        self.integral = self.factor == 1 and self.offset == 0
        if self.enum is not None and not self.integral:
            raise DbcError(f"{where}: a value table needs factor 1 and offset 0")

    @property
    def raw_type(self):
        return c_int_type(self.length) if self.signed else c_uint_type(self.length)

    @property
    def enum_type(self):
        return f"{self.msg.lname}_{self.name}"

    @property
    def field(self):
        return self.name + ("" if self.enum is not None else UNIT_SUFFIX.get(self.unit, ""))

    @property
    def phys_type(self):
        if self.enum is not None:
            return self.enum_type
        return self.raw_type if self.integral else "float"

    def bits(self):
        if self.little:
            return set(range(self.start, self.start + self.length))
        out, pos = set(), self.start
        for _ in range(self.length):
            out.add(pos)
            pos = pos + 15 if pos % 8 == 0 else pos - 1
        return out


class Message:
    def __init__(self, f):
        self.name = f.name
        self.lname = f.name.lower()
        if not IDENT.match(f.name):
            raise DbcError(f"{f.name}: the name is not a C identifier")
        if f.arbitration_id.extended:
            raise DbcError(f"{f.name}: extended identifiers are not part of the set")
        self.id = int(f.arbitration_id.id)
        if self.id > 0x7FF:
            raise DbcError(f"{f.name}: id {self.id:#x} is not an 11-bit identifier")
        self.dlc = int(f.size)
        if not 0 <= self.dlc <= 8:
            raise DbcError(f"{f.name}: DLC {self.dlc} is not classic CAN")
        if len(f.transmitters) != 1 or f.transmitters[0] not in ("HOST", "ECU"):
            raise DbcError(f"{f.name}: the sender must be HOST or ECU, got {f.transmitters}")
        self.sender = f.transmitters[0]
        self.cycle_ms = int(f.attributes.get("GenMsgCycleTime", 0))
        self.data_id = int(f.attributes.get("E2EDataID", 0))
        self.e2e = self.data_id != 0
        self.signals = [Signal(self, s) for s in f.signals]
        if not self.signals:
            raise DbcError(f"{f.name}: no signals")
        used = set()
        names = set()
        for s in self.signals:
            b = s.bits()
            if max(b) >= self.dlc * 8:
                raise DbcError(f"{s.where}: bits beyond the DLC of {self.dlc}")
            if used & b:
                raise DbcError(f"{s.where}: overlaps another signal")
            if s.name in names:
                raise DbcError(f"{s.where}: duplicate signal name")
            used |= b
            names.add(s.name)
        if self.e2e:
            crc, counter = self.signals[0], self.signals[1] if len(self.signals) > 1 else None
            if crc.name != "crc" or crc.start != 0 or crc.length != 8 or not crc.little:
                raise DbcError(f"{f.name}: an E2E message starts with crc at bits 0..7")
            if (counter is None or counter.name != "alive_counter" or counter.start != 8 or
                    counter.length != 4 or counter.raw_max != E2E_COUNTER_MAX):
                raise DbcError(f"{f.name}: an E2E message has alive_counter 0..14 at bits 8..11")
        # The crc is a property of the frame (computed on encode, checked by the E2E receiver).
        self.payload = [s for s in self.signals if not (self.e2e and s.name == "crc")]


def load(path):
    db = canmatrix.formats.loadp_flat(path)
    if db is None:
        raise DbcError("canmatrix could not read the file")
    messages = sorted((Message(f) for f in db.frames), key=lambda m: m.id)
    seen = {}
    for m in messages:
        if m.id in seen:
            raise DbcError(f"{m.name}: id {m.id:#x} also used by {seen[m.id]}")
        seen[m.id] = m.name
    bitrate = int(db.attributes.get("Baudrate", 500000))
    obs = sorted((s.obs_index, m, s) for m in messages for s in m.signals if s.obs_index >= 0)
    for i, (index, m, s) in enumerate(obs):
        if index != i:
            raise DbcError(f"{s.where}: ObservationIndex {index}, expected {i} (indices are 0..n-1, once each)")
    return messages, bitrate, [(m, s) for _, m, s in obs]


# ---------------------------------------------------------------- header

def header(dbc_name, messages, bitrate, obs):
    o = []
    w = o.append
    w(f"// GENERATED from {dbc_name} by firmware/can/gen_can_db.py at build time: do not edit, edit the DBC.")
    w("// The vehicle CAN message set: identifiers, value tables, the signal and message tables the generic")
    w("// codec runs on, and per message a raw struct (integers as on the wire: the firmware's float-free")
    w("// path) and a physical struct (SI units in the field names: the host's path). Freestanding.")
    w("#pragma once")
    w("")
    w("#include <stddef.h>")
    w("#include <stdint.h>")
    w("")
    w('#include "cpsdrive/fw/can_desc.h"')
    w("")
    w("namespace cpsdrive::fw {")
    w("")
    w(f"inline constexpr uint32_t can_bitrate_bps = {bitrate};")
    w("")
    w("// ---------------------------------------------------------------- identifiers (lower = higher priority)")
    for m in messages:
        w(f"inline constexpr uint32_t msg_id_{m.lname} = 0x{m.id:03X};  // {m.sender} -> "
          f"{'ECU' if m.sender == 'HOST' else 'HOST'}")
    w("")
    w("// Position of each message in message_table.")
    for i, m in enumerate(messages):
        w(f"inline constexpr size_t msg_index_{m.lname} = {i};")
    w("")
    w("// Position of each signal in signal_table.")
    k = 0
    for m in messages:
        for s in m.signals:
            w(f"inline constexpr size_t sig_{m.lname}_{s.name} = {k};")
            k += 1
    w("")
    w("// ---------------------------------------------------------------- value tables (DBC VAL_)")
    for m in messages:
        for s in m.signals:
            if s.enum is None:
                continue
            items = ", ".join(f"{label_ident(label)} = {raw}" for raw, label in s.enum)
            w(f"enum class {s.enum_type} : {s.raw_type} {{ {items} }};")
            w(f"inline constexpr size_t {s.enum_type}_count = {len(s.enum)};")
    w("")
    w("// ---------------------------------------------------------------- tables")
    w("// clang-format off")
    w("inline constexpr signal_desc signal_table[] = {")
    for m in messages:
        w(f"  // {m.name} 0x{m.id:03X}")
        for s in m.signals:
            order = "byte_order::intel" if s.little else "byte_order::motorola"
            w(f'  {{"{s.name}", msg_id_{m.lname}, {s.start}, {s.length}, {order}, {str(s.signed).lower()}, '
              f'{c_double(s.factor)}, {c_double(s.offset)}, {c_double(s.min)}, {c_double(s.max)}, "{s.unit}", '
              f'{s.none_raw}, {s.raw_min}, {s.raw_max}, {s.obs_index}}},')
    w("};")
    w("")
    w("inline constexpr message_desc message_table[] = {")
    first = 0
    for m in messages:
        node = "node::host" if m.sender == "HOST" else "node::ecu"
        w(f'  {{"{m.name}", msg_id_{m.lname}, {m.dlc}, {m.cycle_ms}, {node}, {str(m.e2e).lower()}, '
          f'{m.data_id}, {first}, {len(m.signals)}}},')
        first += len(m.signals)
    w("};")
    w("// clang-format on")
    w("")
    w(f"inline constexpr size_t signal_count = {first};")
    w(f"inline constexpr size_t message_count = {len(messages)};")
    w(f"inline constexpr size_t max_signals_per_message = {max(len(m.signals) for m in messages)};")
    w("")
    w("// The observation the accelerator reads (DBC signal attribute ObservationIndex): signal_table")
    w("// positions in observation order.")
    w(f"inline constexpr size_t observation_signal_count = {len(obs)};")
    w("inline constexpr size_t observation_signals[] = {")
    for m, s in obs:
        w(f"    sig_{m.lname}_{s.name},  // {s.obs_index}: {m.name}.{s.name}")
    if not obs:
        w("    0,  // no observation in this DBC (C++ has no empty arrays): never read")
    w("};")
    w("")
    w("// ---------------------------------------------------------------- raw messages (wire integers)")
    for m in messages:
        w(f"struct {m.lname}_raw {{")
        for s in m.payload:
            note = f"  // sentinel {s.none_raw} = {s.none_label}" if s.none_raw >= 0 else ""
            w(f"  {s.raw_type} {s.name};  // raw {s.raw_min}..{s.raw_max}{note}")
        w("};")
    w("")
    w("// ---------------------------------------------------------------- physical messages")
    for m in messages:
        w(f"struct {m.lname} {{")
        for s in m.payload:
            if s.none_raw >= 0:
                w(f"  bool {label_ident(s.none_label)};  // {s.name} sent as {s.none_raw}; decode sets "
                  f"{s.field} to its max")
            unit = f" {s.unit}" if s.unit else ""
            rng = f"{s.min}..{s.max}{unit}"
            w(f"  {s.phys_type} {s.field};  // {rng}")
        w("};")
    w("")
    w("// ---------------------------------------------------------------- codec")
    w("// encode_*: range-checks every field (a failed encode leaves *frame untouched), packs, and for")
    w("// E2E messages writes the alive counter and the CRC. decode_*: checks id, DLC and every raw range")
    w("// (not the E2E state: use receive() of can_rx.h for that); *msg is untouched on failure.")
    for m in messages:
        w(f"codec_status encode_{m.lname}_raw(const {m.lname}_raw& msg, can_frame* frame);")
        w(f"codec_status decode_{m.lname}_raw(const can_frame& frame, {m.lname}_raw* msg);")
        w(f"codec_status encode_{m.lname}(const {m.lname}& msg, can_frame* frame);")
        w(f"codec_status decode_{m.lname}(const can_frame& frame, {m.lname}* msg);")
    w("")
    w("// Which message a struct is (receive() of can_rx.h dispatches on it).")
    for m in messages:
        for suffix in ("_raw", ""):
            w(f"template <>")
            w(f"struct message_traits<{m.lname}{suffix}> {{")
            w(f"  static constexpr size_t index = msg_index_{m.lname};")
            w(f"  static codec_status decode(const can_frame& f, {m.lname}{suffix}* m) "
              f"{{ return decode_{m.lname}{suffix}(f, m); }}")
            w(f"  static codec_status encode(const {m.lname}{suffix}& m, can_frame* f) "
              f"{{ return encode_{m.lname}{suffix}(m, f); }}")
            w("};")
    w("")
    w("}  // namespace cpsdrive::fw")
    return "\n".join(o) + "\n"


def label_ident(label):
    ident = re.sub(r"[^A-Za-z0-9_]", "_", label).lower()
    return ident if IDENT.match(ident) else "v_" + ident


# ---------------------------------------------------------------- raw codec

def raw_source(messages):
    o = []
    w = o.append
    w("// GENERATED by firmware/can/gen_can_db.py from the DBC: do not edit. Integer-only encode/decode of")
    w("// every message (no floating point: the rv32 firmware packs and checks frames with this).")
    w('#include "cpsdrive/fw/can_db.h"')
    w("")
    w("namespace cpsdrive::fw {")
    for m in messages:
        n = m.lname
        w("")
        w(f"codec_status encode_{n}_raw(const {n}_raw& msg, can_frame* frame) {{")
        w("  if (frame == nullptr) return codec_status::null_pointer;")
        for s in m.payload:
            w(f"  if (!signal_raw_valid(signal_table[sig_{n}_{s.name}], msg.{s.name})) "
              "return codec_status::out_of_range;")
        w("  can_frame out{};")
        w(f"  out.id = msg_id_{n};")
        w(f"  out.dlc = {m.dlc};")
        for s in m.payload:
            value = (f"static_cast<uint64_t>(static_cast<int64_t>(msg.{s.name}))" if s.signed
                     else f"static_cast<uint64_t>(msg.{s.name})")
            w(f"  pack_raw(signal_table[sig_{n}_{s.name}], {value}, out.data);")
        if m.e2e:
            w(f"  if (!e2e_protect(&out, message_table[msg_index_{n}].data_id, msg.alive_counter)) "
              "return codec_status::out_of_range;")
        w("  *frame = out;")
        w("  return codec_status::ok;")
        w("}")
        w("")
        w(f"codec_status decode_{n}_raw(const can_frame& frame, {n}_raw* msg) {{")
        w("  if (msg == nullptr) return codec_status::null_pointer;")
        w(f"  if (frame.id != msg_id_{n}) return codec_status::wrong_id;")
        w(f"  if (frame.dlc != {m.dlc}) return codec_status::wrong_dlc;")
        w(f"  {n}_raw out{{}};")
        for s in m.payload:
            w("  {")
            w(f"    const signal_desc& sig = signal_table[sig_{n}_{s.name}];")
            w("    const int64_t raw = unpack_raw(sig, frame.data);")
            w("    if (!signal_raw_valid(sig, raw)) return codec_status::raw_out_of_range;")
            w(f"    out.{s.name} = static_cast<{s.raw_type}>(raw);")
            w("  }")
        w("  *msg = out;")
        w("  return codec_status::ok;")
        w("}")
    w("")
    w("}  // namespace cpsdrive::fw")
    return "\n".join(o) + "\n"


# ---------------------------------------------------------------- physical codec

def phys_source(messages):
    o = []
    w = o.append
    w("// GENERATED by firmware/can/gen_can_db.py from the DBC: do not edit. Physical (float) encode/decode")
    w("// of every message, on top of the raw path: scale and round, then encode_*_raw; decode_*_raw, then")
    w("// scale. The host uses these; the firmware needs only can_db_raw.cpp.")
    w('#include "cpsdrive/fw/can_db.h"')
    w("")
    w("namespace cpsdrive::fw {")
    for m in messages:
        n = m.lname
        w("")
        w(f"codec_status encode_{n}(const {n}& msg, can_frame* frame) {{")
        w("  if (frame == nullptr) return codec_status::null_pointer;")
        w(f"  {n}_raw raw{{}};")
        scaled = [s for s in m.payload if not s.integral]
        if scaled:
            w("  int64_t scaled = 0;")
            w("  codec_status st = codec_status::ok;")
        for s in m.payload:
            if s.enum is not None:
                w(f"  raw.{s.name} = static_cast<{s.raw_type}>(msg.{s.field});")
            elif s.integral:
                w(f"  raw.{s.name} = msg.{s.field};")
            else:
                indent = "  "
                if s.none_raw >= 0:
                    w(f"  if (msg.{label_ident(s.none_label)}) {{")
                    w(f"    raw.{s.name} = {s.none_raw};")
                    w("  } else {")
                    indent = "    "
                w(f"{indent}st = signal_phys_to_raw(signal_table[sig_{n}_{s.name}], msg.{s.field}, false, &scaled);")
                w(f"{indent}if (st != codec_status::ok) return st;")
                w(f"{indent}raw.{s.name} = static_cast<{s.raw_type}>(scaled);")
                if s.none_raw >= 0:
                    w("  }")
        w(f"  return encode_{n}_raw(raw, frame);")
        w("}")
        w("")
        w(f"codec_status decode_{n}(const can_frame& frame, {n}* msg) {{")
        w("  if (msg == nullptr) return codec_status::null_pointer;")
        w(f"  {n}_raw raw{{}};")
        w(f"  const codec_status st = decode_{n}_raw(frame, &raw);")
        w("  if (st != codec_status::ok) return st;")
        w(f"  {n} out{{}};")
        for s in m.payload:
            sig = f"signal_table[sig_{n}_{s.name}]"
            if s.enum is not None:
                w(f"  out.{s.field} = static_cast<{s.enum_type}>(raw.{s.name});")
            elif s.integral:
                w(f"  out.{s.field} = raw.{s.name};")
            elif s.none_raw >= 0:
                flag = label_ident(s.none_label)
                w(f"  out.{flag} = raw.{s.name} == {s.none_raw};")
                w(f"  out.{s.field} = static_cast<float>(out.{flag} ? {sig}.max : signal_raw_to_phys({sig}, raw.{s.name}));")
            else:
                w(f"  out.{s.field} = static_cast<float>(signal_raw_to_phys({sig}, raw.{s.name}));")
        w("  *msg = out;")
        w("  return codec_status::ok;")
        w("}")
    w("")
    w("}  // namespace cpsdrive::fw")
    return "\n".join(o) + "\n"


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    dbc, out_dir = sys.argv[1], sys.argv[2]
    try:
        messages, bitrate, obs = load(dbc)
    except DbcError as e:
        print(f"{dbc}: {e}", file=sys.stderr)
        return 1
    name = os.path.basename(dbc)
    write(os.path.join(out_dir, "include", "cpsdrive", "fw", "can_db.h"),
                     header(name, messages, bitrate, obs))
    write(os.path.join(out_dir, "can_db_raw.cpp"), raw_source(messages))
    write(os.path.join(out_dir, "can_db_phys.cpp"), phys_source(messages))
    return 0


if __name__ == "__main__":
    sys.exit(main())
