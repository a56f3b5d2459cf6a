# Hardware in the loop: the default station (Gen3 7-DoF + Inspire FTP over a soup can) on its
# hardware drivers, each served by the project's emulator (emulate: true), so that
#   omnidex grasp --hardware --scenario diagrams/scenarios/hil.yaml --grasp GRASP.json --out DIR
# runs the same execution diagram as the simulation, in real time, against the Inspire
# emulator over the RS485 register protocol (a pseudo-terminal) and the emulated Gen3.
# For real devices see diagrams/scenarios/hardware.yaml.
hand: {model: inspire}
objects:
  - {model: can, place_at_grasp_center: true}
cameras: {}
drivers:
  arm: !KinovaArmDriver
    period_s: 0.02
    emulate: true
  hand: !InspireHandDriver
    # !SerialTransportConfig, !ModbusRtuTransportConfig, !ModbusTcpTransportConfig or
    # !CanTransportConfig: the emulator serves the link named here. The emulator answers from a
    # thread of this process, which shares the machine's cores with the real-time loop and
    # whatever else runs: on a loaded 2-core machine replies came later than 15 ms (two busy
    # processes beside it, 2026-12-22), so this emulated link waits 100 ms with one retry, and
    # data count as stale only after eight periods without a successful poll. Real devices
    # (hardware.yaml) answer within milliseconds and keep tight timeouts, so a lost reply is
    # known in the same update (hardware/hil.py DEFAULT_TIMEOUT_S).
    transport: !SerialTransportConfig {timeout_s: 0.1, retries: 1}
    # 40 ms: a 2-core machine running other work keeps up with it; real links manage 20 ms.
    driver: {period_s: 0.04, safe_action: hold, stale_periods: 8}
    emulate: true
