# DYNAMIXEL-P (PRO+). Facts from the ROBOTIS e-manual and DynamixelSDK model files; descriptions are our own.
# Format: see SCHEMA.md in this folder.
family: DYNAMIXEL-P
protocol: 2
sources:
- e-manual docs/en/dxl/p/ph42-020-s300-r.md, ph54-100-s500-r.md, ph54-200-s500-r.md, pm42-010-s260-r.md, pm54-040-s250-r.md,
  pm54-060-s250-r.md
- e-manual _includes/en/dxl/p/control_table_8_baud_rate.md, control_table_11_operating_mode.md, control_table_546_bus_watchdog.md
- e-manual _includes/en/dxl/control_table_shutdown.md (PRO/PRO(A)/P bit table)
- DynamixelSDK control_table/ph42_020_s300.model, ph54_100_s500.model, ph54_200_s500.model, pm42_010_s260.model,
  pm54_040_s250.model, pm54_060_s250.model
baud_rates:
  0: 9600
  1: 57600
  2: 115200
  3: 1000000
  4: 2000000
  5: 3000000
  6: 4000000
  7: 4500000
  8: 6000000
  9: 10500000
operating_modes:
  0: Current Control
  1: Velocity Control
  3: Position Control
  4: Extended Position Control
  16: PWM Control
hardware_error_bits:
  0: Input Voltage Error
  1: Motor Hall Sensor Error
  2: Overheating Error
  3: Motor Encoder Error
  4: Electrical Shock Error
  5: Overload Error
items:
- name: Model Number
  address: 0
  size: 2
  access: R
  area: EEPROM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Product model number
- name: Model Information
  address: 2
  size: 4
  access: R
  area: EEPROM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Extra model information
- name: Firmware Version
  address: 6
  size: 1
  access: R
  area: EEPROM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Firmware revision
- name: ID
  address: 7
  size: 1
  access: RW
  area: EEPROM
  initial: 1
  min: 0
  max: 252
  unit: null
  scale: null
  signed: false
  description: Bus identifier of the servo
- name: Baud Rate
  address: 8
  size: 1
  access: RW
  area: EEPROM
  initial: 1
  min: 0
  max: 9
  unit: null
  scale: null
  signed: false
  description: Serial speed code (see baud_rates)
- name: Return Delay Time
  address: 9
  size: 1
  access: RW
  area: EEPROM
  initial: 250
  min: 0
  max: 254
  unit: us
  scale: 2
  signed: false
  description: Wait before answering a packet
- name: Drive Mode
  address: 10
  size: 1
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: Direction and profile option bits
- name: Operating Mode
  address: 11
  size: 1
  access: RW
  area: EEPROM
  initial: 3
  min: 0
  max: 16
  unit: null
  scale: null
  signed: false
  description: Control mode code (see operating_modes)
- name: Secondary ID
  address: 12
  size: 1
  access: RW
  area: EEPROM
  initial: 255
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Extra group ID for shared writes (255 = off)
- name: Protocol Type
  address: 13
  size: 1
  access: RW
  area: EEPROM
  initial: 2
  min: 2
  max: 10
  unit: null
  scale: null
  signed: false
  description: 'Bus protocol: 2 = DYNAMIXEL 2.0, 10 = Modbus-RTU'
- name: Homing Offset
  address: 20
  size: 4
  access: RW
  area: EEPROM
  initial: 0
  min: -2147483648
  max: 2147483647
  unit: deg
  scale: 0.000358620745
  signed: true
  description: Offset added to the reported position
- name: Moving Threshold
  address: 24
  size: 4
  access: RW
  area: EEPROM
  initial: 20
  min: 0
  max: null
  unit: rpm
  scale: 0.01
  signed: false
  description: Speed above which the servo counts as moving
- name: Temperature Limit
  address: 31
  size: 1
  access: RW
  area: EEPROM
  initial: 80
  min: 0
  max: 100
  unit: degC
  scale: 1
  signed: false
  description: Internal temperature that trips the overheat error
- name: Max Voltage Limit
  address: 32
  size: 2
  access: RW
  area: EEPROM
  initial: 350
  min: 150
  max: 350
  unit: V
  scale: 0.1
  signed: false
  description: Upper bound of the supply voltage window
