# X540 control table (XM/XH/XD/XW540). Facts from the ROBOTIS e-manual and
# DynamixelSDK; see sources and notes. Descriptions are our own.
family: X540
protocol: 2
sources:
- e-manual docs/en/dxl/x/xm540-w150.md (commits 089162d6, 486d85b1)
- e-manual docs/en/dxl/x/xm540-w270.md (commit 028a13d2)
- e-manual docs/en/dxl/x/xh540-w150.md (commit 028a13d2)
- e-manual docs/en/dxl/x/xh540-w270.md (commit 028a13d2)
- e-manual docs/en/dxl/x/xh540-v150.md (commit 0bfde4c6)
- e-manual docs/en/dxl/x/xh540-v270.md (commit 1cf2abe6)
- e-manual docs/en/dxl/x/xd540-t150.md (commit 036d44f4)
- e-manual docs/en/dxl/x/xd540-t270.md (commits b0f9fcc7, 1a5ff326)
- e-manual docs/en/dxl/x/xw540-t140.md (commit 028a13d2)
- e-manual docs/en/dxl/x/xw540-t260.md (commit 01ba9719)
- e-manual docs/en/dxl/x/xw540-h260.md (commit 5735ba86)
- e-manual _includes/en/dxl/control_table_baudrate_2.md, control_table_opmode_six_2.md, control_table_shutdown.md,
  control_table_drivemode.md
- DynamixelSDK control_table/xm540_w150.model, xm540_w270.model, xh540_w150.model, xh540_w270.model, xh540_v150.model,
  xh540_v270.model, xd540_t150.model, xd540_t270.model, xw540_t140.model, xw540_t260.model, xw540_h260.model,
  dynamixel.model
baud_rates:
  0: 9600
  1: 57600
  2: 115200
  3: 1000000
  4: 2000000
  5: 3000000
  6: 4000000
  7: 4500000
operating_modes:
  0: Current Control
  1: Velocity Control
  3: Position Control
  4: Extended Position Control
  5: Current-based Position Control
  16: PWM Control
hardware_error_bits:
  0: Input Voltage Error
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
  description: Model number of the device (set per model)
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
  description: Installed firmware version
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
  description: Bus ID of the device
- name: Baud Rate
  address: 8
  size: 1
  access: RW
  area: EEPROM
  initial: 1
  min: 0
  max: 7
  unit: null
  scale: null
  signed: false
  description: Serial speed code, see baud_rates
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
  description: Wait before sending a status packet
- name: Drive Mode
  address: 10
  size: 1
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 15
  unit: null
  scale: null
  signed: false
  description: 'Bit flags: direction, profile type, torque-on-goal, dual-joint slave'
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
  description: Control mode, see operating_modes
- name: Secondary(Shadow) ID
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
  description: Extra shared ID; above 252 means off
- name: Protocol Type
  address: 13
  size: 1
  access: RW
  area: EEPROM
  initial: 2
  min: 1
  max: 2
  unit: null
  scale: null
  signed: false
  description: Protocol 1.0 or 2.0 selector
- name: Homing Offset
  address: 20
  size: 4
  access: RW
  area: EEPROM
  initial: 0
  min: -1044479
  max: 1044479
  unit: deg
  scale: 0.088
  signed: true
  description: Offset added to the present position
- name: Moving Threshold
  address: 24
  size: 4
  access: RW
  area: EEPROM
  initial: 10
  min: 0
  max: 1023
  unit: rpm
  scale: 0.229
  signed: false
  description: Speed above which the device counts as moving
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
  description: Overheat threshold
- name: Max Voltage Limit
  address: 32
  size: 2
  access: RW
  area: EEPROM
  initial: 160
  min: 95
  max: 160
  unit: V
  scale: 0.1
  signed: false
  description: Upper input voltage bound
- name: Min Voltage Limit
  address: 34
  size: 2
  access: RW
  area: EEPROM
  initial: 95
  min: 95
  max: 160
  unit: V
  scale: 0.1
  signed: false
  description: Lower input voltage bound
- name: PWM Limit
  address: 36
  size: 2
  access: RW
  area: EEPROM
  initial: 885
  min: 0
  max: 885
  unit: '%'
  scale: 0.113
  signed: false
  description: Ceiling for PWM output
- name: Current Limit
  address: 38
  size: 2
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: null
  unit: mA
  scale: 2.69
  signed: false
  description: Ceiling for current (set per model)
