# Spot checks copied by hand from the e-manual control tables (not from the data files).
source: "e-manual docs/en/dxl/x/xm430-w350.md (08551725), xh430-w210.md (028a13d2), xw430-t333.md (12b303b4), xd430-t210.md (036d44f4)"
samples:
  - model: XM430-W350
    number: 1020
    items:
      - [Model Number, 0, 2, R]
      - [ID, 7, 1, RW]
      - [Current Limit, 38, 2, RW]
      - [Velocity Limit, 44, 4, RW]
      - [Shutdown, 63, 1, RW]
      - [LED, 65, 1, RW]
      - [Goal Current, 102, 2, RW]
      - [Goal Position, 116, 4, RW]
      - [Present Current, 126, 2, R]
      - [Present Temperature, 146, 1, R]
      - [Indirect Address 1, 168, 2, RW]
      - [Indirect Data 29, 634, 1, RW]
      - [Indirect Data 56, 661, 1, RW]
  - model: XH430-W210
    number: 1010
    items:
      - [Secondary(Shadow) ID, 12, 1, RW]
      - [Protocol Type, 13, 1, RW]
      - [Homing Offset, 20, 4, RW]
      - [Startup Configuration, 60, 1, RW]
      - [Bus Watchdog, 98, 1, RW]
      - [Realtime Tick, 120, 2, R]
      - [Moving Status, 123, 1, R]
      - [Backup Ready, 147, 1, R]
      - [Indirect Address 56, 632, 2, RW]
  - model: XW430-T333
    number: 1270
    items:
      - [Model Number, 0, 2, R]
      - [Drive Mode, 10, 1, RW]
      - [Current Limit, 38, 2, RW]
      - [Torque Enable, 64, 1, RW]
      - [Status Return Level, 68, 1, RW]
      - [Present Position, 132, 4, R]
      - [Position Trajectory, 140, 4, R]
      - [Backup Ready, 147, 1, R]
      - [Indirect Address 29, 578, 2, RW]
      - [Indirect Data 31, 636, 1, RW]
  - model: XD430-T210
    number: 1011
    items:
      - [Model Information, 2, 4, R]
      - [Moving Threshold, 24, 4, RW]
      - [Max Voltage Limit, 32, 2, RW]
      - [Velocity I Gain, 76, 2, RW]
      - [Feedforward 1st Gain, 90, 2, RW]
      - [Goal PWM, 100, 2, RW]
      - [Profile Acceleration, 108, 4, RW]
      - [Present Input Voltage, 144, 2, R]
      - [Indirect Data 1, 224, 1, RW]
      - [Indirect Data 28, 251, 1, RW]
