# Spot checks copied by hand from the e-manual control tables (not from the data files).
source: "e-manual docs/en/dxl/x/xm540-w270.md (028a13d2), xm540-w150.md (486d85b1), xh540-v150.md (0bfde4c6), xw540-t140.md (028a13d2)"
samples:
  - model: XM540-W270
    number: 1120
    items:
      - [Model Number, 0, 2, R]
      - [External Port Mode 1, 56, 1, RW]
      - [External Port Mode 3, 58, 1, RW]
      - [Startup Configuration, 60, 1, RW]
      - [Goal Current, 102, 2, RW]
      - [Present Current, 126, 2, R]
      - [Backup Ready, 147, 1, R]
      - [External Port Data 1, 152, 2, RW]
      - [External Port Data 3, 156, 2, RW]
      - [Indirect Address 1, 168, 2, RW]
      - [Indirect Data 28, 251, 1, RW]
  - model: XM540-W150
    number: 1130
    items:
      - [Model Number, 0, 2, R]
      - [Current Limit, 38, 2, RW]
      - [External Port Mode 2, 57, 1, RW]
      - [Shutdown, 63, 1, RW]
      - [LED, 65, 1, RW]
      - [Goal Velocity, 104, 4, RW]
      - [External Port Data 2, 154, 2, RW]
      - [Indirect Address 56, 632, 2, RW]
      - [Indirect Data 56, 661, 1, RW]
  - model: XH540-V150
    number: 1150
    items:
      - [Drive Mode, 10, 1, RW]
      - [Max Voltage Limit, 32, 2, RW]
      - [Current Limit, 38, 2, RW]
      - [Velocity P Gain, 78, 2, RW]
      - [Profile Velocity, 112, 4, RW]
      - [Present Velocity, 128, 4, R]
      - [Present Temperature, 146, 1, R]
      - [External Port Data 2, 154, 2, RW]
      - [Indirect Address 31, 582, 2, RW]
  - model: XW540-T140
    number: 1180
    items:
      - [Model Number, 0, 2, R]
      - [Secondary(Shadow) ID, 12, 1, RW]
      - [Velocity Limit, 44, 4, RW]
      - [Startup Configuration, 60, 1, RW]
      - [Torque Enable, 64, 1, RW]
      - [Status Return Level, 68, 1, RW]
      - [Goal Position, 116, 4, RW]
      - [Backup Ready, 147, 1, R]
      - [Indirect Address 1, 168, 2, RW]
      - [Indirect Data 31, 636, 1, RW]
