# Control-table facts; format in SCHEMA.md. Descriptions are our own words.
family: XM335
protocol: 2
sources:
- e-manual docs/en/dxl/x/xm335-t323.md (revision 01268dc)
- e-manual _includes/en/dxl/control_table_baudrate_2.md (xm335 branch), control_table_opmode_six_2.md, control_table_shutdown.md
baud_rates:
  0: 9600
  1: 57600
  2: 115200
  3: 1000000
  4: 2000000
  5: 3000000
  6: 4000000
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
  description: Model number of the device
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
  description: Extra product information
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
  description: Firmware version of the device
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
  max: 6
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
  description: Wait before sending a status reply
- name: Drive Mode
  address: 10
  size: 1
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: null
  unit: null
  scale: null
  signed: false
  description: 'Bit field: reverse direction, time-based profile, torque on by goal update'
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
  description: Group ID shared by several devices; 253 and up turns it off
- name: Protocol Type
  address: 13
  size: 1
  access: RW
  area: EEPROM
  initial: 2
  min: 2
  max: 22
  unit: null
  scale: null
  signed: false
  description: 2 = DYNAMIXEL Protocol 2.0; 20/21/22 = S.BUS, iBUS, RC-PWM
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
  description: Offset added to the measured position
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
  description: Speed above which the servo counts as moving
- name: Temperature Limit
  address: 31
  size: 1
  access: RW
  area: EEPROM
  initial: 70
  min: 0
  max: 100
  unit: degC
  scale: 1
  signed: false
  description: Overheating threshold
- name: Max Voltage Limit
  address: 32
  size: 2
  access: RW
  area: EEPROM
  initial: null
  min: null
  max: null
  unit: V
  scale: 0.1
  signed: false
  description: Upper input-voltage threshold
- name: Min Voltage Limit
  address: 34
  size: 2
  access: RW
  area: EEPROM
  initial: null
  min: null
  max: null
  unit: V
  scale: 0.1
  signed: false
  description: Lower input-voltage threshold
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
  scale: 1.0
  signed: false
  description: Ceiling for Goal Current
- name: Velocity Limit
  address: 44
  size: 4
  access: RW
  area: EEPROM
  initial: null
  min: 0
  max: 2047
  unit: rpm
  scale: 0.229
  signed: false
  description: Ceiling for Goal Velocity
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
  description: Upper goal bound in single-turn Position Control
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
  description: Lower goal bound in single-turn Position Control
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
  description: Bit 0 torque on at boot, bit 1 restore RAM backup at boot
- name: PWM Slope
  address: 62
  size: 1
  access: RW
  area: EEPROM
  initial: null
  min: 1
  max: 255
  unit: null
  scale: null
  signed: false
  description: PWM ramp rate; one step is 1.977 mV/ms (M models) or 3.955 mV/ms (T models)
- name: Shutdown
  address: 63
  size: 1
  access: RW
  area: EEPROM
  initial: null
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Which hardware errors switch torque off (bit mask)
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
  description: Motor torque on/off; on locks the EEPROM area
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
  description: 1 while a REG_WRITE waits for ACTION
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
  initial: null
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Integral gain of the velocity loop
- name: Velocity P Gain
  address: 78
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 16383
  unit: null
  scale: null
  signed: false
  description: Proportional gain of the velocity loop
- name: Position D Gain
  address: 80
  size: 2
  access: RW
  area: RAM
  initial: null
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
  initial: null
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
  initial: null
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
  signed: true
  description: Stop if the bus is silent this long; 0 off, -1 means it tripped
- name: Goal PWM
  address: 100
  size: 2
  access: RW
  area: RAM
  initial: null
  min: null
  max: null
  unit: '%'
  scale: 0.113
  signed: true
  limited_by: PWM Limit
  description: Target PWM (PWM mode) or PWM ceiling
- name: Goal Current
  address: 102
  size: 2
  access: RW
  area: RAM
  initial: null
  min: null
  max: null
  unit: mA
  scale: 1.0
  signed: true
  limited_by: Current Limit
  description: Target current or current ceiling
- name: Goal Velocity
  address: 104
  size: 4
  access: RW
  area: RAM
  initial: null
  min: null
  max: null
  unit: rpm
  scale: 0.229
  signed: true
  limited_by: Velocity Limit
  description: Target speed in Velocity Control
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
  description: 'Profile acceleration (time-based profile: accel time in ms)'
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
  description: 'Profile top speed (time-based profile: move time in ms)'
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
  description: Target position; single-turn mode clamps to the position limits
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
  description: Millisecond counter, wraps after 32767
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
  description: 1 while speed exceeds Moving Threshold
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
  description: 'Bit field: in position, profile running, profile type, following error'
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
  description: PWM now applied to the motor
- name: Present Current
  address: 126
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: mA
  scale: 1.0
  signed: true
  description: Measured current (taken at the power input)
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
  description: Speed set point from the profile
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
  description: Position set point from the profile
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
  description: 1 when a RAM backup is stored
- name: Indirect Address
  address: 168
  size: 2
  count: 28
  first: 1
  access: RW
  area: RAM
  initial: null
  min: 64
  max: 251
  unit: null
  scale: null
  signed: false
  description: Address mirrored by the matching Indirect Data byte (defaults to that byte)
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
  description: Byte window onto the address in the matching Indirect Address
models:
- name: XM335-T323
  number: 1710
  overrides:
    Model Number: {initial: 1710}
    Drive Mode: {max: 13}
    Max Voltage Limit: {initial: 140, min: 55, max: 140}
    Min Voltage Limit: {initial: 55, min: 55, max: 140}
    Current Limit: {initial: 910, max: 910}
    Velocity Limit: {initial: 280}
    PWM Slope: {initial: 255}
    Shutdown: {initial: 52}
    Velocity I Gain: {initial: 1800}
    Velocity P Gain: {initial: 50}
    Position D Gain: {initial: 0}
    Position I Gain: {initial: 0}
    Position P Gain: {initial: 2000}
    Baud Rate: {initial: 3}
    Max Position Limit: {initial: 3072}
    Min Position Limit: {initial: 1024}
  omit: []
  notes: Defaults Max/Min Position Limit 3072/1024 (not 4095/0); Baud Rate default 3 (1 Mbps). PWM Slope step 3.955 mV/ms.
notes:
- No DynamixelSDK model file exists for XM335 (model 1710 absent from dynamixel.model), so nothing to cross-check.
- 'Two stored e-manual revisions disagree: 70c9040 (gains 1200/40/900, Velocity Limit 320, 20 indirect pairs at 208 but rows mislabeled ''Indirect Address 26-28'' at 202-206, i.e. a draft copied from XC330-T288) and 01268dc (gains 1800/50/2000, Velocity Limit 280, Indirect Address 1-28 at 168-222, Indirect Data 1-28 at 224-251). Chose 01268dc: internally consistent and XM335-specific.'
- 'emanual PRs #1857/#1858 (2026-04-17) edited this Indirect block again (diff fragments show both 64~227 and 64~251 ranges); their final text could not be read. Re-check the Indirect block against the live page.'
- 'Protocol Type: table says 2~22, while the shared include (non-X330 branch) lists only 1/2; kept the table''s 2..22.'
- Secondary(Shadow) ID recorded 0..255 (253~255 disable) as for X330.
