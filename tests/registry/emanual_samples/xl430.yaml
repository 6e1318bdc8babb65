# Spot checks copied by hand from the e-manual control tables (not from the data files).
source: "e-manual docs/en/dxl/x/xl430-w250.md (00a4b781), xc430-w150.md (028a13d2), xc430-w240.md (036d44f4)"
samples:
  - model: XL430-W250
    number: 1060
    items:
      - [Model Number, 0, 2, R]
      - [Temperature Limit, 31, 1, RW]
      - [Velocity Limit, 44, 4, RW]
      - [Startup Configuration, 60, 1, RW]
      - [Position D Gain, 80, 2, RW]
      - [Goal Velocity, 104, 4, RW]
      - [Present Load, 126, 2, R]
      - [Backup Ready, 147, 1, R]
      - [Indirect Address 28, 222, 2, RW]
      - [Indirect Data 56, 661, 1, RW]
  - model: XC430-W150
    number: 1070
    items:
      - [Baud Rate, 8, 1, RW]
      - [Return Delay Time, 9, 1, RW]
      - [PWM Limit, 36, 2, RW]
      - [Min Position Limit, 52, 4, RW]
      - [Hardware Error Status, 70, 1, R]
      - [Goal PWM, 100, 2, RW]
      - [Profile Velocity, 112, 4, RW]
      - [Present PWM, 124, 2, R]
      - [Indirect Address 1, 168, 2, RW]
      - [Indirect Address 56, 632, 2, RW]
  - model: XC430-W240
    number: 1080
    items:
      - [Operating Mode, 11, 1, RW]
      - [Min Voltage Limit, 34, 2, RW]
      - [Max Position Limit, 48, 4, RW]
      - [Registered Instruction, 69, 1, R]
      - [Position P Gain, 84, 2, RW]
      - [Moving, 122, 1, R]
      - [Present Load, 126, 2, R]
      - [Velocity Trajectory, 136, 4, R]
      - [Indirect Address 30, 580, 2, RW]
      - [Indirect Data 31, 636, 1, RW]
