# Control-table facts; format in SCHEMA.md. Descriptions are our own words.
family: XL-320
protocol: 2
sources:
- e-manual docs/en/dxl/x/xl320.md (revision 664d5dc)
- e-manual _includes/en/dxl/control_table_dx_goal_position.md, control_table_max_torque.md, control_table_present_load.md
- DynamixelSDK control_table/xl320.model
baud_rates:
  0: 9600
  1: 57600
  2: 115200
  3: 1000000
operating_modes:
  1: Wheel Mode
  2: Joint Mode
hardware_error_bits:
  0: Overload Error
  1: Overheating Error
  2: Input Voltage Error
items:
- name: Model Number
  address: 0
  size: 2
  access: R
  area: EEPROM
  initial: 350
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Model number of the device
- name: Firmware Version
  address: 2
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
  address: 3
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
  address: 4
  size: 1
  access: RW
  area: EEPROM
  initial: 3
  min: 0
  max: 3
  unit: null
  scale: null
  signed: false
  description: Serial speed code (see baud_rates)
- name: Return Delay Time
  address: 5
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
- name: CW Angle Limit
  address: 6
  size: 2
  access: RW
  area: EEPROM
  initial: 0
  min: 0
  max: 1023
  unit: deg
  scale: 0.29
  signed: false
  description: Lowest allowed Goal Position
- name: CCW Angle Limit
  address: 8
  size: 2
  access: RW
  area: EEPROM
  initial: 1023
  min: 0
  max: 1023
  unit: deg
  scale: 0.29
  signed: false
  description: Highest allowed Goal Position
- name: Control Mode
  address: 11
  size: 1
  access: RW
  area: EEPROM
  initial: 2
  min: 1
  max: 2
  unit: null
  scale: null
  signed: false
  description: 1 = wheel mode, 2 = joint mode (see operating_modes)
- name: Temperature Limit
  address: 12
  size: 1
  access: RW
  area: EEPROM
  initial: 65
  min: 0
  max: 150
  unit: degC
  scale: 1
  signed: false
  description: Overheating threshold
- name: Min Voltage Limit
  address: 13
  size: 1
  access: RW
  area: EEPROM
  initial: 60
  min: 50
  max: 250
  unit: V
  scale: 0.1
  signed: false
  description: Lower input-voltage threshold
- name: Max Voltage Limit
  address: 14
  size: 1
  access: RW
  area: EEPROM
  initial: 90
  min: 50
  max: 250
  unit: V
  scale: 0.1
  signed: false
  description: Upper input-voltage threshold
- name: Max Torque
  address: 15
  size: 2
  access: RW
  area: EEPROM
  initial: 1023
  min: 0
  max: 1023
  unit: '%'
  scale: 0.1
  signed: false
  description: Power-on value of Torque Limit
- name: Status Return Level
  address: 17
  size: 1
  access: RW
  area: EEPROM
  initial: 2
  min: 0
  max: 2
  unit: null
  scale: null
  signed: false
  description: Which instructions get a status reply
- name: Shutdown
  address: 18
  size: 1
  access: RW
  area: EEPROM
  initial: 3
  min: 0
  max: 7
  unit: null
  scale: null
  signed: false
  description: Which errors trigger the alarm shutdown (bit mask)
- name: Torque Enable
  address: 24
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: Motor torque on/off
- name: LED
  address: 25
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 7
  unit: null
  scale: null
  signed: false
  description: 'LED colour bits: 1 red, 2 green, 4 blue'
- name: D Gain
  address: 27
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 254
  unit: null
  scale: null
  signed: false
  description: Derivative gain
- name: I Gain
  address: 28
  size: 1
  access: RW
  area: RAM
  initial: 0
  min: 0
  max: 254
  unit: null
  scale: null
  signed: false
  description: Integral gain
- name: P Gain
  address: 29
  size: 1
  access: RW
  area: RAM
  initial: 32
  min: 0
  max: 254
  unit: null
  scale: null
  signed: false
  description: Proportional gain
- name: Goal Position
  address: 30
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 1023
  unit: deg
  scale: 0.29
  signed: false
  description: Target position in joint mode, within the angle limits
- name: Moving Speed
  address: 32
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 2047
  unit: rpm
  scale: 0.111
  signed: false
  description: 'Joint mode: speed (0 = max); wheel mode: 0.1 % output, bit 10 = CW'
- name: Torque Limit
  address: 35
  size: 2
  access: RW
  area: RAM
  initial: null
  min: 0
  max: 1023
  unit: '%'
  scale: 0.1
  signed: false
  description: Output torque ceiling
- name: Present Position
  address: 37
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: deg
  scale: 0.29
  signed: false
  description: Measured position
- name: Present Speed
  address: 39
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: rpm
  scale: 0.111
  signed: false
  description: Measured speed; bit 10 set = CW (sign-magnitude, not two's complement)
- name: Present Load
  address: 41
  size: 2
  access: R
  area: RAM
  initial: null
  min: null
  max: null
  unit: '%'
  scale: 0.1
  signed: false
  description: Estimated load; bit 10 set = CW (sign-magnitude)
- name: Present Voltage
  address: 45
  size: 1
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
  address: 46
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
- name: Registered
  address: 47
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
- name: Moving
  address: 49
  size: 1
  access: R
  area: RAM
  initial: 0
  min: 0
  max: 1
  unit: null
  scale: null
  signed: false
  description: 1 while moving
- name: Hardware Error Status
  address: 50
  size: 1
  access: R
  area: RAM
  initial: 0
  min: null
  max: null
  unit: null
  scale: null
  signed: false
  description: Active error bits (same bits as Shutdown)
- name: Punch
  address: 51
  size: 2
  access: RW
  area: RAM
  initial: 32
  min: 0
  max: 1023
  unit: null
  scale: null
  signed: false
  description: Minimum drive current threshold
models:
- name: XL-320
  number: 350
  omit: []
  notes: null
notes:
- Own small Protocol 2.0 table (AX-like addresses, 1-byte voltage items); not the X-series layout.
- operating_modes describes the Control Mode item (11); XL-320 has no Operating Mode item.
- 'hardware_error_bits: e-manual documents the Shutdown (18) bits; Hardware Error Status (50) reports the same alarm bits.'
- 'Address 47: table says ''Registered'' (description heading says ''Registered Instruction''); SDK says ''Registered Instruction''. Chose the table name ''Registered''.'
- Present Speed, Present Load and wheel-mode Moving Speed use bit 10 as a direction flag (sign-magnitude), so signed is false; decode bit 10 separately.
- Moving Speed/Present Speed unit 0.111 rpm holds in joint mode; in wheel mode the value is about 0.1 % of max output.
- 'Torque Limit has no fixed initial value: it is loaded from Max Torque at power-on.'
- Every e-manual item is present in the SDK file with the same address and size.