- name: Velocity Limit
  address: 44
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: 1023
  unit: rpm
  scale: 0.229
  signed: false
  description: Ceiling for commanded speed
- name: Max Position Limit
  address: 48
  size: 4
  access: RW
  area: EEPROM
  initial: 4095
  min: 0
  max: 4095
  unit: deg
  scale: 0.088
  signed: false
  description: Upper goal bound in single-turn position mode
- name: Min Position Limit
  address: 52
  size: 4
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 4095
  unit: deg
  scale: 0.088
  signed: false
  description: Lower goal bound in single-turn position mode
- name: External Port Mode 1
  address: 56
  size: 1
  access: RW
  area: EEPROM
  initial: 3
  min: 0
  max: 3
  unit: null
  scale: null
  signed: false
  description: Function of external port pin 1
- name: External Port Mode 2
  address: 57
  size: 1
  access: RW
  area: EEPROM
  initial: 3
  min: 0
  max: 3
  unit: null
  scale: null
  signed: false
  description: Function of external port pin 2
- name: External Port Mode 3
  address: 58
  size: 1
  access: RW
  area: EEPROM
  initial: 3
  min: 0
  max: 3
  unit: null
  scale: null
  signed: false
  description: Function of external port pin 3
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
  description: 'Boot flags: torque on at start, restore RAM backup'
- name: Shutdown
  address: 63
  size: 1
  access: RW
  area: EEPROM
  initial: 52
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Error bits that switch torque off
- name: Torque Enable
  address: 64
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: Motor output on/off; locks EEPROM when on
- name: LED
  address: 65
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: Status LED on/off
- name: Status Return Level
  address: 68
  size: 1
  access: RW
  area: RAM
  initial: 2
  min: 0
  max: 2
  unit: null
  scale: null
  signed: false
  description: Which instructions get a status reply
- name: Registered Instruction
  address: 69
  size: 1
  access: R
  area: RAM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: Set while a REG_WRITE is pending
- name: Hardware Error Status
  address: 70
  size: 1
  access: R
  area: RAM
  initial: 0
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Active hardware error bits
- name: Velocity I Gain
  address: 76
  size: 2
  access: RW
  area: RAM
  initial: 1920
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Integral gain of the speed loop
- name: Velocity P Gain
  address: 78
  size: 2
  access: RW
  area: RAM
  initial: 100
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Proportional gain of the speed loop
- name: Position D Gain
  address: 80
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Derivative gain of the position loop
- name: Position I Gain
  address: 82
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Integral gain of the position loop
- name: Position P Gain
  address: 84
  size: 2
  access: RW
  area: RAM
  initial: 800
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Proportional gain of the position loop
- name: Feedforward 2nd Gain
  address: 88
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Acceleration feedforward gain
- name: Feedforward 1st Gain
  address: 90
  size: 2
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Velocity feedforward gain
- name: Bus Watchdog
  address: 98
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 127
  unit: ms
  scale: 20
  signed: false
  description: Bus silence timeout that stops the motor; 0 disables
- name: Goal PWM
  address: 100
  size: 2
  access: RW
  area: RAM
  initial: null
  min: -885
  max: 885
  unit: '%'
  scale: 0.113
  signed: true
  limited_by: PWM Limit
  description: Target PWM output
- name: Goal Current
  address: 102
  size: 2
  access: RW
  area: RAM
  initial: null
  min: null
  max: null
  unit: mA
  scale: 2.69
  signed: true
  limited_by: Current Limit
  description: Target current
- name: Goal Velocity
  address: 104
  size: 4
  access: RW
  area: RAM
  initial: null
  min: -1023
  max: 1023
  unit: rpm
  scale: 0.229
  signed: true
  limited_by: Velocity Limit
  description: Target speed
- name: Profile Acceleration
  address: 108
  size: 4
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 32767
  unit: rev/min^2
  scale: 214.577
  signed: false
  description: Profile acceleration (ms when the time-based profile is set)
- name: Profile Velocity
  address: 112
  size: 4
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 32767
  unit: rpm
  scale: 0.229
  signed: false
  description: Profile top speed (ms when the time-based profile is set)
- name: Goal Position
  address: 116
  size: 4
  access: RW
  area: RAM
  initial: null
  min: -1048575
  max: 1048575
  unit: deg
  scale: 0.088
  signed: true
  limited_by: Max Position Limit
  description: Target position
- name: Realtime Tick
  address: 120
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
  address: 122
  size: 1
  access: R
  area: RAM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: 1 while the device is moving
