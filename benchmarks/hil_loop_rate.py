"""Benchmark: achieved read/write loop rate per transport against the Inspire emulator, beside
the transport's theoretical limit (issue 7).

One cycle is what the station's hand driver does per period (``InspireHandDriverSystem``):
write ANGLE_SET (``InspireHand.set_angles`` with a target that changes every cycle, inside the
joint limits) and poll (``InspireHand.read_state``: ANGLE_ACT, FORCE_ACT, ERROR, STATUS). For
each transport an ``InspireEmulator`` serves only that link; ``--cycles`` cycles run back to
back and the wall clock (``time.perf_counter``) gives the achieved cycles per second, the median
and p95 cycle time; a cycle whose transaction raises ``HandCommError`` counts as a failure
(retries 0).

The theoretical limit is computed from the bytes of one cycle: the requests as the emulator
logged them (``FrameRecord.raw``, frame log cleared before that cycle) and the replies those
requests get, built with ``inspire_protocol``'s encoders (or the Modbus reply formats):

* serial (RS485 register protocol) and Modbus RTU: 10 bits per byte (8N1) at 115200 baud
  (reference §1.4, S1 §2.2, SDK S2), request and reply in turn on the half-duplex line; Modbus
  RTU adds the 3.5-character inter-frame silence per frame;
* CAN 2.0B at 1 Mbit/s (reference §1.4, S1 §2.3): every request and reply frame of the cycle on
  the one bus, an extended data frame with n data bytes being 67 + 8n bits nominal (no stuff
  bits) and 67 + 8n + floor((54 + 8n - 1) / 4) with worst-case bit stuffing;
* Modbus TCP: the wire is not the limit; the bytes are printed and the table says n/a (a
  100 Mbit/s Ethernet figure is printed below it, labelled).

The limit ignores the device's processing and turnaround time: a real hand is far slower
(~6 ms per RS485 read transaction at 115200, ~98 Hz FORCE_ACT reads over Modbus RTU; reference
§1.4 "Observed loop rates"). The emulator's pseudo-terminals carry bytes at memory speed, not at
the configured baud rate, and its CAN bus is python-can's in-process ``virtual`` interface, so
achieved rates can exceed the line's limit; they measure the driver and emulator software.
Modbus RTU is the exception that looks like the rule: pymodbus's serial client waits for a reply
by polling with ``time.sleep(max(4 character times, 1 ms))`` until two polls see the same byte
count (pymodbus 3.16 ``client/serial.py``, ``_wait_for_data``), so each transaction costs a few
milliseconds whatever the line; that this lands near the 115200-baud limit is a coincidence.
The machine the figures come from may be shared: the machine line prints the load average.

Usage: .venv/bin/python benchmarks/hil_loop_rate.py [--cycles 300]
       [--transports serial,modbus-rtu,modbus-tcp,can] [--timeout-s 0.1]
"""

import argparse
import dataclasses as dc
import math
import os
import platform
import sys
import time

import numpy as np

from omnidex_drake.hands.spec import load_hand_spec
from omnidex_drake.hardware.inspire_emulator import (
    TRANSPORTS,
    FrameRecord,
    InspireEmulator,
    InspireEmulatorConfig,
)
from omnidex_drake.hardware.inspire_protocol import (
    CMD_READ,
    FC_READ_HOLDING,
    FC_WRITE_MULTIPLE,
    FC_WRITE_SINGLE,
    decode_serial_frame,
    encode_read_reply,
    encode_rtu_frame,
    encode_write_ack,
)
from omnidex_drake.hardware.inspire_transports import HandCommError, InspireHand, make_transport

# ---- line parameters (reference shared/reference/models_and_hardware.md §1.4) -----------------

SERIAL_BAUD = 115200
"""RS485 register protocol: 115200 bps 8N1 (§1.4, S1 §2.2); Modbus RTU: 115200 as in the vendor
SDK's ``ModbusSerialClient(..., baudrate=115200)`` (§1.4, S2)."""

