"""An emulated Inspire FTP hand that speaks the hand's real protocols, for hardware-in-the-loop
tests of the drivers without the device.

``InspireEmulator`` serves one ``EmulatedHand`` on up to four links at once:

* the RS485 register protocol on a pseudo-terminal pair (``os.openpty``): open
  ``emulator.serial_port`` with pyserial (``SerialTransport``);
* Modbus RTU on a second pseudo-terminal (``emulator.modbus_rtu_port``, pymodbus's serial
  client);
* Modbus TCP on a loopback socket (``emulator.modbus_tcp_address``; its own small server);
* CAN 2.0 with 29-bit IDs on a python-can bus (``emulator.can_channel``; the ``virtual``
  interface by default, whose buses see each other within one process, or a vcan interface).

``transport_config(name=...)`` gives the driver configuration that reaches each link. The
emulator is a context manager; ``stop()`` joins every thread and closes every port.

**The simulated hand** (``EmulatedHand``) keeps the register memory of the manual (byte
addresses, little endian) and six actuators in device order (little, ring, middle, index, thumb
bend, thumb rotation). Each moves its ANGLE toward ANGLE_SET at SPEED_SET (1000 counts in
``full_stroke_time_s`` at speed 1000, S1 §2.6.13). A virtual object touches DoF m at ANGLE
``contact_angle[m]`` (1000 = open, so closing lowers the angle); closing past it compresses a
spring of ``stiffness_g_per_count`` grams per count, and the actuator stops where that force
reaches FORCE_SET (STATUS 3, "force-limit reached"), as the real hand's servo does (without its
speed-dependent overshoot, reference §1.4). FORCE_ACT reports the spring force plus a sensor
offset that GESTURE_FORCE_CLB zeroes; CLEAR_ERROR clears every error bit but over-temperature.

**Fault injection** (``inject``): the next ``count`` requests (after ``skip``) on a link
(``transport``, or all) meet one ``Fault``:

* ``NO_REPLY``: the request is lost: neither applied nor answered;
* ``LATE_REPLY``: applied at once, answered ``delay_s`` later (``clear_faults`` drops pending
  late replies);
* ``CORRUPT_CHECKSUM``: applied, answered with a wrong checksum (serial) or CRC (RTU); Modbus
  TCP, which has no checksum, gets an invalid MBAP protocol id; on CAN the reply is lost, as a
  controller drops a frame with a bad CRC;
* ``TRUNCATED_REPLY``: applied, the reply's last two bytes (CAN: last data byte) missing;
* ``WRONG_ID``: applied, answered with another hand's id.

Device faults are set on the hand: ``hand.set_error_bits`` (ERROR bits; the actuator stops,
STATUS 7) and ``hand.set_stalled`` (the actuator cannot move; after ``stall_detect_s`` it
reports locked-rotor and STATUS 6). Every request the emulator receives is logged in
``frames`` (``FrameRecord``), so a test can check that no command beyond limits was ever sent.
"""

import dataclasses as dc
import enum
import heapq
import itertools
import os
import select
import socket
import struct
import threading
import time
import tty
from collections.abc import Callable

import can
import numpy as np

from omnidex_drake.hands.spec import HandSpec
from omnidex_drake.hardware.inspire_protocol import (
    CMD_READ,
    CMD_WRITE,
    FC_READ_HOLDING,
    FC_WRITE_MULTIPLE,
    FC_WRITE_SINGLE,
    MAX_CAN_DATA,
    REQUEST_HEADER,
    CanRw,
    FrameError,
    checksum,
    crc16,
    decode_can_id,
    decode_serial_frame,
    encode_can_id,
    encode_read_reply,
    encode_rtu_frame,
    encode_write_ack,
    modbus_locate,
    split_serial_frames,
)
from omnidex_drake.hardware.inspire_registers import (
    CLEARABLE_ERRORS,
    NUM_DOF,
    REGISTER_BY_NAME,
    REGISTERS,
    ErrorBit,
    InspireCodec,
    Register,
    register,
)
from omnidex_drake.hardware.inspire_transports import (
    CanTransportConfig,
    InspireTransportConfig,
    ModbusRtuTransportConfig,
    ModbusTcpTransportConfig,
    SerialTransportConfig,
)

TRANSPORTS = ("serial", "modbus-rtu", "modbus-tcp", "can")
"""Link names, as ``InspireTransport.name``."""


class Fault(enum.StrEnum):
    """Communication faults the emulator can inject (see the module docstring)."""

    NO_REPLY = "no reply"
    LATE_REPLY = "late reply"
    CORRUPT_CHECKSUM = "corrupt checksum"
    TRUNCATED_REPLY = "truncated reply"
    WRONG_ID = "wrong id"


def _six(value) -> list:
    return [value] * NUM_DOF


@dc.dataclass(kw_only=True)
class EmulatedHandConfig:
    """The simulated hand behind the emulator (per-DoF lists are in device order: little,
    ring, middle, index, thumb bend, thumb rotation)."""

    # The hand's id on every link (RS485 HAND_ID, Modbus RTU device id, CAN hand id).
    hand_id: int = 1
    # Initial ANGLE (= ANGLE_SET) per DoF; 1000 = open.
    initial_angle: list[int] = dc.field(default_factory=lambda: _six(1000))
    # Power-on SPEED_SET (0..1000), also DEFAULT_SPEED_SET.
    default_speed: int = 1000
    # Power-on FORCE_SET (g), also DEFAULT_FORCE_SET.
    default_force_g: int = 1000
    # Seconds for a 1000-count stroke at SPEED_SET 1000 (600 ms, S1 §2.6.13).
    full_stroke_time_s: float = 0.6
    # The virtual object: the ANGLE at which each DoF touches it; -1 = nothing to touch.
    contact_angle: list[int] = dc.field(default_factory=lambda: [500, 500, 500, 500, 500, -1])
    # The object's spring: grams of force per ANGLE count closed past the contact.
    stiffness_g_per_count: float = 10.0
    # Seconds a commanded but stalled actuator takes to report locked-rotor (STATUS 6).
    stall_detect_s: float = 0.1
    # Force-sensor offsets (g), zeroed by GESTURE_FORCE_CLB.
    force_offset_g: list[int] = dc.field(default_factory=lambda: _six(0))
    # TEMP reading (degC).
    temperature_c: int = 30