- name: Moving Status
  address: 123
  size: 1
  access: R
  area: RAM
  initial: 0
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Detailed motion and profile flags
- name: Present PWM
  address: 124
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: '%'
  scale: 0.113
  signed: true
  description: Measured PWM output
- name: Present Current
  address: 126
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: mA
  scale: 2.69
  signed: true
  description: Measured current
- name: Present Velocity
  address: 128
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: rpm
  scale: 0.229
  signed: true
  description: Measured speed
- name: Present Position
  address: 132
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.088
  signed: true
  description: Measured position
- name: Velocity Trajectory
  address: 136
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: rpm
  scale: 0.229
  signed: true
  description: Speed set-point from the profile
- name: Position Trajectory
  address: 140
  size: 4
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.088
  signed: true
  description: Position set-point from the profile
- name: Present Input Voltage
  address: 144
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
  address: 146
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
- name: Backup Ready
  address: 147
  size: 1
  access: R
  area: RAM
  initial: null
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: 1 when a control-table backup is stored
- name: External Port Data 1
  address: 152
  size: 2
  access: RW
  area: RAM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Value read from or written to external port pin 1
- name: External Port Data 2
  address: 154
  size: 2
  access: RW
  area: RAM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Value read from or written to external port pin 2
- name: External Port Data 3
  address: 156
  size: 2
  access: RW
  area: RAM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Value read from or written to external port pin 3
- name: Indirect Address
  address: 168
  size: 2
  count: 28
  first: 1
  access: RW
  area: RAM
  initial: null
  min: 64
  max: 661
  unit: null
  scale: null
  signed: false
  description: Address mirrored into Indirect Data of the same number
- name: Indirect Data
  address: 224
  size: 1
  count: 28
  first: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Byte at the address held in Indirect Address of the same number
- name: Indirect Address
  address: 578
  size: 2
  count: 28
  first: 29
  access: RW
  area: RAM
  initial: null
  min: 64
  max: 661
  unit: null
  scale: null
  signed: false
  description: Address mirrored into Indirect Data of the same number (Protocol 2.0 only)
- name: Indirect Data
  address: 634
  size: 1
  count: 28
  first: 29
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 255
  unit: null
  scale: null
  signed: false
  description: Byte at the address held in Indirect Address of the same number (Protocol 2.0 only)
models:
- name: XM540-W150
  number: 1130
  overrides:
    Model Number: {initial: 1130}
    Current Limit: {initial: 2047, max: 2047}
    Goal Current: {min: -2047, max: 2047}
    Velocity Limit: {initial: 230}
  omit: []
  notes: Stored page revisions predate Startup Configuration/Backup Ready; kept from the X540 siblings.
- name: XM540-W270
  number: 1120
  overrides:
    Model Number: {initial: 1120}
    Current Limit: {initial: 2047, max: 2047}
    Goal Current: {min: -2047, max: 2047}
    Velocity Limit: {initial: 128}
  omit: []
  notes: null
- name: XH540-W150
  number: 1110
  overrides:
    Model Number: {initial: 1110}
    Current Limit: {initial: 2047, max: 2047}
    Goal Current: {min: -2047, max: 2047}
    Velocity Limit: {initial: 300}
  omit: []
  notes: null
- name: XH540-W270
  number: 1100
  overrides:
    Model Number: {initial: 1100}
    Current Limit: {initial: 2047, max: 2047}
    Goal Current: {min: -2047, max: 2047}
    Velocity Limit: {initial: 167}
  omit: []
  notes: null
- name: XH540-V150
  number: 1150
  overrides:
    Model Number: {initial: 1150}
    Current Limit: {initial: 1188, max: 1188}
    Goal Current: {min: -1188, max: 1188}
    Velocity Limit: {initial: 230}
    Max Voltage Limit: {initial: 300, min: 110, max: 300}
    Min Voltage Limit: {initial: 110, min: 110, max: 300}
  omit: []
  notes: null
- name: XH540-V270
  number: 1140
  overrides:
    Model Number: {initial: 1140}
    Current Limit: {initial: 2047, max: 2047}
    Goal Current: {min: -2047, max: 2047}
    Velocity Limit: {initial: 128}
    Max Voltage Limit: {initial: 300, min: 110, max: 300}
    Min Voltage Limit: {initial: 110, min: 110, max: 300}
  omit: []
  notes: Stored page revision predates Startup Configuration/Backup Ready; kept from the X540 siblings.