BITS_PER_BYTE_8N1 = 10
"""Start bit, 8 data bits, stop bit."""

RTU_GAP_CHARS = 3.5
"""Modbus RTU frames are separated by at least 3.5 character times of silence."""

RTU_GAP_FIXED_S = 1.75e-3
"""The Modbus serial-line guide (V1.02 §2.5.1.1) recommends a fixed t3.5 of 1.75 ms above
19200 baud; printed as the conservative RTU figure (the 3.5-character gap is 0.30 ms)."""

CAN_BITRATE = 1_000_000
"""The hand's default CAN bit rate, 1 Mbit/s (§1.4, S1 §2.3)."""

# CAN 2.0B extended data frame, fields in bits: SOF 1, arbitration 32 (11-bit base ID, SRR, IDE,
# 18-bit ID extension, RTR), control 6 (r1, r0, DLC), data 8n, CRC 16 (15 + delimiter), ACK 2
# (slot + delimiter), EOF 7, interframe space 3.
CAN_EXT_FIXED_BITS = 1 + 32 + 6 + 16 + 2 + 7 + 3
"""67 bits besides the data."""
CAN_EXT_STUFFABLE_FIXED_BITS = 1 + 32 + 6 + 15
"""Bit stuffing applies from SOF to the end of the CRC sequence: 54 bits besides the data."""

ETHERNET_BITRATE = 100_000_000
"""An assumed 100 Mbit/s Ethernet link for the labelled Modbus TCP figure (the hand's port speed
is not in the reference)."""
ETHERNET_OVERHEAD_BYTES = 8 + 14 + 20 + 20 + 4 + 12
"""Per TCP segment: preamble + SFD 8, MAC header 14, IPv4 20, TCP 20 (no options), FCS 4,
inter-frame gap 12; every Modbus ADU here (>= 12 bytes) exceeds the 6-byte minimum payload
padding, and ACK-only segments are not counted (delayed ACKs ride on the replies)."""

MODBUS_MBAP_BYTES = 7
"""Transaction id 2, protocol id 2, length 2, unit id 1."""


def can_frame_bits(*, data_bytes: int, worst_case_stuffing: bool) -> int:
    """Bits of one CAN 2.0B extended data frame with ``data_bytes`` data bytes, including the
    3-bit interframe space; with worst-case stuffing (one stuff bit per 4 bits after the first,
    over the stuffable part) or nominal (none)."""
    bits = CAN_EXT_FIXED_BITS + 8 * data_bytes
    if worst_case_stuffing:
        bits += (CAN_EXT_STUFFABLE_FIXED_BITS + 8 * data_bytes - 1) // 4
    return bits


# ---- the bytes of one cycle -------------------------------------------------------------------


@dc.dataclass(frozen=True, kw_only=True)
class WireCycle:
    """What one cycle puts on the wire."""

    # Request bytes (as logged; CAN: data bytes only) and reply bytes (CAN: data bytes only).
    request_bytes: int
    reply_bytes: int
    # Request frames and reply frames.
    request_frames: int
    reply_frames: int
    # Bits on the wire per cycle (the table's figure) and a second, conservative figure
    # (CAN: worst-case stuffing; Modbus RTU: the fixed 1.75 ms gap; else the same).
    bits: float
    bits_conservative: float
    # Bits per second of the line (0: the wire is not the limit, Modbus TCP).
    bitrate: float
    # One line on how the figure was computed.
    how: str

    @property
    def total_bytes(self) -> int:
        return self.request_bytes + self.reply_bytes

    @property
    def frames(self) -> int:
        return self.request_frames + self.reply_frames

    def max_cycles_per_s(self, *, conservative: bool = False) -> float:
        bits = self.bits_conservative if conservative else self.bits
        return self.bitrate / bits if self.bitrate else math.nan


