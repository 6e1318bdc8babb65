# Spot checks copied from the e-manual control tables (not from the registry data).
# Only newer-format page revisions (whose sizes match the SDK) and items without known typos are used.
source: "e-manual docs/en/dxl/y/ym080-230-r099-rh.md, ym070-210-b001-rh.md, ym080-230-a099-rh.md, ym070-210-a099-rh.md"
samples:
  - model: YM080-230-R099-RH
    number: 4150
    items:
      - [Model Number, 0, 2, R]
      - [Bus Watchdog, 8, 2, RW]
      - [Baud Rate (Bus), 12, 1, RW]
      - [Min Voltage Limit, 62, 2, RW]
      - [Overexcitation Time, 112, 2, RW]
      - [Hybrid Save, 170, 1, RW]
      - [Indirect Address 128, 510, 2, RW]
      - [Torque Enable, 512, 1, RW]
      - [Goal Current, 526, 2, RW]
      - [Present Position, 552, 4, R]
      - [Indirect Data 128, 761, 1, RW]
      - [Backup Ready, 919, 1, R]
  - model: YM070-210-B001-RH
    number: 4010
    items:
      - [Model Number, 0, 2, R]
      - [Status Return Level, 15, 1, RW]
      - [In-Position Threshold, 40, 4, RW]
      - [Motor Temperature Limit, 57, 1, RW]
      - [Current Limit, 66, 2, RW]
      - [Brake Delay, 106, 2, RW]
      - [Error Code History 16, 169, 1, R]
      - [Velocity I Gain, 212, 4, RW]
      - [Profile Time, 252, 4, RW]
      - [Indirect Address 128, 510, 2, RW]
      - [Present Motor Temperature, 571, 1, R]
      - [Indirect Data 128, 761, 1, RW]
      - [Backup Ready, 919, 1, R]
  - model: YM080-230-A099-RH
    number: 4170
    items:
      - [Model Number, 0, 2, R]
      - [Registered Instruction, 16, 1, R]
      - [Position Limit Threshold, 38, 2, RW]
      - [Following Error Threshold, 44, 4, RW]
      - [Inverter Temperature Limit, 56, 1, RW]
      - [Electronic GearRatio Numerator, 96, 4, RW]
      - [Controller State, 152, 1, R]
      - [Error Code, 153, 1, R]
      - [Position FF Gain, 236, 4, RW]
  - model: YM070-210-A099-RH
    number: 4050
    items:
      - [Model Number, 0, 2, R]
      - [Bus Watchdog, 8, 2, RW]
      - [Drive Mode, 32, 1, RW]
      - [Indirect Address 127, 508, 2, RW]
      - [LED, 513, 1, RW]
      - [Velocity Offset, 520, 4, RW]
      - [Goal PWM, 524, 2, RW]
      - [Goal Position, 532, 4, RW]
      - [Moving Status, 541, 1, R]
      - [Present Input Voltage, 568, 2, R]
