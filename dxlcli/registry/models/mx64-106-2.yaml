# Control-table facts; format in SCHEMA.md. Descriptions are our own words.
family: MX-64/MX-106 (Protocol 2.0)
protocol: 2
sources:
- e-manual docs/en/dxl/mx/mx-64-2.md (revisions 07a9912, 1b03e23)
- e-manual docs/en/dxl/mx/mx-106-2.md (revision 79c049e)
- e-manual _includes/en/dxl/control_table_opmode_six_2.md, control_table_vellimit.md, control_table_acclimit.md, control_table_volt_limit_mx.md, control_table_baudrate_2.md, control_table_shutdown.md, control_table_drivemode.md
- DynamixelSDK control_table/mx_64.model, mx_106.model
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
  max: 7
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
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: 'Bit field: reverse direction, time-based profile; MX-106 also dual-joint slave bit'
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
  min: 1
  max: 2
  unit: null
  scale: null
  signed: false
  description: 1 = Protocol 1.0, 2 = Protocol 2.0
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
  initial: 80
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
  initial: 160
  min: 95
  max: 160
  unit: V
  scale: 0.1
  signed: false
  description: Upper input-voltage threshold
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
  scale: 3.36
  signed: false
  description: Ceiling for Goal Current
- name: Acceleration Limit
  address: 40
  size: 4
  access: RW
  area: EEPROM
  initial: 32767
  min: 0
  max: 32767
  unit: rev/min^2
  scale: 214.577
  signed: false
  description: Ceiling for Profile Acceleration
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
  description: Ceiling for Goal Velocity and Profile Velocity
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
  initial: 1920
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
  initial: 100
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
  initial: 850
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
- name: BUS Watchdog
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
  scale: 3.36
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
  limited_by: Acceleration Limit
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
  scale: 3.36
  signed: true
  description: Measured motor current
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
  description: 'Second indirect bank (Protocol 2.0 only): address for the matching Indirect Data byte'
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
  description: 'Second indirect bank (Protocol 2.0 only): byte window'
models:
- name: MX-64(2.0)
  number: 311
  overrides:
    Model Number: {initial: 311}
    Current Limit: {initial: 1941, max: 1941}
  omit: []
  notes: Protocol 2.0 firmware (v39+); Protocol 1.0 firmware reports model number 310.
- name: MX-106(2.0)
  number: 321
  overrides:
    Model Number: {initial: 321}
    Current Limit: {initial: 2047, max: 2047}
  omit: []
  notes: Protocol 2.0 firmware (v39+); Protocol 1.0 firmware reports model number 320. Drive Mode bit 1 selects dual-joint slave.
notes:
- 'Baud Rate: MX 2.0 pages use the generic branch of control_table_baudrate_2.md, values 0..7 with 7 = 4.5 Mbps.'
- SDK 'Indirect Address Write/Read' and 'Indirect Data Write/Read' (168/224, 578/634) are SDK helper aliases for Indirect Address/Data 1 and 29; not control-table items.
- Addresses, sizes and names agree between the e-manual tables and the SDK model files except as noted.
- Ranges/units come from the shared description includes, since MX 2.0 page tables list only address, size, access and initial value.
- Secondary(Shadow) ID recorded 0..255 (253~255 disable). Drive Mode range is not documented (bit field).
- Profile Acceleration/Profile Velocity units are for the velocity-based profile; with Drive Mode bit 2 (firmware v42+) both are in ms.
- Current unit is about 3.36 mA per step for both models (Current Limit, Goal Current, Present Current).
- 'Address 13: these page revisions say ''Protocol Version''; SDK and the newest MX-28(2.0) revision say ''Protocol Type''. Chose ''Protocol Type'' for consistency.'
- 'Address 126: table says ''Present Current'' (the description heading on the page says ''Present Load''); SDK says ''Present Current''. Chose ''Present Current''.'
- Address 98 spelled 'BUS Watchdog' as on the pages and in the SDK.
- 'Velocity Limit initial left null: the stored page revisions give 435 (MX-64) and 360 (MX-106), but they predate the firmware v42 default reduction noted by the e-manual, and no newer revision could be read.'