- name: Min Voltage Limit
  address: 34
  size: 2
  access: RW
  area: EEPROM
  initial: 150
  min: 150
  max: 350
  unit: V
  scale: 0.1
  signed: false
  description: Lower bound of the supply voltage window
- name: PWM Limit
  address: 36
  size: 2
  access: RW
  area: EEPROM
  initial: 2009
  min: 0
  max: 2009
  unit: '%'
  scale: 0.0498
  signed: false
  description: Ceiling for Goal PWM
- name: Current Limit
  address: 38
  size: 2
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: null
  unit: mA
  scale: 1
  signed: false
  description: Ceiling for Goal Current
- name: Acceleration Limit
  address: 40
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: null
  unit: rev/min^2
  scale: 1
  signed: false
  description: Ceiling for Profile Acceleration
- name: Velocity Limit
  address: 44
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: null
  unit: rpm
  scale: 0.01
  signed: false
  description: Ceiling for Goal Velocity and Profile Velocity
- name: Max Position Limit
  address: 48
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.000358620745
  signed: true
  description: Upper bound for Goal Position in position mode
- name: Min Position Limit
  address: 52
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.000358620745
  signed: true
  description: Lower bound for Goal Position in position mode
- name: External Port Mode
  address: 56
  size: 1
  count: 4
  first: 1
  access: RW
  area: EEPROM
  initial: 3
  min: 0
  max: 3
  unit: null
  scale: null
  signed: false
  description: Function of an auxiliary port (analog in, digital out/in)
- name: Startup Configuration
  address: 60
  size: 1
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 3
  unit: null
  scale: null
  signed: false
  description: 'Boot options: torque on at start, restore RAM backup'
- name: Shutdown
  address: 63
  size: 1
  access: RW
  area: EEPROM
  initial: 58
  min: 0
  max: 63
  unit: null
  scale: null
  signed: false
  description: Bit mask of errors that switch the torque off
- name: Indirect Address
  address: 168
  size: 2
  count: 128
  first: 1
  access: RW
  area: EEPROM
  initial: null
  min: 512
  max: 1023
  unit: null
  scale: null
  signed: false
  description: Target address mirrored by the matching Indirect Data byte
- name: Torque Enable
  address: 512
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: Motor power on/off; EEPROM is locked while on
- name: LED Red
  address: 513
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Red LED brightness
- name: LED Green
  address: 514
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Green LED brightness
- name: LED Blue
  address: 515
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Blue LED brightness
- name: Status Return Level
  address: 516
  size: 1
  access: RW
  area: RAM
  initial: 2
  min: 0
  max: 2
  unit: null
  scale: null
  signed: false
  description: Which instructions get a status packet
- name: Registered Instruction
  address: 517
  size: 1
  access: R
  area: RAM
  initial: 0
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: 1 while a REG_WRITE waits for ACTION
- name: Hardware Error Status
  address: 518
  size: 1
  access: R
  area: RAM
  initial: 0
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Bit field of active hardware errors (see hardware_error_bits)
- name: Velocity I Gain
  address: 524
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 32767
  unit: null
  scale: null
  signed: false
  description: Integral gain of the speed loop
- name: Velocity P Gain
  address: 526
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 32767
  unit: null
  scale: null
  signed: false
  description: Proportional gain of the speed loop
- name: Position D Gain
  address: 528
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 32767
  unit: null
  scale: null
  signed: false
  description: Derivative gain of the position loop
- name: Position I Gain
  address: 530
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 32767
  unit: null
  scale: null
  signed: false
  description: Integral gain of the position loop
- name: Position P Gain
  address: 532
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 32767
  unit: null
  scale: null
  signed: false
  description: Proportional gain of the position loop
- name: Feedforward 2nd Gain
  address: 536
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 32767
  unit: null
  scale: null
  signed: false
  description: Acceleration feedforward gain
- name: Feedforward 1st Gain
  address: 538
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 32767
  unit: null
  scale: null
  signed: false
  description: Velocity feedforward gain
- name: Bus Watchdog
  address: 546
  size: 1
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 127
  unit: ms
  scale: 20
  signed: true
  description: Stop if the bus is silent this long (0 = off, -1 = tripped)
