# Spot checks copied by hand from the e-manual control tables (not from the data files).
source: "e-manual docs/en/dxl/x/xl330-m288.md, xl330-m077.md, xc330-m181.md, xc330-m288.md, xc330-t181.md, xc330-t288.md"
samples:
  - model: XL330-M288
    number: 1200
    items:
      - [Model Number, 0, 2, R]
      - [Baud Rate, 8, 1, RW]
      - [Homing Offset, 20, 4, RW]
      - [Startup Configuration, 60, 1, RW]
      - [Shutdown, 63, 1, RW]
      - [Torque Enable, 64, 1, RW]
      - [Goal Current, 102, 2, RW]
      - [Goal Position, 116, 4, RW]
      - [Present Position, 132, 4, R]
      - [Backup Ready, 147, 1, R]
      - [Indirect Address 1, 168, 2, RW]
      - [Indirect Address 20, 206, 2, RW]
      - [Indirect Data 1, 208, 1, RW]
      - [Indirect Data 20, 227, 1, RW]
  - model: XL330-M077
    number: 1190
    items:
      - [Firmware Version, 6, 1, R]
      - [Current Limit, 38, 2, RW]
      - [Velocity Limit, 44, 4, RW]
      - [PWM Slope, 62, 1, RW]
      - [Registered Instruction, 69, 1, R]
      - [Bus Watchdog, 98, 1, RW]
      - [Profile Acceleration, 108, 4, RW]
      - [Realtime Tick, 120, 2, R]
      - [Present Temperature, 146, 1, R]
      - [Indirect Address 19, 204, 2, RW]
      - [Indirect Data 20, 227, 1, RW]
  - model: XC330-M181
    number: 1230
    items:
      - [Drive Mode, 10, 1, RW]
      - [Protocol Type, 13, 1, RW]
      - [Max Voltage Limit, 32, 2, RW]
      - [Min Position Limit, 52, 4, RW]
      - [Hardware Error Status, 70, 1, R]
      - [Velocity I Gain, 76, 2, RW]
      - [Present Current, 126, 2, R]
      - [Present Input Voltage, 144, 2, R]
      - [Backup Ready, 147, 1, R]
      - [Indirect Address 18, 202, 2, RW]
      - [Indirect Data 19, 226, 1, RW]
      - [Indirect Data 20, 227, 1, RW]
  - model: XC330-T288
    number: 1220
    items:
      - [Secondary(Shadow) ID, 12, 1, RW]
      - [Moving Threshold, 24, 4, RW]
      - [Temperature Limit, 31, 1, RW]
      - [PWM Limit, 36, 2, RW]
      - [LED, 65, 1, RW]
      - [Position P Gain, 84, 2, RW]
      - [Goal PWM, 100, 2, RW]
      - [Moving Status, 123, 1, R]
      - [Position Trajectory, 140, 4, R]
      - [Indirect Address 2, 170, 2, RW]
      - [Indirect Data 20, 227, 1, RW]
  - model: XC330-T181
    number: 1210
    items:
      - [ID, 7, 1, RW]
      - [Operating Mode, 11, 1, RW]
      - [Max Position Limit, 48, 4, RW]
      - [Status Return Level, 68, 1, RW]
      - [Feedforward 1st Gain, 90, 2, RW]
      - [Goal Velocity, 104, 4, RW]
      - [Profile Velocity, 112, 4, RW]
      - [Present Velocity, 128, 4, R]
      - [Indirect Address 3, 172, 2, RW]
      - [Indirect Data 18, 225, 1, RW]
      - [Indirect Data 20, 227, 1, RW]
  - model: XC330-M288
    number: 1240
    items:
      - [Return Delay Time, 9, 1, RW]
      - [Min Voltage Limit, 34, 2, RW]
      - [Position D Gain, 80, 2, RW]
      - [Feedforward 2nd Gain, 88, 2, RW]
      - [Moving, 122, 1, R]
      - [Present PWM, 124, 2, R]
      - [Velocity Trajectory, 136, 4, R]
      - [Indirect Address 20, 206, 2, RW]
      - [Indirect Data 3, 210, 1, RW]
      - [Indirect Data 20, 227, 1, RW]