def _modbus_reply_pdu(pdu: bytes) -> bytes:
    """The PDU of the reply to a Modbus request PDU (holding-register read, write single,
    write multiple), as the Modbus application protocol defines it."""
    fc = pdu[0]
    if fc == FC_READ_HOLDING:
        count = int.from_bytes(pdu[3:5], "big")
        return bytes([fc, 2 * count]) + bytes(2 * count)
    if fc == FC_WRITE_SINGLE:
        return pdu[:5]  # the echo of the request
    if fc == FC_WRITE_MULTIPLE:
        return pdu[:5]  # function code, start address, register count
    raise ValueError(f"unexpected Modbus function 0x{fc:02X}")


def wire_cycle(*, transport: str, frames: list[FrameRecord], hand_id: int) -> WireCycle:
    """The wire bytes, frames and bits of one cycle whose requests the emulator logged."""
    raws = [f.raw for f in frames]
    if transport == "serial":
        replies = []
        for raw in raws:
            frame = decode_serial_frame(frame=raw, reply=False)
            if frame.command == CMD_READ:
                data = bytes(frame.payload[0])  # the reply carries the bytes asked for
                replies.append(encode_read_reply(hand_id=hand_id, address=frame.address, data=data))
            else:
                replies.append(encode_write_ack(hand_id=hand_id, address=frame.address))
        req, rep = sum(map(len, raws)), sum(map(len, replies))
        bits = BITS_PER_BYTE_8N1 * (req + rep)
        return WireCycle(
            request_bytes=req,
            reply_bytes=rep,
            request_frames=len(raws),
            reply_frames=len(replies),
            bits=bits,
            bits_conservative=bits,
            bitrate=SERIAL_BAUD,
            how=f"{req}+{rep} B x {BITS_PER_BYTE_8N1} bit (8N1) = {bits} bit at {SERIAL_BAUD} baud",
        )
    if transport == "modbus-rtu":
        # An RTU ADU is device id, PDU, CRC; the request PDU sits between id and CRC.
        replies = [
            encode_rtu_frame(device_id=raw[0], pdu=_modbus_reply_pdu(raw[1:-2])) for raw in raws
        ]
        req, rep = sum(map(len, raws)), sum(map(len, replies))
        n = len(raws) + len(replies)
        gap_bits = n * RTU_GAP_CHARS * BITS_PER_BYTE_8N1
        bits = BITS_PER_BYTE_8N1 * (req + rep) + gap_bits
        bits_fixed_gap = BITS_PER_BYTE_8N1 * (req + rep) + n * RTU_GAP_FIXED_S * SERIAL_BAUD
        return WireCycle(
            request_bytes=req,
            reply_bytes=rep,
            request_frames=len(raws),
            reply_frames=len(replies),
            bits=bits,
            bits_conservative=bits_fixed_gap,
            bitrate=SERIAL_BAUD,
            how=f"{req}+{rep} B x {BITS_PER_BYTE_8N1} bit + {n} frames x 3.5 char gap "
            f"= {bits:.0f} bit at {SERIAL_BAUD} baud",
        )
    if transport == "modbus-tcp":
        replies_len = [MODBUS_MBAP_BYTES + len(_modbus_reply_pdu(raw[7:])) for raw in raws]
        req, rep = sum(map(len, raws)), sum(replies_len)
        n = len(raws) + len(replies_len)
        eth_bits = 8 * (req + rep + n * ETHERNET_OVERHEAD_BYTES)
        return WireCycle(
            request_bytes=req,
            reply_bytes=rep,
            request_frames=len(raws),
            reply_frames=len(replies_len),
            bits=eth_bits,
            bits_conservative=eth_bits,
            bitrate=0.0,
            how=f"{req}+{rep} B of Modbus ADUs (MBAP + PDU); the wire is not the limit",
        )
    if transport == "can":
        # FrameRecord.raw of a CAN request is the 4-byte ID then the data. A read (DLC 1) asks
        # for data[0] bytes and the reply carries them; a write's reply is DLC 1 (S1 §2.3).
        req_data = [len(raw) - 4 for raw in raws]
        rep_data = [raw[4] if f.kind == "read" else 1 for raw, f in zip(raws, frames, strict=True)]
        all_data = req_data + rep_data
        nominal = sum(can_frame_bits(data_bytes=d, worst_case_stuffing=False) for d in all_data)
        worst = sum(can_frame_bits(data_bytes=d, worst_case_stuffing=True) for d in all_data)
        return WireCycle(
            request_bytes=sum(req_data),
            reply_bytes=sum(rep_data),
            request_frames=len(raws),
            reply_frames=len(rep_data),
            bits=nominal,
            bits_conservative=worst,
            bitrate=CAN_BITRATE,
            how=f"{len(all_data)} extended frames, {sum(all_data)} data B: {nominal} bit nominal "
            f"(67 + 8n each), {worst} bit worst-case stuffed, at {CAN_BITRATE // 1000} kbit/s",
        )
    raise ValueError(f"unknown transport {transport!r}")