- name: Goal PWM
  address: 548
  size: 2
  access: RW
  area: RAM
  initial: null
  min: null
  max: null
  unit: '%'
  scale: 0.0498
  signed: true
  limited_by: PWM Limit
  description: Target PWM duty (cap in other modes)
- name: Goal Current
  address: 550
  size: 2
  access: RW
  area: RAM
  initial: null
  min: null
  max: null
  unit: mA
  scale: 1
  signed: true
  limited_by: Current Limit
  description: Target current (cap in other modes)
- name: Goal Velocity
  address: 552
  size: 4
  access: RW
  area: RAM
  initial: null
  min: null
  max: null
  unit: rpm
  scale: 0.01
  signed: true
  limited_by: Velocity Limit
  description: Target speed in velocity mode
- name: Profile Acceleration
  address: 556
  size: 4
  access: RW
  area: RAM
  initial: null
  min: 0
  max: null
  unit: rev/min^2
  scale: 1
  signed: false
  limited_by: Acceleration Limit
  description: Acceleration of the motion profile (0 = none)
- name: Profile Velocity
  address: 560
  size: 4
  access: RW
  area: RAM
  initial: null
  min: 0
  max: null
  unit: rpm
  scale: 0.01
  signed: false
  limited_by: Velocity Limit
  description: Top speed of the motion profile (0 = none)
- name: Goal Position
  address: 564
  size: 4
  access: RW
  area: RAM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.000358620745
  signed: true
  limited_by: Max Position Limit
  description: Target position
- name: Realtime Tick
  address: 568
  size: 2
  access: R
  area: RAM
  initial: null
  min: 0
  max: 32767
  unit: ms
  scale: 1
  signed: false
  description: Free-running millisecond counter
- name: Moving
  address: 570
  size: 1
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: 1 while the servo is moving
- name: Moving Status
  address: 571
  size: 1
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Motion state bits (in position, profile phase, ...)
- name: Present PWM
  address: 572
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: '%'
  scale: 0.0498
  signed: true
  description: PWM duty currently applied
- name: Present Current
  address: 574
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: mA
  scale: 1
  signed: true
  description: Measured motor current
- name: Present Velocity
  address: 576
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: rpm
  scale: 0.01
  signed: true
  description: Measured speed
- name: Present Position
  address: 580
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.000358620745
  signed: true
  description: Measured position
- name: Velocity Trajectory
  address: 584
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: rpm
  scale: 0.01
  signed: true
  description: Speed set-point from the profile generator
- name: Position Trajectory
  address: 588
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.000358620745
  signed: true
  description: Position set-point from the profile generator
- name: Present Input Voltage
  address: 592
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: V
  scale: 0.1
  signed: false
  description: Measured supply voltage
- name: Present Temperature
  address: 594
  size: 1
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: degC
  scale: 1
  signed: false
  description: Measured internal temperature
- name: External Port Data
  address: 600
  size: 2
  count: 4
  first: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 4095
  unit: null
  scale: null
  signed: false
  description: Value of an auxiliary port (read-only in input modes)
- name: Indirect Data
  address: 634
  size: 1
  count: 128
  first: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Byte forwarded to the address held in the matching Indirect Address
- name: Backup Ready
  address: 878
  size: 1
  access: R
  area: RAM
  initial: null
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: 1 when a RAM backup is stored
models:
- name: PH42-020-S300-R
  number: 2000
  overrides:
    Model Number: {initial: 2000}
    Homing Offset: {scale: 0.000592592593}
    Goal Position: {scale: 0.000592592593, min: -303750, max: 303750}
    Present Position: {scale: 0.000592592593}
    Position Trajectory: {scale: 0.000592592593}
    Max Position Limit: {scale: 0.000592592593, initial: 303454, min: -303750, max: 303750}
    Min Position Limit: {scale: 0.000592592593, initial: -303454, min: -303750, max: 303750}
    Drive Mode: {max: 1}
    Moving Threshold: {initial: 20, max: 2920}
    Current Limit: {initial: 4500, max: 4500}
    Acceleration Limit: {initial: 10765, max: 4306173}
    Velocity Limit: {initial: 2920, max: 2920}
    Velocity I Gain: {initial: 502}
    Velocity P Gain: {initial: 1332}
    Position P Gain: {initial: 879}
    Position D Gain: {initial: 0}
    Position I Gain: {initial: 0}
    Feedforward 2nd Gain: {initial: 0}
    Feedforward 1st Gain: {initial: 0}
    Bus Watchdog: {initial: 0}
  omit: []
  notes: Stored page revision lists neither Startup Configuration(60) nor Backup Ready(878); kept from the SDK model
    file and sibling P pages.
