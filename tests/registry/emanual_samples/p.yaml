# Spot checks copied from the e-manual control tables (not from the registry data).
source: "e-manual docs/en/dxl/p/ph54-200-s500-r.md, ph42-020-s300-r.md, pm42-010-s260-r.md, pm54-060-s250-r.md, ph54-100-s500-r.md"
samples:
  - model: PH54-200-S500-R
    number: 2020
    items:
      - [Model Number, 0, 2, R]
      - [Protocol Type, 13, 1, RW]
      - [Homing Offset, 20, 4, RW]
      - [Current Limit, 38, 2, RW]
      - [Startup Configuration, 60, 1, RW]
      - [Shutdown, 63, 1, RW]
      - [Indirect Address 128, 422, 2, RW]
      - [Torque Enable, 512, 1, RW]
      - [Goal Position, 564, 4, RW]
      - [Present Position, 580, 4, R]
      - [Indirect Data 128, 761, 1, RW]
      - [Backup Ready, 878, 1, R]
  - model: PH42-020-S300-R
    number: 2000
    items:
      - [Model Number, 0, 2, R]
      - [Drive Mode, 10, 1, RW]
      - [Moving Threshold, 24, 4, RW]
      - [Max Position Limit, 48, 4, RW]
      - [Indirect Address 1, 168, 2, RW]
      - [Hardware Error Status, 518, 1, R]
      - [Bus Watchdog, 546, 1, RW]
      - [Goal Velocity, 552, 4, RW]
      - [Present Input Voltage, 592, 2, R]
      - [Indirect Data 128, 761, 1, RW]
  - model: PM42-010-S260-R
    number: 2100
    items:
      - [Model Number, 0, 2, R]
      - [Baud Rate, 8, 1, RW]
      - [Acceleration Limit, 40, 4, RW]
      - [External Port Mode 1, 56, 1, RW]
      - [Startup Configuration, 60, 1, RW]
      - [Indirect Address 3, 172, 2, RW]
      - [Velocity I Gain, 524, 2, RW]
      - [Profile Acceleration, 556, 4, RW]
      - [Present PWM, 572, 2, R]
      - [Indirect Data 128, 761, 1, RW]
      - [Backup Ready, 878, 1, R]
  - model: PM54-060-S250-R
    number: 2120
    items:
      - [Model Number, 0, 2, R]
      - [Secondary ID, 12, 1, RW]
      - [Max Voltage Limit, 32, 2, RW]
      - [Velocity Limit, 44, 4, RW]
      - [Indirect Address 128, 422, 2, RW]
      - [LED Blue, 515, 1, RW]
      - [Feedforward 2nd Gain, 536, 2, RW]
      - [Realtime Tick, 568, 2, R]
      - [Position Trajectory, 588, 4, R]
      - [Indirect Data 2, 635, 1, RW]
