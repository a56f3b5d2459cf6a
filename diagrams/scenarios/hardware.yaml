# The real station: a Kinova Gen3 7-DoF through the Kortex API, the Inspire FTP over Modbus
# TCP at its factory address, and a RealSense D455 (first device found). Set the addresses
# and the camera's pose X_PB (hand-eye calibration: omnidex_drake.perception.hand_eye) for
# your cell; the Kortex API and pyrealsense2 must be installed (the drivers say how when they
# are not). Run with: omnidex grasp --hardware --scenario diagrams/scenarios/hardware.yaml ...
hand: {model: inspire}
objects:
  - {model: can, place_at_grasp_center: true}
drivers:
  arm: !KinovaArmDriver
    kortex: {ip: 192.168.1.10, username: admin, password: admin}
    period_s: 0.02
  hand: !InspireHandDriver
    transport: !ModbusTcpTransportConfig {host: 192.168.11.210, port: 6000, timeout_s: 0.015}
    driver: {period_s: 0.02, safe_action: hold, watchdog_periods: 0, stale_periods: 2}
  camera: !RealSenseDriver
    # a dead camera blocks each poll up to timeout_ms: keep it short in the control loop
    realsense: {serial_number: "", width: 640, height: 480, fps: 30, timeout_ms: 100}
