# Control-table facts; format in SCHEMA.md. Descriptions are our own words.
family: X330
protocol: 2
sources:
- e-manual docs/en/dxl/x/xl330-m077.md, xl330-m288.md, xc330-m181.md, xc330-m288.md, xc330-t181.md, xc330-t288.md
- e-manual _includes/en/dxl/control_table_baudrate_2.md, control_table_opmode_six_2.md, control_table_shutdown.md, control_table_goal_position_2.md, control_table_homingoffset.md, control_table_shadowid.md, control_table_protocolversion.md, control_table_60_startup_configuration.md, control_table_buswatchdog.md
- DynamixelSDK control_table/xl330_m077.model, xl330_m288.model, xc330_m181.model, xc330_m288.model, xc330_t181.model, xc330_t288.model and their *_fw52.model variants
- ROBOTIS-GIT/dynamixel_hardware_interface src/dynamixel/dynamixel_info.cpp (firmware-specific model selection)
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
  count: 20
  first: 1
  access: RW
  area: RAM
  initial: null
  min: 64
  max: 227
  unit: null
  scale: null
  signed: false
  description: Address mirrored by the matching Indirect Data byte (defaults to that byte)
- name: Indirect Data
  address: 208
  size: 1
  count: 20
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
- name: XL330-M077
  number: 1190
  overrides:
    Model Number: {initial: 1190}
    Drive Mode: {max: 5}
    Max Voltage Limit: {initial: 70, min: 31, max: 70}
    Min Voltage Limit: {initial: 35, min: 31, max: 70}
    Current Limit: {initial: 1750, max: 1750}
    Velocity Limit: {initial: 1620}
    PWM Slope: {initial: 140}
    Shutdown: {initial: 53}
    Velocity I Gain: {initial: 400}
    Velocity P Gain: {initial: 40}
    Position D Gain: {initial: 0}
    Position I Gain: {initial: 400}
    Position P Gain: {initial: 400}
  omit: []
  notes: null
- name: XL330-M288
  number: 1200
  overrides:
    Model Number: {initial: 1200}
    Drive Mode: {max: 5}
    Max Voltage Limit: {initial: 70, min: 31, max: 70}
    Min Voltage Limit: {initial: 35, min: 31, max: 70}
    Current Limit: {initial: 1750, max: 1750}
    Velocity Limit: {initial: 445}
    PWM Slope: {initial: 140}
    Shutdown: {initial: 53}
    Velocity I Gain: {initial: 1600}
    Velocity P Gain: {initial: 180}
    Position D Gain: {initial: 0}
    Position I Gain: {initial: 0}
    Position P Gain: {initial: 400}
  omit: []
  notes: null
- name: XC330-T181
  number: 1210
  overrides:
    Model Number: {initial: 1210}
    Drive Mode: {max: 13}
    Max Voltage Limit: {initial: 140, min: 55, max: 140}
    Min Voltage Limit: {initial: 55, min: 55, max: 140}
    Current Limit: {initial: 910, max: 910}
    Velocity Limit: {initial: 510}
    PWM Slope: {initial: 255}
    Shutdown: {initial: 52}
    Velocity I Gain: {initial: 1200}
    Velocity P Gain: {initial: 40}
    Position D Gain: {initial: 0}
    Position I Gain: {initial: 0}
    Position P Gain: {initial: 900}
  omit: []
  notes: '12 V model: PWM Slope step is 3.955 mV/ms'
- name: XC330-T288
  number: 1220
  overrides:
    Model Number: {initial: 1220}
    Drive Mode: {max: 13}
    Max Voltage Limit: {initial: 140, min: 55, max: 140}
    Min Voltage Limit: {initial: 55, min: 55, max: 140}
    Current Limit: {initial: 910, max: 910}
    Velocity Limit: {initial: 320}
    PWM Slope: {initial: 255}
    Shutdown: {initial: 52}
    Velocity I Gain: {initial: 1200}
    Velocity P Gain: {initial: 40}
    Position D Gain: {initial: 0}
    Position I Gain: {initial: 0}
    Position P Gain: {initial: 900}
  omit: []
  notes: '12 V model: PWM Slope step is 3.955 mV/ms. An older page revision gave Drive Mode range 0~5; newer says 0~13'