- name: PH54-100-S500-R
  number: 2010
  overrides:
    Model Number: {initial: 2010}
    Homing Offset: {scale: 0.000358620745}
    Goal Position: {scale: 0.000358620745, min: -501923, max: 501923}
    Present Position: {scale: 0.000358620745}
    Position Trajectory: {scale: 0.000358620745}
    Max Position Limit: {scale: 0.000358620745, initial: 501433, min: -501923, max: 501923}
    Min Position Limit: {scale: 0.000358620745, initial: -501433, min: -501923, max: 501923}
    Drive Mode: {max: 13}
    Moving Threshold: {initial: 20, max: 2920}
    Current Limit: {initial: 15900, max: 15900}
    Acceleration Limit: {initial: 4255632, max: 4255632}
    Velocity Limit: {initial: 2920, max: 2920}
    Velocity I Gain: {initial: 1290}
    Velocity P Gain: {initial: 3593}
    Position P Gain: {initial: 502}
    Position D Gain: {initial: 0}
    Position I Gain: {initial: 0}
    Feedforward 2nd Gain: {initial: 0}
    Feedforward 1st Gain: {initial: 0}
    Bus Watchdog: {initial: 0}
  omit: []
  notes: null
- name: PH54-200-S500-R
  number: 2020
  overrides:
    Model Number: {initial: 2020}
    Homing Offset: {scale: 0.000358620745}
    Goal Position: {scale: 0.000358620745, min: -501923, max: 501923}
    Present Position: {scale: 0.000358620745}
    Position Trajectory: {scale: 0.000358620745}
    Max Position Limit: {scale: 0.000358620745, initial: 501433, min: -501923, max: 501923}
    Min Position Limit: {scale: 0.000358620745, initial: -501433, min: -501923, max: 501923}
    Drive Mode: {max: 13}
    Moving Threshold: {initial: 20, max: 2900}
    Current Limit: {initial: 22740, max: 22740}
    Acceleration Limit: {initial: 3992644, max: 3992644}
    Velocity Limit: {initial: 2900, max: 2900}
    Velocity I Gain: {initial: 2209}
    Velocity P Gain: {initial: 6153}
    Position P Gain: {initial: 314}
    Position D Gain: {initial: 0}
    Position I Gain: {initial: 0}
    Feedforward 2nd Gain: {initial: 0}
    Feedforward 1st Gain: {initial: 0}
    Bus Watchdog: {initial: 0}
    Shutdown: {initial: 52}
  omit: []
  notes: Shutdown default 52 on this page (58 on the other P pages).
- name: PM42-010-S260-R
  number: 2100
  overrides:
    Model Number: {initial: 2100}
    Homing Offset: {scale: 0.000683924358}
    Goal Position: {scale: 0.000683924358, min: -263187, max: 263187}
    Present Position: {scale: 0.000683924358}
    Position Trajectory: {scale: 0.000683924358}
    Max Position Limit: {scale: 0.000683924358, initial: 262931, min: -263187, max: 263187}
    Min Position Limit: {scale: 0.000683924358, initial: -262931, min: -263187, max: 263187}
    Drive Mode: {max: 13}
    Moving Threshold: {initial: 20, max: 2600}
    Current Limit: {initial: 1461, max: 1461}
    Acceleration Limit: {initial: 4346756, max: 4346756}
    Velocity Limit: {initial: 2600, max: 2600}
    Velocity I Gain: {initial: 6740}
    Velocity P Gain: {initial: 2145}
    Position P Gain: {initial: 1061}
    Position D Gain: {initial: 0}
    Position I Gain: {initial: 0}
    Feedforward 2nd Gain: {initial: 0}
    Feedforward 1st Gain: {initial: 0}
    Bus Watchdog: {initial: 0}
  omit: []
  notes: null
