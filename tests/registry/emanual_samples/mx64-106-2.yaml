# Spot checks copied by hand from the e-manual control tables (not from the data file).
source: "e-manual docs/en/dxl/mx/mx-64-2.md (revision 07a9912) and mx-106-2.md (revision 79c049e)"
samples:
  - model: MX-64(2.0)
    number: 311
    items:
      - [Model Number, 0, 2, R]
      - [Return Delay Time, 9, 1, RW]
      - [Homing Offset, 20, 4, RW]
      - [Current Limit, 38, 2, RW]
      - [Acceleration Limit, 40, 4, RW]
      - [Min Position Limit, 52, 4, RW]
      - [Torque Enable, 64, 1, RW]
      - [Goal Current, 102, 2, RW]
      - [Present Current, 126, 2, R]
      - [Present Input Voltage, 144, 2, R]
      - [Indirect Address 28, 222, 2, RW]
      - [Indirect Data 1, 224, 1, RW]
      - [Indirect Address 29, 578, 2, RW]
      - [Indirect Data 56, 661, 1, RW]
  - model: MX-106(2.0)
    number: 321
    items:
      - [Model Number, 0, 2, R]
      - [Drive Mode, 10, 1, RW]
      - [Moving Threshold, 24, 4, RW]
      - [Max Voltage Limit, 32, 2, RW]
      - [Current Limit, 38, 2, RW]
      - [Shutdown, 63, 1, RW]
      - [Velocity I Gain, 76, 2, RW]
      - [BUS Watchdog, 98, 1, RW]
      - [Profile Velocity, 112, 4, RW]
      - [Realtime Tick, 120, 2, R]
      - [Present Current, 126, 2, R]
      - [Position Trajectory, 140, 4, R]
      - [Present Temperature, 146, 1, R]
      - [Indirect Address 1, 168, 2, RW]
      - [Indirect Data 28, 251, 1, RW]
      - [Indirect Address 56, 632, 2, RW]
      - [Indirect Data 56, 661, 1, RW]
