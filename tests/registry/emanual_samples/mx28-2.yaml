# Spot checks copied by hand from the e-manual control table (not from the data file).
source: "e-manual docs/en/dxl/mx/mx-28-2.md (revision 203f49b)"
samples:
  - model: MX-28(2.0)
    number: 30
    items:
      - [Model Number, 0, 2, R]
      - [Baud Rate, 8, 1, RW]
      - [Protocol Type, 13, 1, RW]
      - [Acceleration Limit, 40, 4, RW]
      - [Velocity Limit, 44, 4, RW]
      - [Shutdown, 63, 1, RW]
      - [Hardware Error Status, 70, 1, R]
      - [BUS Watchdog, 98, 1, RW]
      - [Goal PWM, 100, 2, RW]
      - [Goal Velocity, 104, 4, RW]
      - [Present Load, 126, 2, R]
      - [Present Temperature, 146, 1, R]
      - [Indirect Address 1, 168, 2, RW]
      - [Indirect Data 28, 251, 1, RW]
      - [Indirect Address 29, 578, 2, RW]
      - [Indirect Address 56, 632, 2, RW]
      - [Indirect Data 29, 634, 1, RW]
      - [Indirect Data 56, 661, 1, RW]
