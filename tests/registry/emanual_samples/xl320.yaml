# Spot checks copied by hand from the e-manual control table (not from the data file).
source: "e-manual docs/en/dxl/x/xl320.md (revision 664d5dc)"
samples:
  - model: XL-320
    number: 350
    items:
      - [Model Number, 0, 2, R]
      - [Baud Rate, 4, 1, RW]
      - [CW Angle Limit, 6, 2, RW]
      - [Control Mode, 11, 1, RW]
      - [Max Voltage Limit, 14, 1, RW]
      - [Max Torque, 15, 2, RW]
      - [Shutdown, 18, 1, RW]
      - [Torque Enable, 24, 1, RW]
      - [P Gain, 29, 1, RW]
      - [Goal Position, 30, 2, RW]
      - [Torque Limit, 35, 2, RW]
      - [Present Load, 41, 2, R]
      - [Present Voltage, 45, 1, R]
      - [Registered, 47, 1, R]
      - [Hardware Error Status, 50, 1, R]
      - [Punch, 51, 2, RW]
