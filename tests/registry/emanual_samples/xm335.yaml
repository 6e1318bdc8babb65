# Spot checks copied by hand from the e-manual control table (not from the data file).
source: "e-manual docs/en/dxl/x/xm335-t323.md (revision 01268dc)"
samples:
  - model: XM335-T323
    number: 1710
    items:
      - [Model Number, 0, 2, R]
      - [Baud Rate, 8, 1, RW]
      - [Drive Mode, 10, 1, RW]
      - [Current Limit, 38, 2, RW]
      - [Max Position Limit, 48, 4, RW]
      - [Startup Configuration, 60, 1, RW]
      - [Torque Enable, 64, 1, RW]
      - [Goal Current, 102, 2, RW]
      - [Present Position, 132, 4, R]
      - [Backup Ready, 147, 1, R]
      - [Indirect Address 1, 168, 2, RW]
      - [Indirect Address 28, 222, 2, RW]
      - [Indirect Data 1, 224, 1, RW]
      - [Indirect Data 28, 251, 1, RW]