- name: PM54-040-S250-R
  number: 2110
  overrides:
    Model Number: {initial: 2110}
    Homing Offset: {scale: 0.000715942041}
    Goal Position: {scale: 0.000715942041, min: -251417, max: 251417}
    Present Position: {scale: 0.000715942041}
    Position Trajectory: {scale: 0.000715942041}
    Max Position Limit: {scale: 0.000715942041, initial: 251173, min: -251417, max: 251417}
    Min Position Limit: {scale: 0.000715942041, initial: -251173, min: -251417, max: 251417}
    Drive Mode: {max: 1}
    Moving Threshold: {initial: 20, max: 2840}
    Current Limit: {initial: 4470, max: 4470}
    Acceleration Limit: {initial: 11037, max: 4414976}
    Velocity Limit: {initial: 2840, max: 2840}
    Velocity I Gain: {initial: 408}
    Velocity P Gain: {initial: 1137}
    Position P Gain: {initial: 502}
    Position D Gain: {initial: 0}
    Position I Gain: {initial: 0}
    Feedforward 2nd Gain: {initial: 0}
    Feedforward 1st Gain: {initial: 0}
    Bus Watchdog: {initial: 0}
  omit: []
  notes: Stored page revision does not list Startup Configuration(60); kept from the SDK model file.
- name: PM54-060-S250-R
  number: 2120
  overrides:
    Model Number: {initial: 2120}
    Homing Offset: {scale: 0.000715942041}
    Goal Position: {scale: 0.000715942041, min: -251417, max: 251417}
    Present Position: {scale: 0.000715942041}
    Position Trajectory: {scale: 0.000715942041}
    Max Position Limit: {scale: 0.000715942041, initial: 251173, min: -251417, max: 251417}
    Min Position Limit: {scale: 0.000715942041, initial: -251173, min: -251417, max: 251417}
    Drive Mode: {max: 1}
    Moving Threshold: {initial: 20, max: 2830}
    Current Limit: {initial: 7980, max: 7980}
    Acceleration Limit: {initial: 11145, max: 4457932}
    Velocity Limit: {initial: 2830, max: 2830}
    Velocity I Gain: {initial: 813}
    Velocity P Gain: {initial: 2265}
    Position P Gain: {initial: 502}
    Position D Gain: {initial: 0}
    Position I Gain: {initial: 0}
    Feedforward 2nd Gain: {initial: 0}
    Feedforward 1st Gain: {initial: 0}
    Bus Watchdog: {initial: 0}
  omit: []
  notes: Stored page revision does not list Startup Configuration(60); kept from the SDK model file.
notes:
- 'DYNAMIXEL-P (formerly PRO+): the PRO(A) layout plus Protocol Type(13), Startup Configuration(60) and Backup Ready(878).'
- 'Startup Configuration and Backup Ready: present in the SDK model files of all six models and on the PH54-100/PH54-200/PM42
  pages, missing from the stored PH42-020 (both) and PM54-040/PM54-060 (Startup Configuration) page revisions. We
  keep them for all models: the SDK is newer than those page revisions and the layout is shared.'
- 'Startup Configuration: the pages give the range as "3"; we record 0~3 (two option bits).'
- 'Secondary ID: spelled "Secondary(Shadow) ID" / "Sencondary(Shadow) ID" on some pages, "Secondary ID" on others
  and in the SDK; we use "Secondary ID".'
- 'PWM unit: 0.0498 % per step on PH54-200/PH54-100/PM42 pages, 0.498 % on PH42/PM54 pages; 2,009 x 0.0498 = 100
  %, so 0.498 is a typo.'
- 'Moving Threshold max: PH54-200 table says 0~2,900 while its text says 0~2,920; table used.'
- SDK aliases Indirect Address Write/Read (168/296) and Indirect Data Write/Read (634/698) are copies 1 and 65 of
  the 128-entry blocks.
- Protocol Type 10 switches the bus to Modbus-RTU; the Modbus register map is not recorded here.
- 'External Port Data: e-manual access is R/RW (read-only in input modes); recorded as RW.'