# ---- the loop ---------------------------------------------------------------------------------


@dc.dataclass(frozen=True, kw_only=True)
class LoopResult:
    transport: str
    wire: WireCycle
    cycles: int
    failures: int
    wall_s: float
    cycle_ms: np.ndarray
    # Requests the emulator logged during the timed cycles vs. (request frames per cycle) x
    # (successful cycles): a check that the counted cycle is representative.
    logged_requests: int
    first_error: str

    @property
    def achieved_per_s(self) -> float:
        """Successful cycles per wall-clock second."""
        return (self.cycles - self.failures) / self.wall_s


def _target(hand: InspireHand, k: int) -> np.ndarray:
    """A joint target that changes every cycle, well inside the limits."""
    lo, hi = hand.codec.lower, hand.codec.upper
    return lo + (hi - lo) * (0.5 + 0.4 * math.sin(2 * math.pi * k / 37))


def _cycle(hand: InspireHand, k: int) -> None:
    hand.set_angles(q=_target(hand, k))
    hand.read_state()


def run_transport(*, name: str, cycles: int, timeout_s: float, spec, warmup: int = 5):
    config = InspireEmulatorConfig(
        serial=name == "serial",
        modbus_rtu=name == "modbus-rtu",
        modbus_tcp=name == "modbus-tcp",
        can=name == "can",
    )
    with InspireEmulator(config=config) as emu:
        transport = make_transport(
            config=emu.transport_config(name=name, timeout_s=timeout_s, retries=0)
        )
        with InspireHand(transport=transport, spec=spec) as hand:
            for k in range(warmup):
                _cycle(hand, k)
            emu.clear_frames()
            _cycle(hand, warmup)  # the counted cycle
            wire = wire_cycle(transport=name, frames=emu.frames, hand_id=emu.config.hand.hand_id)
            emu.clear_frames()
            times, failures, first_error = np.empty(cycles), 0, ""
            start = time.perf_counter()
            for k in range(cycles):
                t0 = time.perf_counter()
                try:
                    _cycle(hand, warmup + 1 + k)
                except HandCommError as e:
                    failures += 1
                    first_error = first_error or str(e)
                times[k] = time.perf_counter() - t0
            wall = time.perf_counter() - start
            logged = len(emu.frames)
    return LoopResult(
        transport=name,
        wire=wire,
        cycles=cycles,
        failures=failures,
        wall_s=wall,
        cycle_ms=times * 1000,
        logged_requests=logged,
        first_error=first_error,
    )


# ---- output -----------------------------------------------------------------------------------


def _fmt(x: float, spec: str) -> str:
    return "n/a" if not math.isfinite(x) else format(x, spec)


