# Spot checks copied from the e-manual control tables (not from the registry data).
source: "e-manual docs/en/dxl/pro/h54-200-s500-r.md, m42-10-s260-r.md, l54-30-s400-r.md, l42-10-s300-r.md; docs/kr/dxl/pro/h42-20-s300-r.md"
samples:
  - model: H54-200-S500-R
    number: 54024
    items:
      - [Model Number, 0, 2, R]
      - [Baud Rate, 8, 1, RW]
      - [Homing Offset, 13, 4, RW]
      - [Torque Limit, 30, 2, RW]
      - [Shutdown, 48, 1, RW]
      - [Indirect Address 256, 559, 2, RW]
      - [Torque Enable, 562, 1, RW]
      - [Goal Position, 596, 4, RW]
      - [Present Position, 611, 4, R]
      - [Indirect Data 256, 889, 1, RW]
      - [Hardware Error Status, 892, 1, R]
  - model: M42-10-S260-R
    number: 43288
    items:
      - [Model Number, 0, 2, R]
      - [Operating Mode, 11, 1, RW]
      - [Velocity Limit, 32, 4, RW]
      - [Min Position Limit, 40, 4, RW]
      - [Indirect Address 1, 49, 2, RW]
      - [Velocity P Gain, 588, 2, RW]
      - [Goal Torque, 604, 2, RW]
      - [Present Current, 621, 2, R]
      - [Registered Instruction, 890, 1, R]
      - [Status Return Level, 891, 1, RW]
      - [Hardware Error Status, 892, 1, R]
  - model: L54-30-S400-R
    number: 37928
    items:
      - [Model Number, 0, 2, R]
      - [Moving Threshold, 17, 4, RW]
      - [Max Voltage Limit, 22, 2, RW]
      - [Max Position Limit, 36, 4, RW]
      - [Indirect Address 256, 559, 2, RW]
      - [LED Blue, 565, 1, RW]
      - [Goal Acceleration, 606, 4, RW]
      - [Present Temperature, 625, 1, R]
      - [Indirect Data 1, 634, 1, RW]
      - [Hardware Error Status, 892, 1, R]
  - model: L42-10-S300-R
    number: 35072
    items:
      - [Model Number, 0, 2, R]
      - [Return Delay Time, 9, 1, RW]
      - [Acceleration Limit, 26, 4, RW]
      - [Torque Limit, 30, 2, RW]
      - [Position P Gain, 594, 2, RW]
      - [Goal Velocity, 600, 4, RW]
      - [Moving, 610, 1, R]
      - [Indirect Data 256, 889, 1, RW]
      - [Hardware Error Status, 892, 1, R]
  - model: H42-20-S300-R
    number: 51200
    items:
      - [Model Number, 0, 2, R]
      - [Temperature Limit, 21, 1, RW]
      - [Min Voltage Limit, 24, 2, RW]
      - [Indirect Address 3, 53, 2, RW]
      - [Velocity I Gain, 586, 2, RW]
      - [Present Velocity, 615, 4, R]
      - [Present Input Voltage, 623, 2, R]
      - [Indirect Data 3, 636, 1, RW]
      - [Hardware Error Status, 892, 1, R]