- name: XD540-T150
  number: 1111
  overrides:
    Model Number: {initial: 1111}
    Current Limit: {initial: 2047, max: 2047}
    Goal Current: {min: -2047, max: 2047}
    Velocity Limit: {initial: 300}
  omit: []
  notes: null
- name: XD540-T270
  number: 1101
  overrides:
    Model Number: {initial: 1101}
    Current Limit: {initial: 2047, max: 2047}
    Goal Current: {min: -2047, max: 2047}
    Velocity Limit: {initial: 167}
  omit: []
  notes: One e-manual revision shows 1,100 (XH540-W270's number); the later one and the SDK say 1101.
- name: XW540-T140
  number: 1180
  overrides:
    Model Number: {initial: 1180}
    Current Limit: {initial: 2047, max: 2047}
    Goal Current: {min: -2047, max: 2047}
    Velocity Limit: {initial: 304}
    Drive Mode: {max: 13, description: 'Bit flags: direction, profile type, torque-on-goal'}
  omit:
  - LED
  - External Port Mode 1
  - External Port Mode 2
  - External Port Mode 3
  - External Port Data 1
  - External Port Data 2
  - External Port Data 3
  notes: Waterproof; no LED and no external port.
- name: XW540-T260
  number: 1170
  overrides:
    Model Number: {initial: 1170}
    Current Limit: {initial: 2047, max: 2047}
    Goal Current: {min: -2047, max: 2047}
    Velocity Limit: {initial: 167}
    Drive Mode: {max: 13, description: 'Bit flags: direction, profile type, torque-on-goal'}
  omit:
  - LED
  - External Port Mode 1
  - External Port Mode 2
  - External Port Mode 3
  - External Port Data 1
  - External Port Data 2
  - External Port Data 3
  notes: Waterproof; no LED and no external port.
- name: XW540-H260
  number: 1310
  overrides:
    Model Number: {initial: 1310}
    Current Limit: {initial: 1188, max: 1188}
    Goal Current: {min: -1188, max: 1188}
    Velocity Limit: {initial: 145}
    Max Voltage Limit: {initial: 300, min: 110, max: 300}
    Min Voltage Limit: {initial: 110, min: 110, max: 300}
    Drive Mode: {max: 13, description: 'Bit flags: direction, profile type, torque-on-goal'}
  omit:
  - LED
  - External Port Mode 1
  - External Port Mode 2
  - External Port Mode 3
  - External Port Data 1
  - External Port Data 2
  - External Port Data 3
  notes: Waterproof, 24 V; no LED and no external port. Special-order product.
notes:
- 'Goal Position min/max are the widest range the e-manual gives (Extended Position Control, -1,048,575..1,048,575);
  in Position Control the firmware narrows it to Min/Max Position Limit (limited_by) and answers Data Limit Error.'
- 'Startup Configuration(60) and Backup Ready(147): on current e-manual pages (firmware v45+), absent
  from every SDK .model file; included.'
- 'Acceleration Limit(40, 4 bytes): only in old e-manual revisions, absent from current pages and the
  SDK; left out.'
- 'Protocol Type(13): SDK and current pages say ''Protocol Type'', older revisions ''Protocol Version'';
  we use Protocol Type.'
- 'Indirect blocks: SDK lists only Indirect Address/Data 1 plus Write/Read aliases at 168/224 and 578/634;
  e-manual lists 1-28 at 168/224 and 29-56 at 578/634; we follow the e-manual.'
- 'External Port Mode 1-3 (56-58) and External Port Data 1-3 (152-156): e-manual and SDK agree for XM/XH/XD540;
  absent for XW540 in both (as is LED).'
- 'XD540-T270 Model Number: e-manual revision 1a5ff326 prints 1,100, revision b0f9fcc7 and SDK print 1101;
  chose 1101.'
- SDK xh540_w150.model gives Goal/Present Current a unit of '0.0045 N/m'; e-manual gives 2.69 mA for every
  X540 model; we use 2.69 mA.
- 'Drive Mode max: 15 for XM/XH/XD540 (bit 1 = dual-joint slave), 13 for XW540 (the dual-joint bit is
  X540-only in the e-manual); pages print 0~2, 0~5, 0~13 or 0~15 by revision.'
- Startup Configuration range printed as '3'; we use 0..3. Shadow ID 0..255 and Bus Watchdog 0..127 as
  in x430.yaml.
- Pages xw540-t150.md and xw540-t270.md are unreleased drafts (model numbers copied from XW540-T140/T260,
  LED and external port still listed); not treated as products.