def contact_angle_for(*, spec: HandSpec, q_contact) -> list[int]:
    """``EmulatedHandConfig.contact_angle`` (ANGLE counts, device order) for an object that
    the fingers touch at joint angles ``q_contact`` (rad, spec actuator order; NaN = nothing to
    touch), e.g. the contact configuration of a simulated grasp."""
    codec = InspireCodec(spec=spec)
    q = np.asarray(q_contact, float)
    touches = np.isfinite(q)
    raw = codec.angles_to_raw(q=np.where(touches, q, codec.lower)).raw
    in_device_order = codec.to_device_order(values=touches.astype(float)) > 0
    return [int(r) if t else -1 for r, t in zip(raw, in_device_order, strict=True)]


@dc.dataclass(kw_only=True)
class InspireEmulatorConfig:
    """Which links the emulator serves and where."""

    # The simulated hand.
    hand: EmulatedHandConfig = dc.field(default_factory=EmulatedHandConfig)
    # Serve the RS485 register protocol on a pseudo-terminal.
    serial: bool = True
    # Serve Modbus RTU on a second pseudo-terminal.
    modbus_rtu: bool = True
    # Serve Modbus TCP on tcp_host:tcp_port.
    modbus_tcp: bool = True
    # The Modbus TCP server's address (loopback only in tests).
    tcp_host: str = "127.0.0.1"
    # The Modbus TCP server's port; 0 = a free port (see modbus_tcp_address).
    tcp_port: int = 0
    # Serve CAN on a python-can bus.
    can: bool = True
    # python-can interface: "virtual" (in-process) or e.g. "socketcan" with a vcan channel.
    can_interface: str = "virtual"
    # The bus channel; "" = a fresh virtual channel name (see can_channel).
    can_channel: str = ""
    # CAN addresses of system registers that differ from the RS485 ones, by register name
    # (as CanTransportConfig.system_register_addresses).
    can_system_register_addresses: dict[str, int] = dc.field(default_factory=dict)


@dc.dataclass(frozen=True, kw_only=True)
class FrameRecord:
    """One request the emulator received."""

    # Link name (TRANSPORTS).
    transport: str
    # time.monotonic() on arrival.
    time_s: float
    # "read" or "write".
    kind: str
    # Byte address (manual) of the first register byte.
    address: int
    # Written bytes in the manual's memory layout (empty for reads).
    data: bytes
    # The request as received (for CAN: the 4-byte ID, big endian, then the data).
    raw: bytes
    # Whether the hand applied it (False for a lost request or a refused write).
    applied: bool
    # The injected fault it met ("" for none).
    fault: str = ""


def _struct_format(reg: Register) -> str:
    code = {(2, True): "h", (2, False): "H", (1, True): "b", (1, False): "B"}
    return f"<{reg.count}{code[reg.element_size, reg.signed]}"


# ---- the simulated hand -----------------------------------------------------------------------