- name: XC330-M181
  number: 1230
  overrides:
    Model Number: {initial: 1230}
    Drive Mode: {max: 13}
    Max Voltage Limit: {initial: 70, min: 31, max: 70}
    Min Voltage Limit: {initial: 35, min: 31, max: 70}
    Current Limit: {initial: 2352, max: 2352}
    Velocity Limit: {initial: 545}
    PWM Slope: {initial: 140}
    Shutdown: {initial: 52}
    Velocity I Gain: {initial: 1400}
    Velocity P Gain: {initial: 100}
    Position D Gain: {initial: 500}
    Position I Gain: {initial: 0}
    Position P Gain: {initial: 1200}
  omit: []
  notes: null
- name: XC330-M288
  number: 1240
  overrides:
    Model Number: {initial: 1240}
    Drive Mode: {max: 13}
    Max Voltage Limit: {initial: 70, min: 31, max: 70}
    Min Voltage Limit: {initial: 35, min: 31, max: 70}
    Current Limit: {initial: 2352, max: 2352}
    Velocity Limit: {initial: 350}
    PWM Slope: {initial: 140}
    Shutdown: {initial: 52}
    Velocity I Gain: {initial: 1600}
    Velocity P Gain: {initial: 50}
    Position D Gain: {initial: 500}
    Position I Gain: {initial: 0}
    Position P Gain: {initial: 1100}
  omit: []
  notes: An older page revision gave Drive Mode range 0~5; newer says 0~13
notes:
- 'Firmware dependence (Indirect block): this file follows the e-manual revisions read (20 pairs: Indirect Address 1-20 at 168-206, Indirect Data 1-20 at 208-227), which equal the SDK *_fw52.model files, i.e. firmware v52 and older. Newer firmware (SDK base .model files, used by default via dynamixel.model) puts Indirect Data 1 at 224, like X430; a CLI should read Firmware Version (6) and, above 52, treat the block as Indirect Address 1-28 at 168-222 and Indirect Data 1-28 at 224-251 (count 28 is inferred from ROBOTIS dynamixel_hardware_interface base models and X430; the updated e-manual text, emanual PR #1818 of 2025-07, could not be read).'
- 'SDK vs e-manual, Indirect Data 1: SDK base files say 224, SDK *_fw52 files and e-manual say 208. Chose 208 (e-manual); see the firmware note above.'
- 'SDK lists ''Indirect Address Write/Read'' and ''Indirect Data Write/Read'' (168/224, 180/230; fw52: 168/208, 180/214): these are SDK helper aliases inside the Indirect block, not control-table items; not recorded.'
- Startup Configuration (60) and Backup Ready (147) are in the e-manual but missing from every SDK X330 model file; kept (e-manual; firmware v46+).
- 'Secondary(Shadow) ID: tables give range 0~252 with initial 255; the shared description says 253~255 disable it. Recorded 0..255.'
- XC330 pages list Indirect Data 19/20 range as 0~225; treated as a typo for 0~255 (byte item, other rows say 0~255).
- 'PWM Slope: table range 1~255, description 0~255; chose 1~255. Unit mV/ms is outside the schema unit set, so unit/scale are null and the step is given in the description.'
- 'Profile Acceleration/Profile Velocity: units shown are for the velocity-based profile; with Drive Mode bit 2 (time-based) both are in ms (range 0~32737).'
- 'Present/Goal Current: e-manual unit about 1 mA for all six models (an older XL330-M288 revision''s Goal Current text said 2.69 mA, a copy error fixed later). SDK''s XC330-T unit info converts current to torque (N.m) instead; ignored.'
- Goal Position range -1,048,575 ~ 1,048,575 applies to Extended and Current-based Position Control; Position Control uses Min/Max Position Limit.
- 'Drive Mode max: XL330 0~5, XC330 0~13 (per current page revisions).'