def print_table(results: list[LoopResult]) -> None:
    header = (
        f"{'transport':>10} {'bytes/cycle':>13} {'frames':>7} {'wire ms':>8} "
        f"{'theor. max/s':>12} {'achieved/s':>10} {'median ms':>9} {'p95 ms':>7} "
        f"{'% of theor.':>11} {'failures':>8}"
    )
    print(header)
    for r in results:
        w = r.wire
        theory = w.max_cycles_per_s()
        wire_ms = 1000 / theory if math.isfinite(theory) else math.nan
        share = 100 * r.achieved_per_s / theory if math.isfinite(theory) else math.nan
        print(
            f"{r.transport:>10} {f'{w.request_bytes}+{w.reply_bytes}={w.total_bytes}':>13} "
            f"{f'{w.request_frames}+{w.reply_frames}':>7} {_fmt(wire_ms, '.2f'):>8} "
            f"{_fmt(theory, '.1f'):>12} {r.achieved_per_s:>10.1f} "
            f"{np.median(r.cycle_ms):>9.2f} {np.percentile(r.cycle_ms, 95):>7.2f} "
            f"{_fmt(share, '.0f'):>11} {f'{r.failures}/{r.cycles}':>8}",
            flush=True,
        )


def print_details(results: list[LoopResult]) -> None:
    print("\nwire time per cycle (bytes: request+reply; CAN: data bytes; frames: request+reply):")
    for r in results:
        w = r.wire
        print(f"  {r.transport:>10}: {w.how}")
        if r.transport == "can":
            print(
                f"  {'':>10}  worst-case bit stuffing: "
                f"{w.max_cycles_per_s(conservative=True):.1f} cycles/s "
                f"({1000 / w.max_cycles_per_s(conservative=True):.2f} ms); the table is nominal"
            )
        elif r.transport == "modbus-rtu":
            print(
                f"  {'':>10}  with the guide's fixed 1.75 ms t3.5 per frame: "
                f"{w.max_cycles_per_s(conservative=True):.1f} cycles/s "
                f"({1000 / w.max_cycles_per_s(conservative=True):.2f} ms); the table uses 3.5 chars"
            )
        elif r.transport == "modbus-tcp":
            eth = ETHERNET_BITRATE / w.bits
            print(
                f"  {'':>10}  labelled figure only: on 100 Mbit/s Ethernet with "
                f"{ETHERNET_OVERHEAD_BYTES} B framing per segment, {w.bits:.0f} bit = "
                f"{1e6 / eth:.0f} us -> {eth:.0f} cycles/s"
            )
        expected = w.request_frames * (r.cycles - r.failures)
        if r.logged_requests != expected:
            print(
                f"  {'':>10}  note: {r.logged_requests} requests logged in the timed cycles, "
                f"{expected} expected from the counted cycle"
            )
        if r.first_error:
            print(f"  {'':>10}  first failure: {r.first_error}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cycles", type=int, default=300, help="timed cycles per transport")
    parser.add_argument(
        "--transports", default=",".join(TRANSPORTS), help="comma list of " + ", ".join(TRANSPORTS)
    )
    parser.add_argument(
        "--timeout-s", type=float, default=0.1, help="reply timeout per transaction (s)"
    )
    args = parser.parse_args()
    names = [t.strip() for t in args.transports.split(",") if t.strip()]
    unknown = [t for t in names if t not in TRANSPORTS]
    if unknown or not names or args.cycles < 1 or args.timeout_s <= 0:
        parser.error(
            f"--transports from {', '.join(TRANSPORTS)} (got {args.transports!r}); "
            "--cycles >= 1; --timeout-s > 0"
        )
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(
        f"machine: {platform.machine()}, python {platform.python_version()}, "
        f"{os.cpu_count()} CPUs, load average {load}"
    )
    print(
        f"{args.cycles} cycles per transport, each set_angles (ANGLE_SET) + read_state "
        f"(ANGLE_ACT, FORCE_ACT, ERROR, STATUS); timeout {args.timeout_s} s, no retries"
    )
    spec = load_hand_spec("inspire")
    results = []
    for name in names:
        try:
            results.append(
                run_transport(name=name, cycles=args.cycles, timeout_s=args.timeout_s, spec=spec)
            )
        except HandCommError as e:  # the warm-up or counted cycle failed
            print(f"{name}: no result: {e}", file=sys.stderr)
    print_table(results)
    print_details(results)


if __name__ == "__main__":
    main()
