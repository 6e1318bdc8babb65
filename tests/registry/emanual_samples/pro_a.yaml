# Spot checks copied from the e-manual control tables (not from the registry data).
source: "e-manual docs/en/dxl/pro/h54-200-s500-ra.md, h42-20-s300-ra.md, m42-10-s260-ra.md, m54-40-s250-ra.md"
samples:
  - model: H54-200-S500-R(A)
    number: 54025
    items:
      - [Model Number, 0, 2, R]
      - [Drive Mode, 10, 1, RW]
      - [Secondary ID, 12, 1, RW]
      - [Homing Offset, 20, 4, RW]
      - [Current Limit, 38, 2, RW]
      - [Shutdown, 63, 1, RW]
      - [Indirect Address 128, 422, 2, RW]
      - [Torque Enable, 512, 1, RW]
      - [Hardware Error Status, 518, 1, R]
      - [Bus Watchdog, 546, 1, RW]
      - [Goal Position, 564, 4, RW]
      - [Present Temperature, 594, 1, R]
      - [Indirect Data 128, 761, 1, RW]
  - model: H42-20-S300-R(A)
    number: 51201
    items:
      - [Model Number, 0, 2, R]
      - [Moving Threshold, 24, 4, RW]
      - [PWM Limit, 36, 2, RW]
      - [Max Position Limit, 48, 4, RW]
      - [Indirect Address 1, 168, 2, RW]
      - [Status Return Level, 516, 1, RW]
      - [Position P Gain, 532, 2, RW]
      - [Goal Current, 550, 2, RW]
      - [Present Position, 580, 4, R]
      - [Velocity Trajectory, 584, 4, R]
      - [Indirect Data 128, 761, 1, RW]
  - model: M42-10-S260-R(A)
    number: 43289
    items:
      - [Model Number, 0, 2, R]
      - [Baud Rate, 8, 1, RW]
      - [Temperature Limit, 31, 1, RW]
      - [Velocity Limit, 44, 4, RW]
      - [External Port Mode 4, 59, 1, RW]
      - [Indirect Address 3, 172, 2, RW]
      - [Feedforward 1st Gain, 538, 2, RW]
      - [Profile Velocity, 560, 4, RW]
      - [Realtime Tick, 568, 2, R]
      - [Moving Status, 571, 1, R]
      - [Indirect Data 1, 634, 1, RW]
  - model: M54-40-S250-R(A)
    number: 46097
    items:
      - [Model Number, 0, 2, R]
      - [Operating Mode, 11, 1, RW]
      - [Acceleration Limit, 40, 4, RW]
      - [Min Position Limit, 52, 4, RW]
      - [Indirect Address 128, 422, 2, RW]
      - [LED Green, 514, 1, RW]
      - [Registered Instruction, 517, 1, R]
      - [Position I Gain, 530, 2, RW]
      - [Goal PWM, 548, 2, RW]
      - [Present Current, 574, 2, R]