class EmulatedHand:
    """Register memory and actuator dynamics of the emulated hand; thread-safe.

    The state advances lazily to ``clock()`` whenever it is read or written, exactly (motion
    toward a fixed target at a fixed speed, capped by the spring, is piecewise linear).
    """

    MEMORY_SIZE = 4096

    def __init__(self, *, config: EmulatedHandConfig, clock: Callable[[], float] = time.monotonic):
        self.config = config
        self._clock = clock
        self._lock = threading.RLock()
        self.reset()

    def reset(self) -> None:
        """Back to the configured power-on state (faults and stalls cleared)."""
        c = self.config
        with self._lock:
            self._memory = bytearray(self.MEMORY_SIZE)
            self.angle = np.array(c.initial_angle, float)
            self.target = self.angle.copy()
            self.speed = np.full(NUM_DOF, float(c.default_speed))
            self.force_set = np.full(NUM_DOF, float(c.default_force_g))
            self.offset_g = np.array(c.force_offset_g, float)
            self.contact = np.array(c.contact_angle, float)
            self.error = np.zeros(NUM_DOF, int)
            self.stalled = np.zeros(NUM_DOF, bool)
            self._stall_time = np.zeros(NUM_DOF)
            self._limited = np.zeros(NUM_DOF, bool)
            self._t = self._clock()
            self._put("HAND_ID", [c.hand_id])
            self._put("DEFAULT_SPEED_SET", self.speed)
            self._put("DEFAULT_FORCE_SET", self.force_set)
            self._put("ANGLE_SET", self.target)
            self._put("POS_SET", 2 * (1000 - self.target))
            self._put("SPEED_SET", self.speed)
            self._put("FORCE_SET", self.force_set)
            self._put("IP_PART1", [192])
            self._put("IP_PART2", [168])
            self._put("IP_PART3", [11])
            self._put("IP_PART4", [210])
            self._publish()

    # ---- injected device faults ------------------------------------------------------------
    def set_error_bits(self, *, dof: int, bits: int) -> None:
        """Sets ERROR(dof) to ``bits`` (``ErrorBit`` flags; 0 clears, e.g. a cooled motor)."""
        with self._lock:
            self._advance()
            self.error[dof] = int(bits)
            self._publish()

    def set_stalled(self, *, dof: int, stalled: bool = True) -> None:
        """Makes actuator ``dof`` unable to move (or frees it)."""
        with self._lock:
            self._advance()
            self.stalled[dof] = stalled
            self._stall_time[dof] = 0.0
            self._publish()

    # ---- state views (device order) ------------------------------------------------------------
    def true_force_g(self) -> np.ndarray:
        """The spring force per DoF (g), without sensor offsets."""
        with self._lock:
            self._advance()
            return self._spring()

    def register_values(self, *, name: str) -> list[int]:
        """The current element values of a register."""
        reg = register(name=name)
        with self._lock:
            self._advance()
            self._publish()
            return reg.decode(data=bytes(self._memory[reg.address : reg.end]))

    # ---- byte-addressed access (RS485 and CAN) ----------------------------------------------
    def read_bytes(self, *, address: int, num_bytes: int) -> bytes | None:
        """Memory bytes, or None outside the memory."""
        if address < 0 or num_bytes < 1 or address + num_bytes > self.MEMORY_SIZE:
            return None
        with self._lock:
            self._advance()
            self._publish()
            return bytes(self._memory[address : address + num_bytes])

    def write_bytes(self, *, address: int, data: bytes) -> bool:
        """Writes and applies ``data`` atomically; refuses (False, nothing written) unless
        every byte lies in a writable register."""
        pieces = [(address, bytes(data))]
        if not all(self._writable(a, len(d)) for a, d in pieces):
            return False
        with self._lock:
            self._advance()
            self._apply(pieces)
            return True

    # ---- Modbus access --------------------------------------------------------------------------
    def read_modbus(self, *, address: int, count: int) -> list[int] | None:
        """Modbus holding registers (inspire_protocol's mapping), or None if one is unmapped."""
        with self._lock:
            self._advance()
            self._publish()
            out = []
            for r in range(address, address + count):
                try:
                    reg, off = modbus_locate(address=r)
                except ValueError:
                    return None
                out.append(self._modbus_value(reg, off))
            return out

    def write_modbus(self, *, address: int, values: list[int]) -> list[tuple[int, bytes]] | None:
        """Writes Modbus registers atomically; returns the (byte address, bytes) written, or
        None (nothing written) if a register is unmapped or read-only."""
        pieces = []
        for r, value in zip(range(address, address + len(values)), values, strict=True):
            try:
                reg, off = modbus_locate(address=r)
            except ValueError:
                return None
            value &= 0xFFFF
            if reg.element_size == 2:
                pieces.append((reg.address + 2 * off, value.to_bytes(2, "little")))
            elif reg.count == 1:
                pieces.append((reg.address, bytes([value & 0xFF])))
            else:
                pieces.append((reg.address + 2 * off, bytes([value >> 8, value & 0xFF])))
        if not all(self._writable(a, len(d)) for a, d in pieces):
            return None
        with self._lock:
            self._advance()
            self._apply(pieces)
        return pieces

    # ---- internals -------------------------------------------------------------------------------
    def _modbus_value(self, reg: Register, off: int) -> int:
        m = self._memory
        if reg.element_size == 2:
            return int.from_bytes(m[reg.address + 2 * off : reg.address + 2 * off + 2], "little")
        if reg.count == 1:
            return m[reg.address]
        lo_index = 2 * off + 1
        lo = m[reg.address + lo_index] if lo_index < reg.count else 0
        return (m[reg.address + 2 * off] << 8) | lo

    @staticmethod
    def _writable(address: int, n: int) -> bool:
        for a in range(address, address + n):
            if not any(r.address <= a < r.end and r.writable for r in REGISTERS):
                return False
        return True

    def _put(self, name: str, values) -> None:
        reg = REGISTER_BY_NAME[name]
        lo, hi = reg.minimum, reg.maximum
        if isinstance(values, np.ndarray):
            values = values.tolist()
        vals = [min(max(round(v), lo), hi) for v in values]
        struct.pack_into(_struct_format(reg), self._memory, reg.address, *vals)

    def _get(self, name: str) -> list[int]:
        reg = REGISTER_BY_NAME[name]
        return list(struct.unpack_from(_struct_format(reg), self._memory, reg.address))

    def _apply(self, pieces: list[tuple[int, bytes]]) -> None:
        """Writes memory, then acts on the commands in the registers touched."""
        touched: dict[str, set[int]] = {}
        for address, data in pieces:
            self._memory[address : address + len(data)] = data
            for a in range(address, address + len(data)):
                for r in REGISTERS:
                    if r.address <= a < r.end:
                        touched.setdefault(r.name, set()).add((a - r.address) // r.element_size)
        for name, elements in touched.items():
            values = self._get(name)
            for m in sorted(elements):
                v = values[m]
                if name == "ANGLE_SET" and v != -1:
                    self.target[m] = float(np.clip(v, 0, 1000))
                elif name == "POS_SET" and v != -1:
                    self.target[m] = 1000.0 - float(np.clip(v, 0, 2000)) / 2.0
                elif name == "FORCE_SET":
                    self.force_set[m] = float(np.clip(v, 0, 3000))
                elif name == "SPEED_SET":
                    self.speed[m] = float(np.clip(v, 0, 1000))
            if name == "CLEAR_ERROR" and values[0] == 1:
                self.error &= ~int(CLEARABLE_ERRORS)
                self._stall_time[:] = 0.0
            elif name == "GESTURE_FORCE_CLB" and values[0] == 1:
                self.offset_g = -self._spring()  # the reading is zero at the present load
            elif name == "RESET_PARA" and values[0] == 1:
                self.speed[:] = self.config.default_speed
                self.force_set[:] = self.config.default_force_g
                self._put("SPEED_SET", self.speed)
                self._put("FORCE_SET", self.force_set)
            if name in ("CLEAR_ERROR", "GESTURE_FORCE_CLB", "SAVE", "RESET_PARA"):
                self._put(name, [0])  # a command register reads back 0
        self._publish()

    def _spring(self) -> np.ndarray:
        closure = np.where(self.contact >= 0, self.contact - self.angle, 0.0)
        return self.config.stiffness_g_per_count * np.maximum(closure, 0.0)

    def _advance(self) -> None:
        now = self._clock()
        dt = now - self._t
        if dt <= 0:
            return
        self._t = now
        c = self.config
        faulty = int(ErrorBit.LOCKED_ROTOR | ErrorBit.OVER_TEMPERATURE | ErrorBit.OVER_CURRENT)
        faulty |= int(ErrorBit.MOTOR_ABNORMAL)
        for m in range(NUM_DOF):
            self._limited[m] = False
            wants_move = abs(self.target[m] - self.angle[m]) > 0.5
            if self.stalled[m]:
                if wants_move:
                    self._stall_time[m] += dt
                    if self._stall_time[m] >= c.stall_detect_s:
                        self.error[m] |= int(ErrorBit.LOCKED_ROTOR)
                continue
            if self.error[m] & faulty:
                continue
            rate = self.speed[m] / c.full_stroke_time_s  # counts per second
            reach = rate * dt
            step = max(-reach, min(reach, float(self.target[m] - self.angle[m])))
            new = self.angle[m] + step
            if step < 0 and self.contact[m] >= 0:
                floor = self.contact[m] - self.force_set[m] / c.stiffness_g_per_count
                if new <= floor:
                    new = min(self.angle[m], floor)  # holds there; never backs off
                    self._limited[m] = True
            self.angle[m] = new

    def _status_codes(self) -> list[int]:
        codes = []
        for m in range(NUM_DOF):
            if self.error[m] & int(ErrorBit.LOCKED_ROTOR) and self.stalled[m]:
                codes.append(6)
            elif self.error[m] & ~int(ErrorBit.COMMUNICATION):
                codes.append(7)
            elif self._limited[m]:
                codes.append(3)
            elif abs(self.target[m] - self.angle[m]) <= 0.5:
                codes.append(2)
            else:
                codes.append(1 if self.target[m] < self.angle[m] else 0)
        return codes

    def _publish(self) -> None:
        """Writes the actual-value registers from the state."""
        spring = self._spring()
        moving = np.abs(self.target - self.angle) > 0.5
        self._put("ANGLE_ACT", self.angle)
        self._put("POS_ACT", 2 * (1000 - self.angle))
        self._put("FORCE_ACT", spring + self.offset_g)
        self._put("CURRENT", 50 + 300 * moving + 0.5 * spring)
        self._put("ERROR", self.error)
        self._put("STATUS", self._status_codes())
        self._put("TEMP", _six(self.config.temperature_c))


# ---- plumbing: delayed replies, links ------------------------------------------------------------


class _DelayedSender:
    """One thread that sends late replies when they fall due."""

    def __init__(self):
        self._cv = threading.Condition()
        self._queue: list = []
        self._seq = itertools.count()
        self._stop = False
        self._thread: threading.Thread | None = None

    def start(self) -> None:
        self._stop = False
        self._thread = threading.Thread(target=self._run, name="inspire-emu-late", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        with self._cv:
            self._stop = True
            self._queue.clear()
            self._cv.notify()
        if self._thread is not None:
            self._thread.join()
            self._thread = None

    def cancel_all(self) -> None:
        with self._cv:
            self._queue.clear()

    def schedule(self, *, delay_s: float, send: Callable[[], None]) -> None:
        with self._cv:
            heapq.heappush(self._queue, (time.monotonic() + delay_s, next(self._seq), send))
            self._cv.notify()

    def _run(self) -> None:
        while True:
            with self._cv:
                while not self._stop:
                    if not self._queue:
                        self._cv.wait()
                        continue
                    wait = self._queue[0][0] - time.monotonic()
                    if wait <= 0:
                        break
                    self._cv.wait(wait)
                if self._stop:
                    return
                _, _, send = heapq.heappop(self._queue)
            try:
                send()
            except (OSError, can.CanError):
                pass  # the other side went away


class _PtyLink:
    """A pseudo-terminal pair: the client opens ``path``; the emulator reads/writes the master."""

    def __init__(self, *, name: str, on_data: Callable[[bytes], None]):
        self.name = name
        self._on_data = on_data
        self._stop = threading.Event()
        self._write_lock = threading.Lock()
        self._master, self._slave = os.openpty()
        tty.setraw(self._slave)  # no echo, no XON/XOFF (0x11, 0x13 are protocol bytes)
        os.set_blocking(self._master, False)
        self.path = os.ttyname(self._slave)
        self._thread = threading.Thread(target=self._run, name=f"inspire-emu-{name}", daemon=True)

    def start(self) -> None:
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        self._thread.join()
        os.close(self._master)
        os.close(self._slave)

    def write(self, data: bytes) -> None:
        with self._write_lock:
            try:
                os.write(self._master, data)
            except (BlockingIOError, OSError):
                pass  # nobody reads: the bytes are lost, like on an open line

    def _run(self) -> None:
        while not self._stop.is_set():
            ready, _, _ = select.select([self._master], [], [], 0.02)
            if not ready:
                continue
            try:
                data = os.read(self._master, 4096)
            except (BlockingIOError, OSError):
                time.sleep(0.005)
                continue
            if data:
                self._on_data(data)


class _StreamBuffer:
    """Accumulates a byte stream; a gap longer than ``gap_s`` drops an incomplete frame
    (resynchronisation, like an RTU inter-frame silence)."""

    def __init__(self, gap_s: float = 0.1):
        self.data = b""
        self._gap = gap_s
        self._last = 0.0

    def add(self, chunk: bytes) -> None:
        now = time.monotonic()
        if self.data and now - self._last > self._gap:
            self.data = b""
        self._last = now
        self.data += chunk


# ---- the emulator ------------------------------------------------------------------------------


@dc.dataclass(kw_only=True)
class _Injection:
    fault: Fault
    transport: str
    count: int
    skip: int
    delay_s: float


_channel_ids = itertools.count()


class InspireEmulator:
    """An emulated Inspire FTP hand on pseudo-terminals, loopback TCP and a CAN bus."""

    def __init__(
        self,
        *,
        config: InspireEmulatorConfig | None = None,
        clock: Callable[[], float] = time.monotonic,
    ):
        self.config = config or InspireEmulatorConfig()
        self.hand = EmulatedHand(config=self.config.hand, clock=clock)
        self._lock = threading.Lock()
        self._faults: list[_Injection] = []
        self._frames: list[FrameRecord] = []
        self._sender = _DelayedSender()
        self._ptys: dict[str, _PtyLink] = {}
        self._serial_buffer = _StreamBuffer()
        self._rtu_buffer = _StreamBuffer()
        self._tcp_server: socket.socket | None = None
        self._tcp_threads: list[threading.Thread] = []
        self._tcp_conns: list[socket.socket] = []
        self._can_bus: can.BusABC | None = None
        self._can_lock = threading.Lock()
        self._threads: list[threading.Thread] = []
        self._stop = threading.Event()
        self._running = False
        self.serial_port: str | None = None
        self.modbus_rtu_port: str | None = None
        self.modbus_tcp_address: tuple[str, int] | None = None
        self.can_channel: str | None = None
        self._can_address_of = {
            base: register(name=n) for n, base in self.config.can_system_register_addresses.items()
        }

    # ---- lifecycle ---------------------------------------------------------------------------
    def start(self) -> "InspireEmulator":
        if self._running:
            return self
        self._stop.clear()
        self._sender.start()
        self._running = True
        try:
            if self.config.serial:
                link = _PtyLink(name="serial", on_data=self._on_serial)
                self._ptys["serial"] = link
                self.serial_port = link.path
                link.start()
            if self.config.modbus_rtu:
                link = _PtyLink(name="modbus-rtu", on_data=self._on_rtu)
                self._ptys["modbus-rtu"] = link
                self.modbus_rtu_port = link.path
                link.start()
            if self.config.modbus_tcp:
                self._start_tcp()
            if self.config.can:
                self._start_can()
        except BaseException:
            self.stop()
            raise
        return self

    def stop(self) -> None:
        """Stops every link: threads joined, ports and sockets closed, late replies dropped."""
        if not self._running:
            return
        self._running = False
        self._stop.set()
        for link in self._ptys.values():
            link.stop()
        self._ptys.clear()
        if self._tcp_server is not None:
            self._tcp_server.close()
            self._tcp_server = None
        for t in self._threads:  # the accept thread first: it starts connection threads
            t.join()
        for t in self._tcp_threads:
            t.join()
        self._threads.clear()
        self._tcp_threads.clear()
        for conn in self._tcp_conns:
            conn.close()
        self._tcp_conns.clear()
        if self._can_bus is not None:
            self._can_bus.shutdown()
            self._can_bus = None
        self._sender.stop()
        self.serial_port = self.modbus_rtu_port = None
        self.modbus_tcp_address = self.can_channel = None

    def __enter__(self) -> "InspireEmulator":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()

    def reset(self) -> None:
        """The hand back to power-on, link faults cleared, the frame log emptied."""
        self.clear_faults()
        self.hand.reset()
        self.clear_frames()

    def transport_config(
        self, *, name: str, timeout_s: float = 0.05, retries: int = 0
    ) -> InspireTransportConfig:
        """A driver configuration that reaches this emulator over link ``name``."""
        hand_id = self.config.hand.hand_id
        if name == "serial" and self.serial_port:
            return SerialTransportConfig(
                port=self.serial_port, hand_id=hand_id, timeout_s=timeout_s, retries=retries
            )
        if name == "modbus-rtu" and self.modbus_rtu_port:
            return ModbusRtuTransportConfig(
                port=self.modbus_rtu_port, hand_id=hand_id, timeout_s=timeout_s, retries=retries
            )
        if name == "modbus-tcp" and self.modbus_tcp_address:
            host, port = self.modbus_tcp_address
            return ModbusTcpTransportConfig(
                host=host, port=port, timeout_s=timeout_s, retries=retries
            )
        if name == "can" and self.can_channel:
            return CanTransportConfig(
                interface=self.config.can_interface,
                channel=self.can_channel,
                hand_id=hand_id,
                timeout_s=timeout_s,
                retries=retries,
                system_register_addresses=dict(self.config.can_system_register_addresses),
            )
        raise ValueError(f"the emulator does not serve {name!r} (serving: {self.serving})")

    @property
    def serving(self) -> list[str]:
        """The links this emulator serves."""
        on = {
            "serial": self.serial_port,
            "modbus-rtu": self.modbus_rtu_port,
            "modbus-tcp": self.modbus_tcp_address,
            "can": self.can_channel,
        }
        return [n for n in TRANSPORTS if on[n]]

    # ---- faults and records ---------------------------------------------------------------------
    def inject(
        self,
        *,
        fault: Fault,
        transport: str = "",
        count: int = -1,
        skip: int = 0,
        delay_s: float = 0.2,
    ) -> None:
        """Makes ``count`` requests (-1: all until ``clear_faults``) on ``transport`` ("" = any
        link), after ``skip`` unaffected ones, meet ``fault``."""
        if transport and transport not in TRANSPORTS:
            raise ValueError(f"unknown transport {transport!r}; one of {TRANSPORTS}")
        with self._lock:
            self._faults.append(
                _Injection(
                    fault=Fault(fault),
                    transport=transport,
                    count=count,
                    skip=skip,
                    delay_s=delay_s,
                )
            )

    def clear_faults(self) -> None:
        """Removes every injected link fault and drops pending late replies (device faults on
        ``hand`` stay)."""
        with self._lock:
            self._faults.clear()
        self._sender.cancel_all()

    @property
    def frames(self) -> list[FrameRecord]:
        """Every request received so far (a copy)."""
        with self._lock:
            return list(self._frames)

    def clear_frames(self) -> None:
        with self._lock:
            self._frames.clear()

    def written_values(self, *, name: str) -> list[tuple[int, int]]:
        """(element index, value) of every element of register ``name`` in every write
        request received, applied or not."""
        reg = register(name=name)
        out = []
        for f in self.frames:
            if f.kind != "write":
                continue
            for a in range(f.address, f.address + len(f.data), reg.element_size):
                if reg.address <= a < reg.end and a + reg.element_size <= f.address + len(f.data):
                    offset = a - f.address
                    value = reg.decode(data=f.data[offset : offset + reg.element_size])[0]
                    out.append(((a - reg.address) // reg.element_size, value))
        return out

    def commands_beyond_limits(self, *, ceiling_raw: tuple[int, ...] = ()) -> int:
        """How many ANGLE_SET and FORCE_SET elements the emulator received (every write it
        logged, applied or not) lay outside their register's range, or, for FORCE_SET, above
        ``ceiling_raw`` (grams per element, device order; empty = the range only)."""
        angle = register(name="ANGLE_SET")
        force = register(name="FORCE_SET")
        bad = sum(
            1
            for _, v in self.written_values(name="ANGLE_SET")
            if not angle.minimum <= v <= angle.maximum
        )
        for i, v in self.written_values(name="FORCE_SET"):
            hi = min(force.maximum, ceiling_raw[i]) if 0 <= i < len(ceiling_raw) else force.maximum
            bad += int(not force.minimum <= v <= hi)
        return bad

    def _take_fault(self, transport: str) -> _Injection | None:
        with self._lock:
            for inj in self._faults:
                if inj.transport and inj.transport != transport:
                    continue
                if inj.skip > 0:
                    inj.skip -= 1
                    continue
                if inj.count == 0:
                    continue
                if inj.count > 0:
                    inj.count -= 1
                return inj
            return None

    def _record(self, transport, kind, address, data, raw, applied, fault) -> None:
        record = FrameRecord(
            transport=transport,
            time_s=time.monotonic(),
            kind=kind,
            address=address,
            data=data,
            raw=raw,
            applied=applied,
            fault=fault,
        )
        with self._lock:
            self._frames.append(record)

    def _reply(self, fault: _Injection | None, send: Callable[[], None]) -> None:
        if fault is not None and fault.fault is Fault.LATE_REPLY:
            self._sender.schedule(delay_s=fault.delay_s, send=send)
        else:
            send()

    # ---- RS485 register protocol -----------------------------------------------------------------
    def _on_serial(self, chunk: bytes) -> None:
        buf = self._serial_buffer
        buf.add(chunk)
        frames, buf.data = split_serial_frames(buffer=buf.data, header=REQUEST_HEADER)
        for raw in frames:
            self._serial_request(raw)

    def _serial_request(self, raw: bytes) -> None:
        hand_id = self.config.hand.hand_id
        try:
            frame = decode_serial_frame(frame=raw, reply=False)
        except FrameError:
            return  # a corrupted request is ignored, as on a bus
        if frame.hand_id != hand_id:
            return  # for another hand on the bus
        fault = self._take_fault("serial")
        lost = fault is not None and fault.fault is Fault.NO_REPLY
        tag = fault.fault.value if fault else ""
        if frame.command == CMD_READ:
            self._record("serial", "read", frame.address, b"", raw, not lost, tag)
            if lost or len(frame.payload) != 1:
                return
            data = self.hand.read_bytes(address=frame.address, num_bytes=frame.payload[0])
            if data is None:
                return
            reply = encode_read_reply(hand_id=hand_id, address=frame.address, data=data)
        elif frame.command == CMD_WRITE:
            ok = not lost and self.hand.write_bytes(address=frame.address, data=frame.payload)
            self._record("serial", "write", frame.address, frame.payload, raw, ok, tag)
            if lost:
                return
            reply = encode_write_ack(hand_id=hand_id, address=frame.address, ok=ok)
        else:
            return
        reply = self._spoil_serial(reply, fault)
        link = self._ptys["serial"]
        self._reply(fault, lambda: link.write(reply))

    @staticmethod
    def _spoil_serial(reply: bytes, fault: _Injection | None) -> bytes:
        if fault is None:
            return reply
        b = bytearray(reply)
        if fault.fault is Fault.CORRUPT_CHECKSUM:
            b[-1] ^= 0xFF
        elif fault.fault is Fault.TRUNCATED_REPLY:
            del b[-2:]
        elif fault.fault is Fault.WRONG_ID:
            b[2] = b[2] % 254 + 1
            b[-1] = checksum(body=bytes(b[2:-1]))
        return bytes(b)

    # ---- Modbus ---------------------------------------------------------------------------------
    def _modbus_pdu(self, pdu: bytes, transport: str, raw: bytes, fault) -> bytes | None:
        """Handles one request PDU; returns the reply PDU (None: lost)."""
        lost = fault is not None and fault.fault is Fault.NO_REPLY
        tag = fault.fault.value if fault else ""
        fc = pdu[0]
        if fc == FC_READ_HOLDING and len(pdu) == 5:
            address, count = int.from_bytes(pdu[1:3], "big"), int.from_bytes(pdu[3:5], "big")
            try:
                first = modbus_locate(address=address)
                byte_address = first[0].address + first[1] * (2 if first[0].count > 1 else 1)
            except ValueError:
                byte_address = address
            self._record(transport, "read", byte_address, b"", raw, not lost, tag)
            if lost:
                return None
            if not 1 <= count <= 125:
                return bytes([fc | 0x80, 0x03])
            values = self.hand.read_modbus(address=address, count=count)
            if values is None:
                return bytes([fc | 0x80, 0x02])
            return bytes([fc, 2 * count]) + b"".join(v.to_bytes(2, "big") for v in values)
        if fc in (FC_WRITE_SINGLE, FC_WRITE_MULTIPLE):
            address = int.from_bytes(pdu[1:3], "big")
            if fc == FC_WRITE_SINGLE and len(pdu) == 5:
                values = [int.from_bytes(pdu[3:5], "big")]
                ok_reply = pdu
            elif fc == FC_WRITE_MULTIPLE and len(pdu) >= 6 and len(pdu) == 6 + pdu[5]:
                count = int.from_bytes(pdu[3:5], "big")
                body = pdu[6:]
                if len(body) != 2 * count:
                    return None if lost else bytes([fc | 0x80, 0x03])
                values = [int.from_bytes(body[i : i + 2], "big") for i in range(0, len(body), 2)]
                ok_reply = pdu[:5]
            else:
                return None if lost else bytes([fc | 0x80, 0x03])
            pieces = None if lost else self.hand.write_modbus(address=address, values=values)
            if pieces is None:
                pieces = self._modbus_pieces(address, values)
                applied = False
            else:
                applied = True
            self._record(
                transport,
                "write",
                pieces[0][0] if pieces else address,
                b"".join(d for _, d in pieces),
                raw,
                applied,
                tag,
            )
            if lost:
                return None
            return ok_reply if applied else bytes([fc | 0x80, 0x02])
        return None if lost else bytes([fc | 0x80, 0x01])

    @staticmethod
    def _modbus_pieces(address: int, values: list[int]) -> list[tuple[int, bytes]]:
        """The bytes a Modbus write would put in memory (for the log of unapplied writes)."""
        pieces = []
        for r, value in zip(range(address, address + len(values)), values, strict=True):
            try:
                reg, off = modbus_locate(address=r)
            except ValueError:
                continue
            if reg.element_size == 2:
                pieces.append((reg.address + 2 * off, (value & 0xFFFF).to_bytes(2, "little")))
            elif reg.count == 1:
                pieces.append((reg.address, bytes([value & 0xFF])))
            else:
                pieces.append((reg.address + 2 * off, bytes([(value >> 8) & 0xFF, value & 0xFF])))
        return pieces

    def _on_rtu(self, chunk: bytes) -> None:
        buf = self._rtu_buffer
        buf.add(chunk)
        data = buf.data
        while len(data) >= 4:
            fc = data[1]
            if fc in (FC_READ_HOLDING, FC_WRITE_SINGLE):
                need = 8
            elif fc == FC_WRITE_MULTIPLE:
                if len(data) < 7:
                    break
                need = 9 + data[6]
            else:
                data = data[1:]  # hunt for a frame start
                continue
            if len(data) < need:
                break
            frame = data[:need]
            if crc16(data=frame[:-2]) != frame[-2:]:
                data = data[1:]
                continue
            data = data[need:]
            self._rtu_request(frame)
        buf.data = data

    def _rtu_request(self, frame: bytes) -> None:
        hand_id = self.config.hand.hand_id
        if frame[0] != hand_id:
            return
        fault = self._take_fault("modbus-rtu")
        pdu = self._modbus_pdu(frame[1:-2], "modbus-rtu", frame, fault)
        if pdu is None:
            return
        reply = encode_rtu_frame(device_id=hand_id, pdu=pdu)
        if fault is not None:
            if fault.fault is Fault.CORRUPT_CHECKSUM:
                reply = reply[:-1] + bytes([reply[-1] ^ 0xFF])
            elif fault.fault is Fault.TRUNCATED_REPLY:
                reply = reply[:-2]
            elif fault.fault is Fault.WRONG_ID:
                reply = encode_rtu_frame(device_id=hand_id % 247 + 1, pdu=pdu)
        link = self._ptys["modbus-rtu"]
        self._reply(fault, lambda: link.write(reply))

    def _start_tcp(self) -> None:
        server = socket.create_server((self.config.tcp_host, self.config.tcp_port))
        server.settimeout(0.02)
        self._tcp_server = server
        self.modbus_tcp_address = server.getsockname()[:2]
        t = threading.Thread(target=self._tcp_accept, args=(server,), name="inspire-emu-tcp")
        t.daemon = True
        self._threads.append(t)
        t.start()

    def _tcp_accept(self, server: socket.socket) -> None:
        while not self._stop.is_set():
            try:
                conn, _ = server.accept()
            except TimeoutError:
                continue
            except OSError:
                return
            conn.settimeout(0.02)
            conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            t = threading.Thread(target=self._tcp_serve, args=(conn,), name="inspire-emu-tcp-c")
            t.daemon = True
            with self._lock:
                self._tcp_conns.append(conn)
                self._tcp_threads.append(t)
            t.start()

    def _tcp_serve(self, conn: socket.socket) -> None:
        buf = b""
        send_lock = threading.Lock()

        def send(data: bytes) -> None:
            with send_lock:
                conn.sendall(data)

        while not self._stop.is_set():
            try:
                chunk = conn.recv(4096)
            except TimeoutError:
                continue
            except OSError:
                return
            if not chunk:
                return  # the client closed the connection
            buf += chunk
            while len(buf) >= 7:
                length = int.from_bytes(buf[4:6], "big")
                if not 2 <= length <= 254:
                    buf = b""  # not Modbus: resynchronise
                    break
                if len(buf) < 6 + length:
                    break
                frame, buf = buf[: 6 + length], buf[6 + length :]
                self._tcp_request(frame, send)

    def _tcp_request(self, frame: bytes, send: Callable[[bytes], None]) -> None:
        if frame[2:4] != b"\x00\x00":
            return
        fault = self._take_fault("modbus-tcp")
        pdu = self._modbus_pdu(frame[7:], "modbus-tcp", frame, fault)
        if pdu is None:
            return
        unit = frame[6]
        reply = bytearray(frame[:4] + (len(pdu) + 1).to_bytes(2, "big") + bytes([unit]) + pdu)
        if fault is not None:
            if fault.fault is Fault.CORRUPT_CHECKSUM:
                reply[2:4] = b"\x00\x01"  # an invalid protocol id: TCP carries no checksum
            elif fault.fault is Fault.TRUNCATED_REPLY:
                del reply[-2:]
            elif fault.fault is Fault.WRONG_ID:
                reply[6] = (unit + 1) & 0xFF
        out = bytes(reply)
        self._reply(fault, lambda: send(out))

    # ---- CAN ------------------------------------------------------------------------------------
    def _start_can(self) -> None:
        channel = self.config.can_channel or f"inspire-emulator-{os.getpid()}-{next(_channel_ids)}"
        kwargs = {"interface": self.config.can_interface, "channel": channel}
        if self.config.can_interface == "virtual":
            kwargs["receive_own_messages"] = False
        self._can_bus = can.Bus(**kwargs)
        self.can_channel = channel
        t = threading.Thread(target=self._can_serve, name="inspire-emu-can", daemon=True)
        self._threads.append(t)
        t.start()

    def _can_serve(self) -> None:
        bus = self._can_bus
        while not self._stop.is_set():
            try:
                msg = bus.recv(timeout=0.02)
            except (can.CanError, OSError):
                return
            if msg is not None and msg.is_extended_id and not msg.is_remote_frame:
                self._can_request(msg.arbitration_id, bytes(msg.data))

    def _byte_address(self, can_address: int) -> int:
        reg = None
        for base, r in self._can_address_of.items():
            if base <= can_address < base + r.size_bytes:
                reg = (base, r)
        if reg is None:
            return can_address
        base, r = reg
        return r.address + (can_address - base)

    def _can_request(self, can_id: int, data: bytes) -> None:
        hand_id = self.config.hand.hand_id
        try:
            cid = decode_can_id(can_id=can_id)
        except FrameError:
            return
        if cid.hand_id != hand_id or cid.rw not in (CanRw.READ, CanRw.WRITE):
            return  # another hand's, or the wrist's (not emulated)
        address = self._byte_address(cid.address)
        raw = can_id.to_bytes(4, "big") + data
        fault = self._take_fault("can")
        lost = fault is not None and fault.fault is Fault.NO_REPLY
        tag = fault.fault.value if fault else ""
        if cid.rw is CanRw.READ:
            self._record("can", "read", address, b"", raw, not lost, tag)
            if lost or len(data) != 1 or not 1 <= data[0] <= MAX_CAN_DATA:
                return
            reply = self.hand.read_bytes(address=address, num_bytes=data[0])
            if reply is None:
                return
        else:
            ok = not lost and bool(data) and self.hand.write_bytes(address=address, data=data)
            self._record("can", "write", address, data, raw, ok, tag)
            if lost:
                return
            reply = bytes([0x01 if ok else 0x00])
        reply_id = can_id
        if fault is not None:
            if fault.fault is Fault.CORRUPT_CHECKSUM:
                return  # a frame with a bad CRC never leaves the receiving controller
            if fault.fault is Fault.TRUNCATED_REPLY:
                reply = reply[:-1]
            elif fault.fault is Fault.WRONG_ID:
                reply_id = encode_can_id(
                    hand_id=hand_id % 16383 + 1, address=cid.address, rw=cid.rw
                )
        message = can.Message(arbitration_id=reply_id, is_extended_id=True, data=reply)

        def send() -> None:
            with self._can_lock:
                if self._can_bus is not None:
                    self._can_bus.send(message)

        self._reply(fault, send)
